// widen_route() and robot_clearance() (route_clearance.hpp): the route's points moved
// up the clearance's gradient, with the obstacles near each point found in a grid of
// their holding circles.
#include "planner/auto_mode/route_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/box_grid.hpp"
#include "homotopath/path_check.hpp"

namespace homotopath {

namespace {

// The obstacles prepared once per call, in the plan's scratch arena (scratch_memory.hpp).
using Prepared = detail::ScratchVector<PreparedObstacle>;

double bounds_clearance(const Problem& problem, Vec2d p) {
  if (!problem.bounds) return std::numeric_limits<double>::infinity();
  const Bounds& bounds = *problem.bounds;
  return std::min({p.x - bounds.min.x, bounds.max.x - p.x, p.y - bounds.min.y, bounds.max.y - p.y});
}

// The clearance at p among a few obstacles (indices) and the bounds.
double clearance_among(const Problem& problem, const Prepared& obstacles,
                       const detail::ScratchVector<std::size_t>& near, Vec2d p) {
  double clearance = bounds_clearance(problem, p);
  for (const std::size_t k : near)
    clearance = std::min(clearance, point_distance(p, obstacles[k]) - problem.robot_radius);
  return clearance;
}

// The radius of a circle about the obstacle's centre that holds it.
double reach(const Obstacle& o) {
  return o.shape == ObstacleShape::circle ? o.radius : 0.5 * std::hypot(o.size.x, o.size.y);
}

// The grid of the obstacles by the boxes of their holding circles, about one cell per
// obstacle.
BoxGrid holding_circle_grid(const Problem& problem) {
  detail::ScratchVector<AxisBox> boxes;
  AxisBox extent;
  for (const Obstacle& o : problem.obstacles) {
    const double r = reach(o);
    boxes.push_back({{o.center.x - r, o.center.y - r}, {o.center.x + r, o.center.y + r}});
    extent.include(boxes.back());
  }
  if (boxes.empty()) extent = {{0, 0}, {1, 1}};
  return BoxGrid(boxes, extent, 1.0, 512);
}

// The obstacles that may come within `radius` of the robot at points near an anchor:
// one query of the bins serves every point within `slack` of the anchor (the route's
// points are close together). The lists' order is the bins', not the indices': their
// users take minima and any-of, which do not depend on it.
class NearbyObstacles {
 public:
  NearbyObstacles(const Problem& problem, BoxGrid& bins, double radius, double slack)
      : problem_(problem), bins_(bins), radius_(radius), slack_(slack) {}

  // A superset of the obstacles within `radius` of the robot at p.
  const detail::ScratchVector<std::size_t>& around(Vec2d p) {
    if (!scanned_ || norm(p - anchor_) > slack_) rescan(p);
    return list_;
  }
  // Those that may come within `radius` of the robot on the segment a..b: for a
  // segment longer than the slack, those whose holding circles' boxes meet its box
  // widened by radius + robot radius.
  const detail::ScratchVector<std::size_t>& along(Vec2d a, Vec2d b) {
    if (norm(b - a) > slack_) {
      const double pad = radius_ + problem_.robot_radius;
      segment_list_.clear();
      bins_.for_each_in_box({{std::min(a.x, b.x) - pad, std::min(a.y, b.y) - pad},
                             {std::max(a.x, b.x) + pad, std::max(a.y, b.y) + pad}},
                            [&](std::uint32_t k) { segment_list_.push_back(k); });
      return segment_list_;
    }
    if (!scanned_ || std::max(norm(a - anchor_), norm(b - anchor_)) > slack_) rescan(a);
    return list_;
  }

 private:
  // An obstacle within `radius` of the robot at p has its holding circle within
  // radius + robot radius of p, so within radius + robot radius + slack of the anchor.
  void rescan(Vec2d anchor) {
    anchor_ = anchor;
    scanned_ = true;
    list_.clear();
    const double within = radius_ + slack_ + problem_.robot_radius;
    bins_.for_each_in_box({anchor - Vec2d{within, within}, anchor + Vec2d{within, within}},
                          [&](std::uint32_t k) {
                            const Obstacle& o = problem_.obstacles[k];
                            if (norm(o.center - anchor) - reach(o) < within) list_.push_back(k);
                          });
  }

  const Problem& problem_;
  BoxGrid& bins_;
  const double radius_, slack_;
  Vec2d anchor_{};
  bool scanned_ = false;
  detail::ScratchVector<std::size_t> list_, segment_list_;
};

bool segment_is_free(const Problem& problem, const Prepared& obstacles, Vec2d a, Vec2d b,
                     const detail::ScratchVector<std::size_t>& candidates) {
  for (const std::size_t k : candidates)
    if (segment_within(a, b, obstacles[k], problem.robot_radius)) return false;
  return bounds_clearance(problem, a) >= 0 && bounds_clearance(problem, b) >= 0;
}

// `point` moved up the clearance's gradient (forward differences) towards `target`
// clearance, at most four steps, each halved until it gains; the obstacles `near` are
// all that can be nearest.
Vec2d moved_up_clearance(const Problem& problem, const Prepared& prepared,
                         const detail::ScratchVector<std::size_t>& near, Vec2d point,
                         double target) {
  double clearance = clearance_among(problem, prepared, near, point);
  const double h = 1e-4 * target;  // the difference step
  for (int iteration = 0; iteration < 4 && clearance < target; ++iteration) {
    const Vec2d gradient{
        clearance_among(problem, prepared, near, {point.x + h, point.y}) - clearance,
        clearance_among(problem, prepared, near, {point.x, point.y + h}) - clearance};
    const double gradient_norm = norm(gradient);
    if (!(gradient_norm > 0)) break;
    bool moved = false;
    for (double step = target - clearance; step > 1e-3 * target; step /= 2) {
      const Vec2d candidate = point + gradient * (step / gradient_norm);
      const double candidate_clearance = clearance_among(problem, prepared, near, candidate);
      if (candidate_clearance > clearance) {
        point = candidate;
        clearance = candidate_clearance;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  return point;
}

// Puts back the original points around any segment of `out` that the moves made
// collide, until no moved segment collides.
void restore_blocked_segments(const Problem& problem, const Prepared& prepared, BoxGrid& bins,
                              const std::vector<Vec2d>& route, double target,
                              std::vector<Vec2d>& out) {
  NearbyObstacles blockers(problem, bins, 0, 4 * target);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
      const bool moved = out[i].x != route[i].x || out[i].y != route[i].y ||
                         out[i + 1].x != route[i + 1].x || out[i + 1].y != route[i + 1].y;
      if (!moved || segment_is_free(problem, prepared, out[i], out[i + 1],
                                    blockers.along(out[i], out[i + 1])))
        continue;
      for (const std::size_t j : {i, i + 1})
        if (out[j].x != route[j].x || out[j].y != route[j].y) {
          out[j] = route[j];
          changed = true;
        }
    }
  }
}

}  // namespace

double robot_clearance(const Problem& problem, Vec2d p) {
  double clearance = bounds_clearance(problem, p);
  for (const Obstacle& o : problem.obstacles)
    clearance = std::min(clearance, point_distance(p, o) - problem.robot_radius);
  return clearance;
}

std::vector<Vec2d> widen_route(const Problem& problem, const std::vector<Vec2d>& route,
                               double target, const detail::Deadline& deadline) {
  std::vector<Vec2d> out = route;
  if (route.size() < 3 || !(target > 0)) return out;
  // A point moves about `target`: obstacles farther than 3 target cannot become the
  // nearest one below `target`.
  BoxGrid bins = holding_circle_grid(problem);
  NearbyObstacles nearby(problem, bins, 3 * target, target);
  const Prepared prepared(problem.obstacles.begin(), problem.obstacles.end());
  detail::DeadlinePoll poll(deadline, 16);
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    if (poll.passed()) break;
    out[i] = moved_up_clearance(problem, prepared, nearby.around(out[i]), out[i], target);
  }
  restore_blocked_segments(problem, prepared, bins, route, target, out);
  return out;
}

}  // namespace homotopath
