#include "homotopath/bug2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "geometry/map_frame.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "planner/deadline.hpp"

namespace homotopath {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Sphere tracing along the m-line stops this close (times the offset) to the obstacles:
// below the followed level, so that leaving the boundary always makes progress.
constexpr double kHitLevel = 0.1;
// A boundary chord must keep this much of the offset (its sagitta eats the rest).
constexpr double kChordKeep = 0.25;
// Successive boundary tangents may turn at most this much (cosine of 20 degrees).
constexpr double kMinTangentCosine = 0.9397;

double map_size(const Problem& problem) {
  if (problem.bounds)
    return std::max(problem.bounds->max.x - problem.bounds->min.x,
                    problem.bounds->max.y - problem.bounds->min.y);
  double lo_x = std::min(problem.start.x, problem.goal.x),
         hi_x = std::max(problem.start.x, problem.goal.x);
  double lo_y = std::min(problem.start.y, problem.goal.y),
         hi_y = std::max(problem.start.y, problem.goal.y);
  for (const Obstacle& obstacle : problem.obstacles) {
    const double r =
        obstacle.shape == ObstacleShape::circle ? obstacle.radius : 0.5 * norm(obstacle.size);
    lo_x = std::min(lo_x, obstacle.center.x - r);
    hi_x = std::max(hi_x, obstacle.center.x + r);
    lo_y = std::min(lo_y, obstacle.center.y - r);
    hi_y = std::max(hi_y, obstacle.center.y + r);
  }
  return std::max(hi_x - lo_x, hi_y - lo_y);
}

// The free space as a distance field: f(p) = the smallest of the obstacles' true
// distances minus the robot radius and, with bounds, the distance to the box's sides
// plus the offset (so that the followed level f = offset runs along the box sides).
// Terms: obstacle i >= 0; the box sides kFirstSide (x min), -3 (x max), -4 (y min),
// -5 (y max), each its own term so that the box corners are corners between two terms.
constexpr long kFirstSide = -2;

class World {
 public:
  World(const Problem& problem, double offset) : problem_(problem), offset_(offset) {}

  // The smallest obstacle term and its index (-1 without obstacles).
  double obstacle_field(Vec2d q, long* which = nullptr) const {
    double best = kInfinity;
    long arg = -1;
    for (std::size_t i = 0; i < problem_.obstacles.size(); ++i) {
      const double d = point_distance(q, problem_.obstacles[i]) - problem_.robot_radius;
      if (d < best) {
        best = d;
        arg = static_cast<long>(i);
      }
    }
    if (which) *which = arg;
    return best;
  }

  // The unit gradient of term `which` at q (outward from the obstacle).
  Vec2d gradient(Vec2d q, long which) const {
    if (which <= kFirstSide) {
      const Vec2d n[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      return n[kFirstSide - which];
    }
    if (which < 0) return {0, 0};
    const Obstacle& obstacle = problem_.obstacles[static_cast<std::size_t>(which)];
    if (obstacle.shape == ObstacleShape::circle) {
      const Vec2d r = q - obstacle.center;
      const double len = norm(r);
      return len > 0 ? (r * (1 / len)) : Vec2d{1, 0};
    }
    // Outside a convex shape the distance is C1 with a unit gradient: central differences.
    const double h = 1e-4 * offset_;
    const Vec2d g{
        point_distance({q.x + h, q.y}, obstacle) - point_distance({q.x - h, q.y}, obstacle),
        point_distance({q.x, q.y + h}, obstacle) - point_distance({q.x, q.y - h}, obstacle)};
    const double len = norm(g);
    return len > 0 ? (g * (1 / len)) : Vec2d{1, 0};
  }

  // The exact clearance of segment [a, b] from the inflated obstacles.
  double chord_clearance(Vec2d a, Vec2d b) const {
    double best = kInfinity;
    for (const Obstacle& obstacle : problem_.obstacles)
      best = std::min(best, segment_distance(a, b, obstacle) - problem_.robot_radius);
    return best;
  }

  bool inside_bounds(Vec2d q) const {
    if (!problem_.bounds) return true;
    const Bounds& bounds = *problem_.bounds;
    return q.x >= bounds.min.x && q.x <= bounds.max.x && q.y >= bounds.min.y && q.y <= bounds.max.y;
  }

  Vec2d clamp_to_bounds(Vec2d q) const {
    if (!problem_.bounds) return q;
    const Bounds& bounds = *problem_.bounds;
    return {std::clamp(q.x, bounds.min.x, bounds.max.x),
            std::clamp(q.y, bounds.min.y, bounds.max.y)};
  }

  // The two smallest terms of f at q: (value, which); which == -1 when absent.
  struct Terms {
    double v1 = kInfinity, v2 = kInfinity;
    long k1 = -1, k2 = -1;
  };
  Terms terms(Vec2d q) const {
    Terms smallest;
    auto consider = [&smallest](double v, long k) {
      if (v < smallest.v1) {
        smallest.v2 = smallest.v1;
        smallest.k2 = smallest.k1;
        smallest.v1 = v;
        smallest.k1 = k;
      } else if (v < smallest.v2) {
        smallest.v2 = v;
        smallest.k2 = k;
      }
    };
    for (std::size_t i = 0; i < problem_.obstacles.size(); ++i)
      consider(point_distance(q, problem_.obstacles[i]) - problem_.robot_radius,
               static_cast<long>(i));
    if (problem_.bounds) {
      const Bounds& bounds = *problem_.bounds;
      const double side[4] = {q.x - bounds.min.x, bounds.max.x - q.x, q.y - bounds.min.y,
                              bounds.max.y - q.y};
      for (long i = 0; i < 4; ++i) consider(side[i] + offset_, kFirstSide - i);
    }
    return smallest;
  }

  // Moves q onto the level f = offset: along the gradient of the smallest term, or, where
  // two terms are both at or below the level (a concave corner of the union), onto the
  // intersection of their levels by a 2x2 Newton step.
  Vec2d project(Vec2d q) const {
    const double tol = 1e-3 * offset_;
    for (int i = 0; i < 40; ++i) {
      const Terms smallest = terms(q);
      if (smallest.k1 == -1) break;
      if (std::abs(smallest.v1 - offset_) < tol && smallest.v2 > offset_ - tol) break;
      const Vec2d g1 = gradient(q, smallest.k1);
      if (smallest.k2 != -1 && smallest.v2 < offset_ + tol) {
        const Vec2d g2 = gradient(q, smallest.k2);
        const double det = cross(g1, g2);
        if (std::abs(det) > 1e-6) {
          const double r1 = offset_ - smallest.v1, r2 = offset_ - smallest.v2;
          q = q + Vec2d{(r1 * g2.y - r2 * g1.y) / det, (g1.x * r2 - g2.x * r1) / det};
          continue;
        }
      }
      q = q - (g1 * (smallest.v1 - offset_));
    }
    return clamp_to_bounds(q);
  }

  Vec2d field_gradient(Vec2d q) const { return gradient(q, terms(q).k1); }
  double smallest_term(Vec2d q) const { return terms(q).v1; }

  // Directions for the walk at q (on the level): along the boundary of the smallest
  // term, with the obstacle on the chosen side; when a second term is within `reach`
  // (at a concave corner of the two), also along that one, the one leading away from the other
  // first.
  int tangents(Vec2d q, bool obstacle_on_left, double reach, Vec2d out[2]) const {
    auto along = [obstacle_on_left](Vec2d g) {
      return obstacle_on_left ? Vec2d{-g.y, g.x} : Vec2d{g.y, -g.x};
    };
    const Terms smallest = terms(q);
    const Vec2d g1 = gradient(q, smallest.k1);
    out[0] = along(g1);
    if (smallest.k2 == -1 || smallest.v2 > offset_ + reach) return 1;
    const Vec2d g2 = gradient(q, smallest.k2);
    out[1] = along(g2);
    if (dot(out[1], g1) > dot(out[0], g2)) std::swap(out[0], out[1]);
    return 2;
  }

 private:
  const Problem& problem_;
  double offset_;
};

}  // namespace

const char* to_string(Bug2Status status) {
  switch (status) {
    case Bug2Status::goal_reached: return "goal_reached";
    case Bug2Status::trapped: return "trapped";
    case Bug2Status::step_limit: return "step_limit";
    case Bug2Status::time_limit: return "time_limit";
    case Bug2Status::check_failed: return "check_failed";
  }
  return "unknown";
}

namespace {

// Bug2 on a validated problem in its frame (map_frame.hpp): along the m-line until an
// obstacle is hit, then along the boundary of the union until the m-line is met closer
// to the goal, and again, until the goal, a return to the hit point (trapped) or a
// budget ends the walk.
class Bug2Walk {
 public:
  Bug2Walk(const Problem& problem, const Bug2Options& options)
      : problem_(problem),
        options_(options),
        begin_(Clock::now()),
        // A huge limit means none: no overflow in the time point (deadline.hpp).
        deadline_(begin_, options.time_limit_s),
        offset_(options.relative_offset * map_size(problem)),
        max_step_(options.relative_max_step * map_size(problem)),
        min_step_(1e-2 * offset_),
        world_(problem, offset_),
        start_(problem.start),
        goal_(problem.goal),
        mline_(goal_ - start_),
        mline_len2_(dot(mline_, mline_)) {
    result_.path.push_back(start_);
  }

  Bug2Result run() {
    Vec2d q = start_;
    for (;;) {
      Vec2d hit_point{};
      if (!march_to_obstacle(q, hit_point)) return finish(Bug2Status::goal_reached, "");
      push(hit_point);
      // An obstacle just short of the goal: the rest of the way may still be free.
      if (world_.chord_clearance(hit_point, goal_) >= 0)
        return finish(Bug2Status::goal_reached, "");
      ++result_.hits;
      if (!follow_boundary(hit_point, q)) return result_;
    }
  }

 private:
  void push(Vec2d q) {
    const Vec2d& last = result_.path.back();
    if (q.x != last.x || q.y != last.y) result_.path.push_back(q);
  }

  // The walk's result with its status, detail, length and time; a success ends at the
  // goal and has passed the exact check.
  Bug2Result finish(Bug2Status status, std::string detail) {
    end(status, std::move(detail));
    return result_;
  }
  // finish() for the steps inside the walk: false, "the walk has ended".
  bool end(Bug2Status status, std::string detail) {
    result_.status = status;
    result_.detail = std::move(detail);
    if (status == Bug2Status::goal_reached) {
      push(goal_);
      const PathCheck check = check_path(problem_, result_.path);
      if (!check.ok) {
        result_.status = Bug2Status::check_failed;
        result_.detail = "the Bug2 polyline failed the exact check: " + check.message;
      }
    }
    result_.length = path_length(result_.path);
    result_.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - begin_).count();
    return false;
  }

  // Along the m-line from q by sphere tracing (f is the exact distance to the union):
  // the point where it comes within kHitLevel of the offset, or false when the goal is
  // reached first.
  bool march_to_obstacle(Vec2d q, Vec2d& hit_point) const {
    const Vec2d to_goal = goal_ - q;
    const double remaining = norm(to_goal);
    const Vec2d u = to_goal * (1 / remaining);
    double s = 0;
    bool hit = false;
    for (long it = 0; it < 1000000; ++it) {
      const double f = world_.obstacle_field(q + (u * s));
      if (f - kHitLevel * offset_ <= 1e-3 * offset_) {
        hit = true;
        break;
      }
      s += f - kHitLevel * offset_;
      if (s >= remaining) break;
    }
    if (!hit) return false;
    hit_point = q + (u * s);
    return true;
  }

  // Follows the boundary of the union from the hit point until the m-line is met closer
  // to the goal (true, `leave_point` where), or the walk ends (false).
  bool follow_boundary(Vec2d hit_point, Vec2d& leave_point) {
    const double hit_distance = norm(goal_ - hit_point);
    Vec2d p = world_.project(hit_point);
    if (world_.chord_clearance(hit_point, p) < 0)
      return end(Bug2Status::check_failed, "the projection onto the boundary collided");
    push(p);
    const Vec2d first = p;
    bool away = false;
    double h = max_step_;
    for (;;) {
      if (++result_.boundary_steps > options_.max_boundary_steps)
        return end(Bug2Status::step_limit, "the boundary-step budget ran out");
      if ((result_.boundary_steps & 63) == 0 &&
          (deadline_.passed() || (options_.should_stop && options_.should_stop())))
        return end(Bug2Status::time_limit, "the time budget ran out");
      Vec2d next{};
      if (!boundary_step(p, h, next))
        return end(Bug2Status::check_failed, "no collision-free boundary step");
      if (leaves_at_mline(p, next, hit_distance, leave_point)) {
        push(leave_point);
        return true;
      }
      // Trapped: back at the hit point after having left its neighbourhood.
      away = away || norm(p - first) > 10 * offset_;
      if (away && (point_segment_distance(first, p, next) < 2 * offset_ ||
                   point_segment_distance(hit_point, p, next) < 2 * offset_)) {
        push(next);
        return end(Bug2Status::trapped, "the boundary walk came back to hit point " +
                                            std::to_string(result_.hits) +
                                            ": the goal is not reachable");
      }
      push(next);
      p = next;
      h = std::min(1.5 * h, max_step_);
    }
  }

  // The next boundary point from p: a step of h along one of the boundary's directions
  // there, h halving until one is accepted; false when none is at the smallest step.
  bool boundary_step(Vec2d p, double& h, Vec2d& next) const {
    const World::Terms at_p = world_.terms(p);
    Vec2d directions[2];
    const int n_directions =
        world_.tangents(p, options_.obstacle_on_left, 0.05 * offset_, directions);
    for (;;) {
      for (int d = 0; d < n_directions; ++d)
        if (step_accepted(p, directions[d], h, at_p, next)) return true;
      if (h < min_step_) return false;
      h *= 0.5;
    }
  }

  // A step of h from p along t, projected onto the level (`next`): accepted when its
  // chord keeps kChordKeep of the offset, runs forward and smoothly, and stays on the
  // boundary, or below the smallest step, when it is merely free, forward and on it.
  bool step_accepted(Vec2d p, Vec2d t, double h, const World::Terms& at_p, Vec2d& next) const {
    next = world_.project(p + (t * h));
    const double clearance = world_.chord_clearance(p, next);
    Vec2d tn[2];
    world_.tangents(next, options_.obstacle_on_left, 0, tn);
    // The chord's midpoint must not lie out in free space: that would be a jump
    // across a gap to another part of the boundary.
    const double chord = norm(next - p);
    bool on_boundary =
        world_.smallest_term((p + next) * 0.5) - offset_ <= 0.05 * chord + 2e-3 * offset_;
    // Forward along t (a projection may land behind p), and no sharp turn.
    const bool forward = dot((next - p), t) > 0.5 * chord;
    const bool smooth = dot(t, tn[0]) >= kMinTangentCosine && chord > 0.25 * h && forward;
    // Stay on the same piece of boundary, or turn at a corner with a term that is
    // already at the level here: no hopping across a narrow gap.
    const World::Terms at_next = world_.terms(next);
    const double near_level = 1.05 * offset_;
    const bool same_piece = at_next.k1 == at_p.k1 ||
                            (at_next.k1 == at_p.k2 && at_p.v2 <= near_level) ||
                            (at_next.k2 == at_p.k1 && at_next.v2 <= near_level);
    on_boundary = on_boundary && same_piece;
    if (clearance >= kChordKeep * offset_ && smooth && on_boundary) return true;
    return h < min_step_ && clearance >= 0 && on_boundary && forward && chord > 0.1 * h &&
           world_.inside_bounds(next);
  }

  // Where the chord p -> next crosses the m-line closer to the goal than the hit point
  // (by more than the offset), heading into free space: the walk leaves there.
  bool leaves_at_mline(Vec2d p, Vec2d next, double hit_distance, Vec2d& leave_point) const {
    const double side_p = cross(mline_, (p - start_)), side_n = cross(mline_, (next - start_));
    if (!((side_p < 0) != (side_n < 0) || side_n == 0)) return false;
    const double w = side_p == side_n ? 1.0 : side_p / (side_p - side_n);
    const Vec2d x = p + ((next - p) * w);
    const double tau = dot((x - start_), mline_) / mline_len2_;
    const Vec2d towards = goal_ - x;
    if (!(tau >= 0 && tau <= 1 && norm(towards) < hit_distance - offset_ &&
          dot(world_.field_gradient(x), towards) > 0))
      return false;
    leave_point = x;
    return true;
  }

  const Problem& problem_;
  const Bug2Options& options_;
  const Clock::time_point begin_;
  const detail::Deadline deadline_;
  const double offset_;
  const double max_step_;
  const double min_step_;
  const World world_;
  const Vec2d start_, goal_;
  const Vec2d mline_;
  const double mline_len2_;
  Bug2Result result_;
};

Bug2Result bug2_in_frame(const Problem& problem, const Bug2Options& options) {
  return Bug2Walk(problem, options).run();
}

}  // namespace

Bug2Result bug2(const Problem& problem, const Bug2Options& options) {
  validate(problem, PlannerParameters{});
  const detail::MapFrame frame = detail::frame_for(problem);
  if (frame.identity) return bug2_in_frame(problem, options);
  // A map the frame moves walks there; its polyline comes back in world units with the
  // world's start and goal, and is checked again against the world's shapes.
  Bug2Result result = bug2_in_frame(detail::to_frame(problem, frame), options);
  result.length = path_length(result.path) / frame.scale;
  for (Vec2d& v : result.path) v = frame.to_world(v);
  if (!result.path.empty()) result.path.front() = problem.start;
  if (result.success()) {
    result.path.back() = problem.goal;
    const PathCheck check = check_path(problem, result.path);
    if (!check.ok) {
      result.status = Bug2Status::check_failed;
      result.detail = "the Bug2 polyline failed the exact check: " + check.message;
    }
  }
  return result;
}

}  // namespace homotopath
