// Seeded benchmark and test suites: the paper's random circles, dense
// overlapping circles, rooms with doorways, corridors and mazes, and rotated rectangles
// mixed with circles. Every map comes from a fixed seed through SplitMix64, so a map is
// the same on every platform and compiler (the only libm calls are std::cos / std::sin
// for turned corridors and rotated-rectangle distances; tests pin sample values). No I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath {

/// One generated map of a suite.
struct SuiteMap {
  std::string suite;        ///< e.g. "rooms"
  std::string name;         ///< e.g. "rooms-017"; also problem.name
  std::uint64_t seed = 0;   ///< the seed the map was generated from
  std::string description;  ///< what kind of map it is, e.g. "maze 7x6, corridor 1.40 m"
  Problem problem;
};

/// The suites, in a fixed order: paper-random, dense-overlap, rooms, corridors, mixed.
std::vector<std::string> suite_names();

/// How many maps `suite` has. Throws InvalidInput for an unknown suite.
std::size_t suite_size(const std::string& suite);

/// Map `index` (0-based) of `suite`; the same map every time. Throws InvalidInput for
/// an unknown suite or an index out of range.
SuiteMap suite_map(const std::string& suite, std::size_t index);

/// Map `index` of variant `variant` of `suite`: the same generator and parameters, drawn
/// from another seed (variant 0 is the suite itself). For held-out checks: maps that
/// nothing was tuned on. Named like "rooms-017-v3".
SuiteMap suite_map(const std::string& suite, std::size_t index, std::uint64_t variant);

/// Every map of `suite`, in index order. Throws InvalidInput for an unknown suite.
std::vector<SuiteMap> suite_maps(const std::string& suite);

/// Every map of every suite, suite by suite.
std::vector<SuiteMap> all_suite_maps();

/// The smallest clearance (point_distance minus the robot radius) the generators keep
/// at random start and goal points, as a fraction of the map's larger side. Corner
/// endpoints of the circle suites keep random_circles()' endpoint_clearance instead.
inline constexpr double kSuiteEndpointMargin = 0.0025;

/// The smallest start-goal distance in the rooms suite (metres).
inline constexpr double kRoomsMinStartGoalDistance = 8.0;

}  // namespace homotopath
