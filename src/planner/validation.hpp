// Internal: validate()'s parts (validation.cpp), for the entry point: PreparedWorld
// checks the map once and each query's start and goal on their own, and a plan checks
// the start and goal against the obstacles in the frame it computes in.
#pragma once

#include <vector>

#include "homotopath/map_frame.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::detail {

/// Everything validate() checks but the start and goal: the robot radius, bounds,
/// obstacles and parameters. Returns the map's extent (map_frame.hpp), which the checks
/// of the start and goal take.
MapExtent validate_map(const Problem& problem, const PlannerParameters& parameters);

/// The start and goal as given: finite, distinct, and within the supported range of the
/// map's extent (map_frame.hpp). Returns the box of the map, the start and the goal,
/// whose frame_for() the plan computes in.
FrameBox validate_query_values(const Problem& problem, const MapExtent& extent);

/// The start and goal of a problem in its frame (map_frame.hpp): free of the inflated
/// obstacles and inside the bounds, and in paper mode the start off the line L1
/// (eq. 30). `obstacles`: the problem's, prepared, or nullptr. `length_to_world` turns
/// the frame's lengths into the world's, for the messages.
void validate_query(const Problem& problem, const PlannerParameters& parameters,
                    const std::vector<PreparedObstacle>* obstacles, double length_to_world = 1);

}  // namespace homotopath::detail
