// The verdict on a polyline: exact verification against the true obstacle shapes with
// the closed-form distances of distance.hpp (included here, so that code that measures
// distances through this header keeps doing so), no sampling.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "homotopath/distance.hpp"
#include "homotopath/problem.hpp"

namespace homotopath {

struct PathCheck {
  bool ok = false;  ///< all of the conditions below hold
  bool starts_at_start = false;
  bool ends_at_goal = false;
  bool collision_free = false;  ///< min_clearance >= 0
  bool inside_bounds = false;   ///< every vertex inside the bounds (or no bounds)
  /// Smallest distance from the polyline to any true obstacle minus the robot
  /// radius; +infinity without obstacles.
  double min_clearance = 0;
  std::size_t closest_segment = 0;  ///< segment index (vertex index if one point)
  long closest_obstacle = -1;       ///< obstacle index, -1 without obstacles
  std::string message;              ///< what failed, naming segment and obstacle
};

/// check_path()'s default endpoint tolerance, world units.
inline constexpr double kDefaultEndpointTolerance = 1e-9;

/// Checks a path: endpoints equal to start and goal (within `endpoint_tolerance`,
/// world units, or 1e-9 of the map's size where that is less), clearance >= 0 along
/// every segment, vertices inside the bounds. Exact at every position and size: the
/// check computes in a frame where the map is about 1 wide (src/geometry/map_frame.hpp). A
/// vertex beyond +-1e300 fails unchecked.
PathCheck check_path(const Problem& problem, const std::vector<Vec2d>& path,
                     double endpoint_tolerance = kDefaultEndpointTolerance);

/// check_path()'s verdict without the endpoint tests: every vertex finite, within
/// +-1e300 and inside the bounds, every segment at least robot_radius from every true
/// obstacle. It stops
/// at the first failure and works out no clearance, so it is faster.
bool path_is_clear(const Problem& problem, const std::vector<Vec2d>& path);

/// Sum of segment lengths.
double path_length(const std::vector<Vec2d>& path);

}  // namespace homotopath
