// Bug2 (Lumelsky and Stepanov, 1987) on the analytic maps: move along the m-line
// (start -> goal); on hitting an obstacle follow the boundary of the union of the
// inflated obstacles (and the bounds) until the m-line is met again closer to the goal,
// then leave. No I/O, deterministic.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath {

struct Bug2Options {
  /// The followed boundary keeps this distance from the inflated obstacles, relative to
  /// the map size (the longer side of the bounds, or of the map's box). Every chord of
  /// the output is checked exactly, so the offset only has to cover rounding.
  double relative_offset = 1e-4;
  /// Longest boundary step, relative to the map size.
  double relative_max_step = 0.01;
  /// Follow the boundary with the obstacle on the left (true) or on the right (false).
  bool obstacle_on_left = false;
  long max_boundary_steps = 1000000;
  double time_limit_s = 10;  ///< <= 0: none (max_boundary_steps still applies)
  /// Polled with the clock; returning true stops the walk with time_limit (e.g. OMPL's
  /// termination condition).
  std::function<bool()> should_stop;
};

enum class Bug2Status {
  goal_reached,
  trapped,     ///< the hit point was reached again: the goal is not reachable
  step_limit,  ///< max_boundary_steps ran out
  time_limit,
  check_failed,  ///< the polyline failed check_path (a defect; never reported as success)
};
const char* to_string(Bug2Status status);

struct Bug2Result {
  Bug2Status status = Bug2Status::step_limit;
  std::string detail;
  std::vector<Vec2d> path;  ///< start .. goal on success; the part walked otherwise
  double length = 0;
  long hits = 0;  ///< obstacles hit (boundary-following episodes)
  long boundary_steps = 0;
  double time_ms = 0;

  /// The goal was reached and the polyline passed check_path().
  bool success() const { return status == Bug2Status::goal_reached; }
};

/// Runs Bug2 for the disc robot of problem.robot_radius. A success has passed
/// check_path(). Throws InvalidInput for an invalid problem (see validate()).
Bug2Result bug2(const Problem& problem, const Bug2Options& options = {});

}  // namespace homotopath
