#include "homotopath/path_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/map_frame.hpp"
#include "scratch/scratch_paths.hpp"

namespace homotopath {

namespace {

// A point in the rectangle's frame: u along the rotated width, v along the height.
Vec2d to_local(const PreparedObstacle& o, Vec2d p) {
  const Vec2d d = p - o.center;
  return {d.x * o.cos_angle + d.y * o.sin_angle, -d.x * o.sin_angle + d.y * o.cos_angle};
}

// Signed distance to the axis-aligned box [-hw, hw] x [-hh, hh].
double box_signed_distance(Vec2d p, double hw, double hh) {
  const double qx = std::fabs(p.x) - hw, qy = std::fabs(p.y) - hh;
  const double outside = norm(Vec2d{std::max(qx, 0.0), std::max(qy, 0.0)});
  return outside + std::min(std::max(qx, qy), 0.0);
}

// Liang-Barsky: the parameter interval of segment a + t (b - a) inside the box.
bool clip_to_box(Vec2d a, Vec2d b, double hw, double hh, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double s[2] = {a.x, a.y};
  const double h[2] = {hw, hh};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (std::fabs(s[k]) > h[k]) return false;
      continue;
    }
    double ta = (-h[k] - s[k]) / d[k], tb = (h[k] - s[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

double segment_box_distance(Vec2d a, Vec2d b, double hw, double hh) {
  double t0, t1;
  if (clip_to_box(a, b, hw, hh, t0, t1)) {
    // Inside, the signed distance max(|u| - hw, |v| - hh) is piecewise linear in t:
    // its minimum is at the clip ends or where a piece changes.
    const Vec2d d = b - a;
    double candidates[8] = {t0, t1};
    int n = 2;
    if (d.x != 0) candidates[n++] = -a.x / d.x;
    if (d.y != 0) candidates[n++] = -a.y / d.y;
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2) {
        // su u - hw = sv v - hh
        const double den = su * d.x - sv * d.y;
        if (den != 0) candidates[n++] = (sv * a.y - su * a.x + hw - hh) / den;
      }
    double best = 0;
    for (int i = 0; i < n; ++i) {
      const double t = candidates[i];
      if (t < t0 || t > t1) continue;
      best = std::min(best, box_signed_distance({a.x + t * d.x, a.y + t * d.y}, hw, hh));
    }
    return best;
  }
  double best = std::min(box_signed_distance(a, hw, hh), box_signed_distance(b, hw, hh));
  const Vec2d corners[4] = {{hw, hh}, {-hw, hh}, {-hw, -hh}, {hw, -hh}};
  for (const Vec2d& c : corners) best = std::min(best, point_segment_distance(c, a, b));
  return best;
}

// An obstacle's centre, the radius of a circle about it that holds it, and its
// axis-aligned bounding box (which holds a long wall far more tightly).
struct ObstacleReach {
  Vec2d center;
  double reach;
  Vec2d lo, hi;
  explicit ObstacleReach(const PreparedObstacle& o)
      : center(o.center), reach(o.circle ? o.radius : std::hypot(o.half_width, o.half_height)) {
    lo = center - o.extent;
    hi = center + o.extent;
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
bool far_from_box(const Obstacle& o, const std::pair<Vec2d, Vec2d>& box, double distance) {
  const double dx = std::max({box.first.x - o.center.x, 0.0, o.center.x - box.second.x});
  const double dy = std::max({box.first.y - o.center.y, 0.0, o.center.y - box.second.y});
  const double needed =
      distance + (o.shape == ObstacleShape::circle ? o.radius : 0.5 * (o.size.x + o.size.y));
  return needed <= 0 || dx * dx + dy * dy >= needed * needed;
}

// Segments in groups of kGroup share a bounding box (first), and the path has one too
// (last): an obstacle that no box comes near enough to matter is skipped, most of
// them by the path's box alone.
constexpr std::size_t kGroup = 8;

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
bool visit_segments(const Path& path, const BoxList& groups, const PreparedObstacle& po,
                    AtLeast&& at_least, Visit&& visit) {
  if (at_least(groups.back())) return true;
  const std::size_t segments = path.size() > 1 ? path.size() - 1 : 1;
  for (std::size_t gi = 0; gi + 1 < groups.size(); ++gi) {
    if (at_least(groups[gi])) continue;
    const std::size_t g = gi * kGroup, end = std::min(segments, g + kGroup);
    for (std::size_t i = g; i < end; ++i) {
      const Vec2d a = path[i], b = path.size() > 1 ? path[i + 1] : path[i];
      if (!visit(i, segment_distance(a, b, po))) return false;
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
  const Bounds& b = *problem.bounds;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec2d p = path[i];
    if (p.x < b.min.x || p.x > b.max.x || p.y < b.min.y || p.y > b.max.y)
      return static_cast<long>(i);
  }
  return -1;
}

}  // namespace

PreparedObstacle::PreparedObstacle(const Obstacle& o)
    : circle(o.shape == ObstacleShape::circle), center(o.center), radius(o.radius) {
  if (circle) {
    extent = {radius, radius};
    return;
  }
  half_width = o.size.x / 2;
  half_height = o.size.y / 2;
  // Axis-aligned walls are common: no trigonometry for them (cos 0 and sin 0 are exact).
  if (o.angle_deg == 0) {
    extent = {half_width, half_height};
    return;
  }
  const double psi = o.angle_deg * kPi / 180;
  cos_angle = std::cos(psi);
  sin_angle = std::sin(psi);
  const double c = std::fabs(cos_angle), s = std::fabs(sin_angle);
  // A rounding margin: the box must hold the rectangle, not cut its corners.
  extent = Vec2d{c * half_width + s * half_height, s * half_width + c * half_height} * (1 + 1e-12);
}

std::vector<PreparedObstacle> prepare_obstacles(const std::vector<Obstacle>& obstacles) {
  return {obstacles.begin(), obstacles.end()};
}

double point_distance(Vec2d p, const PreparedObstacle& o) {
  if (o.circle) return norm(p - o.center) - o.radius;
  return box_signed_distance(to_local(o, p), o.half_width, o.half_height);
}

double segment_distance(Vec2d a, Vec2d b, const PreparedObstacle& o) {
  if (o.circle) return point_segment_distance(o.center, a, b) - o.radius;
  return segment_box_distance(to_local(o, a), to_local(o, b), o.half_width, o.half_height);
}

bool segment_within(Vec2d a, Vec2d b, const PreparedObstacle& o, double distance) {
  // A coordinate gap beyond `distance` between the segment's box and the shape's is a
  // lower bound of the distance (most calls, from chords and routes, end here).
  const double reach_x = o.extent.x + distance, reach_y = o.extent.y + distance;
  if (std::min(a.x, b.x) - o.center.x > reach_x || o.center.x - std::max(a.x, b.x) > reach_x ||
      std::min(a.y, b.y) - o.center.y > reach_y || o.center.y - std::max(a.y, b.y) > reach_y)
    return false;
  if (o.circle || !(distance > 0)) return segment_distance(a, b, o) < distance;
  // Chebyshev distance <= Euclidean: a segment that misses the box grown by `distance`
  // on every side is no nearer than that; one that meets the box itself is at 0.
  const Vec2d la = to_local(o, a), lb = to_local(o, b);
  double t0, t1;
  if (!clip_to_box(la, lb, o.half_width + distance, o.half_height + distance, t0, t1)) return false;
  if (clip_to_box(la, lb, o.half_width, o.half_height, t0, t1)) return true;
  return segment_box_distance(la, lb, o.half_width, o.half_height) < distance;
}

double point_distance(Vec2d p, const Obstacle& o) {
  return point_distance(p, PreparedObstacle(o));
}

double segment_distance(Vec2d a, Vec2d b, const Obstacle& o) {
  return segment_distance(a, b, PreparedObstacle(o));
}

namespace {

template <class Path>
bool path_is_clear_of(const Problem& problem, const Path& path) {
  if (path.empty() || first_non_finite(path) >= 0 || first_outside(problem, path) >= 0)
    return false;
  const BoxList groups = group_boxes(path);
  const double r = problem.robot_radius;
  for (const Obstacle& o : problem.obstacles) {
    if (far_from_box(o, groups.back(), r)) continue;
    const PreparedObstacle po(o);
    const ObstacleReach reach(po);
    const bool clear = visit_segments(
        path, groups, po,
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
  PathBox b{detail::box_with_endpoints(extent, problem)};
  for (const Vec2d& v : path) b.box.include(v);
  b.resolvable =
      extent.smallest_length >=
      detail::kSmallestRelativeLength * std::max(b.box.hi.x - b.box.lo.x, b.box.hi.y - b.box.lo.y);
  return b;
}

// A clearance for a message, in few digits.
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

bool path_is_clear(const Problem& problem, const std::vector<Vec2d>& path) {
  if (first_non_finite(path) >= 0 || first_out_of_range(path) >= 0) return false;
  const PathBox b = box_with_path(problem, path);
  if (!b.resolvable) return false;
  const detail::MapFrame frame = detail::frame_for(b.box);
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

// check_path() of a problem and path in their frame; `endpoint_tolerance` in the frame's
// units, `length_to_world` for the clearance in the message.
PathCheck check_path_in_frame(const Problem& problem, const std::vector<Vec2d>& path,
                              double endpoint_tolerance, double length_to_world) {
  PathCheck c;
  c.min_clearance = std::numeric_limits<double>::infinity();
  if (path.empty()) {
    c.message = "the path is empty";
    return c;
  }
  const auto near = [&](Vec2d p, Vec2d q) { return norm(p - q) <= endpoint_tolerance; };
  c.starts_at_start = near(path.front(), problem.start);
  c.ends_at_goal = near(path.back(), problem.goal);

  const long non_finite = first_non_finite(path);
  if (non_finite >= 0) {
    c.message = "vertex " + std::to_string(non_finite) + " is not finite";
    return c;
  }
  const long outside_vertex = first_outside(problem, path);
  c.inside_bounds = outside_vertex < 0;

  // An obstacle that no box comes nearer to than the best clearance so far cannot
  // change the minimum: the result is exact.
  const BoxList groups = group_boxes(path);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < problem.obstacles.size(); ++k) {
    if (far_from_box(problem.obstacles[k], groups.back(), best)) continue;
    const PreparedObstacle po(problem.obstacles[k]);
    const ObstacleReach reach(po);
    visit_segments(
        path, groups, po,
        [&](const std::pair<Vec2d, Vec2d>& box) { return reach.box_at_least(box, best); },
        [&](std::size_t i, double d) {
          if (d < best) {
            best = d;
            c.closest_segment = i;
            c.closest_obstacle = static_cast<long>(k);
          }
          return true;
        });
  }
  c.min_clearance = best - problem.robot_radius;
  c.collision_free = c.min_clearance >= 0;  // NaN is no clearance

  if (!c.starts_at_start) {
    c.message = "the path does not begin at the start";
  } else if (!c.ends_at_goal) {
    c.message = "the path does not end at the goal";
  } else if (!c.collision_free) {
    c.message = "segment " + std::to_string(c.closest_segment) + " cuts obstacle " +
                std::to_string(c.closest_obstacle) + " (clearance " +
                short_number(c.min_clearance * length_to_world) + ")";
  } else if (!c.inside_bounds) {
    c.message = "vertex " + std::to_string(outside_vertex) + " lies outside the bounds";
  }
  c.ok = c.starts_at_start && c.ends_at_goal && c.collision_free && c.inside_bounds;
  return c;
}

}  // namespace

PathCheck check_path(const Problem& problem, const std::vector<Vec2d>& path,
                     double endpoint_tolerance) {
  const long far_vertex = first_non_finite(path) >= 0 ? -1 : first_out_of_range(path);
  if (far_vertex >= 0) {
    PathCheck c;
    c.message = "vertex " + std::to_string(far_vertex) +
                " lies beyond the supported range of +-1e300 (not checked)";
    return c;
  }
  const PathBox b = first_non_finite(path) >= 0 ? PathBox{} : box_with_path(problem, path);
  const detail::FrameBox& box = b.box;
  if (!b.resolvable) {
    PathCheck c;
    c.message =
        "the path reaches so far from the map that its smallest obstacle is below "
        "1e-150 of their size (not checked)";
    return c;
  }
  const detail::MapFrame frame = detail::frame_for(box);
  // The endpoints of a path on a map smaller than 1 must be within 1e-9 of its size.
  if (!box.empty())
    endpoint_tolerance =
        std::min(endpoint_tolerance, 1e-9 * std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y));
  if (frame.identity) return check_path_in_frame(problem, path, endpoint_tolerance, 1);
  PathCheck c = check_path_in_frame(detail::to_frame(problem, frame), detail::to_frame(path, frame),
                                    endpoint_tolerance * frame.scale, 1 / frame.scale);
  c.min_clearance /= frame.scale;
  return c;
}

}  // namespace homotopath
