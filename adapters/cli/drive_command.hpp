// `homotopath drive`: plan a map for a robot, drive the path with homotopath::drive's
// follower and simulator, write the trajectory (CSV) and optionally a picture.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace homotopath::cli {

/// drive's exit code when the robot did not reach the goal within 0.1 m, its disc touched
/// an obstacle along the driven trajectory, or the path cannot be driven in the mode.
inline constexpr int kExitNotReached = 3;

struct DriveCommand {
  std::string map, output, png;
  std::string robot = "p3dx";
  std::string mode = "rotate";
  std::vector<std::string> start, goal;
  std::string robot_radius;
  std::string dt = "0.05", timeout = "3600", noise = "0", seed = "1";
  std::string simulator;  // "" picks MRPT's when built with it
  std::string time_limit = "1";
  std::vector<std::string> overrides;
  std::string unknown, min_obstacle_cells;  // occupancy grids only
};

/// Adds the subcommand and its options to `app`.
CLI::App* add_drive_command(CLI::App& app, DriveCommand& command);
/// Runs it; the exit code.
int run_drive(const DriveCommand& command, bool robot_radius_given);

}  // namespace homotopath::cli
