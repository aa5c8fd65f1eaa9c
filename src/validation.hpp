// Internal: validate() in two parts, for PreparedWorld, which checks the map once and
// each query's start and goal on their own.
#pragma once

#include <vector>

#include "homotopath/path_check.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::detail {

/// Everything validate() checks but the start and goal: the robot radius, bounds,
/// obstacles and parameters.
void validate_map(const Problem& problem, const PlannerParameters& parameters);

/// The start and goal: finite, distinct, free of the inflated obstacles and inside the
/// bounds, and the start off the line L1 (eq. 30). `obstacles`: the problem's, prepared,
/// or nullptr.
void validate_query(const Problem& problem, const PlannerParameters& parameters,
                    const std::vector<PreparedObstacle>* obstacles);

}  // namespace homotopath::detail
