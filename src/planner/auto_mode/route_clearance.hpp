// Internal: a global route with more room around it, for auto mode's legs.
#pragma once

#include <vector>

#include "homotopath/problem.hpp"
#include "planner/deadline.hpp"

namespace homotopath {

/// The clearance of the robot at p: the distance to the nearest obstacle minus the
/// robot radius, or to the bounds if they are nearer (world units).
double robot_clearance(const Problem& problem, Vec2d p);

/// Moves the inner points of `route` (a collision-free polyline start..goal) away from
/// the obstacles and the bounds, up to `target` clearance where the free space has the
/// room, never closer to anything than they were. A route that hugs the obstacles
/// (the exact shortest path, or one with a small clearance because of one narrow
/// passage) thus keeps its small clearance only where it must. Segments that the moves
/// would make collide keep their original points, so the result is collision-free too.
/// Points not reached when the deadline passes keep their places.
std::vector<Vec2d> widen_route(const Problem& problem, const std::vector<Vec2d>& route,
                               double target, const detail::Deadline& deadline = {});

}  // namespace homotopath
