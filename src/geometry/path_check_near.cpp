#include "geometry/path_check_near.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/scratch_paths.hpp"

namespace homotopath::detail {

namespace {

// Segments per box when the path is cut into runs (about path_check.cpp's groups).
constexpr std::size_t kRun = 8;

// The box of the path's points first..last.
template <class Path>
AxisBox run_box(const Path& path, std::size_t first, std::size_t last) {
  AxisBox box;
  for (std::size_t i = first; i <= last; ++i) box.include(path[i]);
  return box;
}

bool boxes_meet(const AxisBox& first, const AxisBox& second) {
  return !(first.hi.x < second.lo.x || second.hi.x < first.lo.x || first.hi.y < second.lo.y ||
           second.hi.y < first.lo.y);
}

}  // namespace

NearPathChecks::NearPathChecks(const Problem& problem) : problem_(problem) {
  if (problem.obstacles.size() <= kWholeMapObstacles) return;
  whole_map_ = false;
  AxisBox extent;
  holding_.reserve(problem.obstacles.size());
  for (const Obstacle& obstacle : problem.obstacles) {
    const double r = obstacle.shape == ObstacleShape::circle
                         ? obstacle.radius
                         : 0.5 * std::hypot(obstacle.size.x, obstacle.size.y);
    holding_.push_back({{obstacle.center.x - r, obstacle.center.y - r},
                        {obstacle.center.x + r, obstacle.center.y + r}});
    extent.include(holding_.back());
  }
  grid_ = BoxGrid(holding_, extent, 1.0, 1024);
  marked_.assign(problem.obstacles.size(), 0);
  near_.start = problem.start;
  near_.goal = problem.goal;
  near_.robot_radius = problem.robot_radius;
  near_.bounds = problem.bounds;
}

// near_.obstacles: those whose holding boxes meet a run's box grown by `pad`, in the
// map's order (so that ties between equal distances go as on the whole map).
template <class Path>
void NearPathChecks::select_near(const Path& path, double pad) {
  selected_.clear();
  const std::size_t last = path.size() - 1;
  for (std::size_t first = 0; first <= last; first += kRun) {
    const AxisBox box = run_box(path, first, std::min(first + kRun, last)).padded(pad);
    grid_.for_each_in_box(box, [&](std::uint32_t k) {
      if (!marked_[k] && boxes_meet(holding_[k], box)) {
        marked_[k] = 1;
        selected_.push_back(k);
      }
    });
    if (first + kRun >= last) break;
  }
  std::sort(selected_.begin(), selected_.end());
  near_.obstacles.clear();
  near_.obstacles.reserve(selected_.size());
  for (const std::uint32_t k : selected_) {
    marked_[k] = 0;
    near_.obstacles.push_back(problem_.obstacles[k]);
  }
}

// An obstacle left out has a gap above the robot radius to every run's box, so to
// every segment: it cannot fail path_is_clear().
template <class Path>
bool NearPathChecks::clear_of_near(const Path& path) {
  if (path.empty()) return homotopath::path_is_clear(problem_, path);
  select_near(path, problem_.robot_radius);
  return homotopath::path_is_clear(near_, path);
}

bool NearPathChecks::path_is_clear(const ScratchVector<Vec2d>& path) {
  return whole_map_ ? homotopath::path_is_clear(problem_, path) : clear_of_near(path);
}

bool NearPathChecks::path_is_clear(const std::vector<Vec2d>& path) {
  return whole_map_ ? homotopath::path_is_clear(problem_, path) : clear_of_near(path);
}

PathCheck NearPathChecks::check_path(const std::vector<Vec2d>& path, const CheckStop& stop) {
  if (whole_map_ || path.empty())
    return detail::check_path(problem_, path, kDefaultEndpointTolerance, stop);
  // The margin: a fiftieth of the path's box, and at least the robot radius.
  const AxisBox box = run_box(path, 0, path.size() - 1);
  const double margin =
      problem_.robot_radius + 0.02 * std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  select_near(path, margin);
  PathCheck check = detail::check_path(near_, path, kDefaultEndpointTolerance, stop);
  if (stop.stopped) return check;
  // Every obstacle left out is farther than `margin` from every segment: none is nearer
  // than the nearest found when that one is within the margin. A failed check is worked
  // out on the whole map, for its message's obstacle index.
  const double nearest = check.min_clearance + problem_.robot_radius;
  if (!check.collision_free || !(nearest <= margin))
    return detail::check_path(problem_, path, kDefaultEndpointTolerance, stop);
  if (check.closest_obstacle >= 0)
    check.closest_obstacle = selected_[static_cast<std::size_t>(check.closest_obstacle)];
  return check;
}

PathCheck check_path_near(const Problem& problem, const std::vector<Vec2d>& path,
                          const CheckStop& stop) {
  NearPathChecks checks(problem);
  return checks.check_path(path, stop);
}

}  // namespace homotopath::detail
