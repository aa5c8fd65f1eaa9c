// check_path() and path_is_clear(): a polyline's verdict (endpoints, bounds, clearance
// from every true obstacle) and its message. Obstacles far from groups of segments are
// ruled out by boxes before any distance is worked out (distance.cpp).
#include "homotopath/path_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/map_frame.hpp"
#include "geometry/number_text.hpp"
#include "geometry/path_check_near.hpp"
#include "geometry/scratch_paths.hpp"

namespace homotopath {

namespace {

// An obstacle's centre, the radius of a circle about it that holds it, and its
// axis-aligned bounding box (which holds a long wall far more tightly).
struct ObstacleReach {
  Vec2d center;
  double reach;
  Vec2d lo, hi;
  explicit ObstacleReach(const PreparedObstacle& obstacle)
      : center(obstacle.center),
        reach(obstacle.circle ? obstacle.radius
                              : std::hypot(obstacle.half_width, obstacle.half_height)) {
    lo = center - obstacle.extent;
    hi = center + obstacle.extent;
  }
  // Whether no point of the box is nearer to the obstacle than `distance` (squared
  // distances: this runs for every obstacle and group of segments).
  bool box_at_least(const std::pair<Vec2d, Vec2d>& box, double distance) const {
    const double dx = std::max({box.first.x - center.x, 0.0, center.x - box.second.x});
    const double dy = std::max({box.first.y - center.y, 0.0, center.y - box.second.y});
    const double needed = distance + reach;
    if (needed <= 0 || dx * dx + dy * dy >= needed * needed) return true;
    // Apart from the bounding box by g > 0: every point is outside, at g or more
    // (touching it, g = 0, says nothing: a point may be inside).
    const double gx = std::max({box.first.x - hi.x, 0.0, lo.x - box.second.x});
    const double gy = std::max({box.first.y - hi.y, 0.0, lo.y - box.second.y});
    const double g2 = gx * gx + gy * gy;
    return g2 > 0 && (distance <= 0 || g2 >= distance * distance);
  }
};

// Whether no point of the box is nearer to the obstacle than `distance`, by a circle
// about its centre that holds it (for a rectangle one of radius (w + h) / 2, no root):
// the first test for every obstacle, before any set-up.
bool far_from_box(const Obstacle& obstacle, const std::pair<Vec2d, Vec2d>& box, double distance) {
  const double dx =
      std::max({box.first.x - obstacle.center.x, 0.0, obstacle.center.x - box.second.x});
  const double dy =
      std::max({box.first.y - obstacle.center.y, 0.0, obstacle.center.y - box.second.y});
  const double needed = distance + (obstacle.shape == ObstacleShape::circle
                                        ? obstacle.radius
                                        : 0.5 * (obstacle.size.x + obstacle.size.y));
  return needed <= 0 || dx * dx + dy * dy >= needed * needed;
}

// Segments in groups of kGroup share a bounding box (first), and the path has one too
// (last): an obstacle that no box comes near enough to matter is skipped, most of
// them by the path's box alone.
constexpr std::size_t kGroup = 8;
// The clock is read (CheckStop) once per this many obstacles.
constexpr std::size_t kObstaclesPerClockRead = 64;

using BoxList = detail::ScratchVector<std::pair<Vec2d, Vec2d>>;

template <class Path>
BoxList group_boxes(const Path& path) {
  const std::size_t segments = path.size() > 1 ? path.size() - 1 : 1;
  BoxList groups;
  groups.reserve((segments + kGroup - 1) / kGroup + 1);
  Vec2d path_lo = path.front(), path_hi = path.front();
  for (std::size_t g = 0; g < segments; g += kGroup) {
    const std::size_t end = std::min(segments, g + kGroup);
    Vec2d lo = path[g], hi = path[g];
    for (std::size_t i = g; i <= std::min(end, path.size() - 1); ++i) {
      lo = {std::min(lo.x, path[i].x), std::min(lo.y, path[i].y)};
      hi = {std::max(hi.x, path[i].x), std::max(hi.y, path[i].y)};
    }
    groups.push_back({lo, hi});
    path_lo = {std::min(path_lo.x, lo.x), std::min(path_lo.y, lo.y)};
    path_hi = {std::max(path_hi.x, hi.x), std::max(path_hi.y, hi.y)};
  }
  groups.push_back({path_lo, path_hi});
  return groups;
}

// Calls visit(i, d) with segment i's distance d to the obstacle for the segments of the
// groups not ruled out by `at_least(box)`; stops when visit returns false.
template <class Path, class AtLeast, class Visit>
bool visit_segments(const Path& path, const BoxList& groups, const PreparedObstacle& obstacle,
                    AtLeast&& at_least, Visit&& visit) {
  if (at_least(groups.back())) return true;
  const std::size_t segments = path.size() > 1 ? path.size() - 1 : 1;
  for (std::size_t gi = 0; gi + 1 < groups.size(); ++gi) {
    if (at_least(groups[gi])) continue;
    const std::size_t g = gi * kGroup, end = std::min(segments, g + kGroup);
    for (std::size_t i = g; i < end; ++i) {
      const Vec2d a = path[i], b = path.size() > 1 ? path[i + 1] : path[i];
      if (!visit(i, segment_distance(a, b, obstacle))) return false;
    }
  }
  return true;
}

// The first vertex that is not finite, or -1.
template <class Path>
long first_non_finite(const Path& path) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].x) || !std::isfinite(path[i].y)) return static_cast<long>(i);
  return -1;
}

// The first vertex outside the bounds, or -1.
template <class Path>
long first_outside(const Problem& problem, const Path& path) {
  if (!problem.bounds) return -1;
  const Bounds& bounds = *problem.bounds;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec2d p = path[i];
    if (p.x < bounds.min.x || p.x > bounds.max.x || p.y < bounds.min.y || p.y > bounds.max.y)
      return static_cast<long>(i);
  }
  return -1;
}

template <class Path>
bool path_is_clear_of(const Problem& problem, const Path& path) {
  if (path.empty() || first_non_finite(path) >= 0 || first_outside(problem, path) >= 0)
    return false;
  const BoxList groups = group_boxes(path);
  const double r = problem.robot_radius;
  for (const Obstacle& obstacle : problem.obstacles) {
    if (far_from_box(obstacle, groups.back(), r)) continue;
    const PreparedObstacle prepared(obstacle);
    const ObstacleReach reach(prepared);
    const bool clear = visit_segments(
        path, groups, prepared,
        [&](const std::pair<Vec2d, Vec2d>& box) { return reach.box_at_least(box, r); },
        [&](std::size_t, double d) { return d >= r; });  // NaN is no clearance
    if (!clear) return false;
  }
  return true;
}

template <class Path>
double length_of(const Path& path) {
  double s = 0;
  for (std::size_t i = 1; i < path.size(); ++i) s += norm(path[i] - path[i - 1]);
  return s;
}

// The first vertex beyond the supported range (map_frame.hpp), or -1.
long first_out_of_range(const std::vector<Vec2d>& path) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!(std::fabs(path[i].x) <= detail::kLargestMagnitude &&
          std::fabs(path[i].y) <= detail::kLargestMagnitude))
      return static_cast<long>(i);
  return -1;
}

// The box of a problem (map, start and goal) and a path of finite vertices, and whether
// the map's smallest length is at least kSmallestRelativeLength of it: the frame then
// resolves every distance that decides the check.
struct PathBox {
  detail::FrameBox box;
  bool resolvable = true;
};

PathBox box_with_path(const Problem& problem, const std::vector<Vec2d>& path) {
  const detail::MapExtent extent = detail::map_extent(problem);
  PathBox with_path{detail::box_with_endpoints(extent, problem)};
  detail::FrameBox& box = with_path.box;
  for (const Vec2d& v : path) box.include(v);
  with_path.resolvable =
      extent.smallest_length >=
      detail::kSmallestRelativeLength * std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  return with_path;
}

}  // namespace

bool path_is_clear(const Problem& problem, const std::vector<Vec2d>& path) {
  if (first_non_finite(path) >= 0 || first_out_of_range(path) >= 0) return false;
  const PathBox with_path = box_with_path(problem, path);
  if (!with_path.resolvable) return false;
  const detail::MapFrame frame = detail::frame_for(with_path.box);
  if (frame.identity) return path_is_clear_of(problem, path);
  return path_is_clear_of(detail::to_frame(problem, frame), detail::to_frame(path, frame));
}
bool path_is_clear(const Problem& problem, const detail::ScratchVector<Vec2d>& path) {
  return path_is_clear_of(problem, path);
}
double path_length(const std::vector<Vec2d>& path) {
  return length_of(path);
}
double path_length(const detail::ScratchVector<Vec2d>& path) {
  return length_of(path);
}

namespace {

// The smallest distance from the path's segments to a true obstacle, with the segment
// and obstacle it is found at (in `check`). An obstacle that no box comes nearer to than
// the best distance so far cannot change the minimum: the result is exact.
double nearest_obstacle_distance(const Problem& problem, const std::vector<Vec2d>& path,
                                 PathCheck& check, const detail::CheckStop& stop) {
  const BoxList groups = group_boxes(path);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < problem.obstacles.size(); ++k) {
    if (stop.asked && k % kObstaclesPerClockRead == 0 && (*stop.asked)()) {
      stop.stopped = true;
      return best;
    }
    if (far_from_box(problem.obstacles[k], groups.back(), best)) continue;
    const PreparedObstacle prepared(problem.obstacles[k]);
    const ObstacleReach reach(prepared);
    visit_segments(
        path, groups, prepared,
        [&](const std::pair<Vec2d, Vec2d>& box) { return reach.box_at_least(box, best); },
        [&](std::size_t i, double d) {
          if (d < best) {
            best = d;
            check.closest_segment = i;
            check.closest_obstacle = static_cast<long>(k);
          }
          return true;
        });
  }
  return best;
}

// The message of the first condition that fails, in the order the conditions are
// documented; `length_to_world` turns the clearance back into world units.
std::string failure_message(const PathCheck& check, long outside_vertex, double length_to_world) {
  if (!check.starts_at_start) return "the path does not begin at the start";
  if (!check.ends_at_goal) return "the path does not end at the goal";
  if (!check.collision_free)
    return "segment " + std::to_string(check.closest_segment) + " cuts obstacle " +
           std::to_string(check.closest_obstacle) + " (clearance " +
           detail::number_text(check.min_clearance * length_to_world) + ")";
  if (!check.inside_bounds)
    return "vertex " + std::to_string(outside_vertex) + " lies outside the bounds";
  return "";
}

// check_path() of a problem and path in their frame; `endpoint_tolerance` in the frame's
// units, `length_to_world` for the clearance in the message.
PathCheck check_path_in_frame(const Problem& problem, const std::vector<Vec2d>& path,
                              double endpoint_tolerance, double length_to_world,
                              const detail::CheckStop& stop) {
  PathCheck check;
  check.min_clearance = std::numeric_limits<double>::infinity();
  if (path.empty()) {
    check.message = "the path is empty";
    return check;
  }
  const auto near = [&](Vec2d p, Vec2d q) { return norm(p - q) <= endpoint_tolerance; };
  check.starts_at_start = near(path.front(), problem.start);
  check.ends_at_goal = near(path.back(), problem.goal);

  const long non_finite = first_non_finite(path);
  if (non_finite >= 0) {
    check.message = "vertex " + std::to_string(non_finite) + " is not finite";
    return check;
  }
  const long outside_vertex = first_outside(problem, path);
  check.inside_bounds = outside_vertex < 0;

  check.min_clearance =
      nearest_obstacle_distance(problem, path, check, stop) - problem.robot_radius;
  if (stop.stopped) return PathCheck{};
  check.collision_free = check.min_clearance >= 0;  // NaN is no clearance
  check.message = failure_message(check, outside_vertex, length_to_world);
  check.ok =
      check.starts_at_start && check.ends_at_goal && check.collision_free && check.inside_bounds;
  return check;
}

}  // namespace

PathCheck check_path(const Problem& problem, const std::vector<Vec2d>& path,
                     double endpoint_tolerance) {
  return detail::check_path(problem, path, endpoint_tolerance, detail::CheckStop{});
}

namespace detail {

PathCheck check_path(const Problem& problem, const std::vector<Vec2d>& path,
                     double endpoint_tolerance, const CheckStop& stop) {
  const long far_vertex = first_non_finite(path) >= 0 ? -1 : first_out_of_range(path);
  if (far_vertex >= 0) {
    PathCheck unchecked;
    unchecked.message = "vertex " + std::to_string(far_vertex) +
                        " lies beyond the supported range of +-1e300 (not checked)";
    return unchecked;
  }
  const PathBox with_path = first_non_finite(path) >= 0 ? PathBox{} : box_with_path(problem, path);
  const detail::FrameBox& box = with_path.box;
  if (!with_path.resolvable) {
    PathCheck unchecked;
    unchecked.message =
        "the path reaches so far from the map that its smallest obstacle is below "
        "1e-150 of their size (not checked)";
    return unchecked;
  }
  const detail::MapFrame frame = detail::frame_for(box);
  // The endpoints of a path on a map smaller than 1 must be within 1e-9 of its size.
  if (!box.empty())
    endpoint_tolerance =
        std::min(endpoint_tolerance, 1e-9 * std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y));
  if (frame.identity) return check_path_in_frame(problem, path, endpoint_tolerance, 1, stop);
  PathCheck check =
      check_path_in_frame(detail::to_frame(problem, frame), detail::to_frame(path, frame),
                          endpoint_tolerance * frame.scale, 1 / frame.scale, stop);
  check.min_clearance /= frame.scale;
  return check;
}

}  // namespace detail

}  // namespace homotopath
