// `homotopath drive`: the map (JSON or map_server grid) is read and planned as `plan` does,
// for the robot's disc; the path is driven by the robot's follower on the simulator; the
// trajectory goes to a CSV file, a picture with v(t) and omega(t) to --png, and the figures
// (time to goal, tracking error, the driven disc's clearance, curvature) to stdout.
#include "drive_command.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "homotopath/drive/drive.hpp"
#include "homotopath/io/grid_file.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/planner.hpp"

#ifdef HOMOTOPATH_HAVE_RENDER
#include "homotopath/render/drive_render.hpp"
#endif

namespace homotopath::cli {

namespace {

const char* const kDriveExitCodesHelp =
    "Exit codes:\n"
    "  0  the robot reached the goal (within 0.1 m) and its disc kept clear of every\n"
    "     obstacle along the driven trajectory (exact check)\n"
    "  1  no path found (the plan failed; the message says why)\n"
    "  2  invalid input or usage; the message names the file, field or option\n"
    "  3  the drive did not reach the goal, the disc touched an obstacle, or the path\n"
    "     cannot be driven in this mode (smooth: no room for its tube)\n";

double positive_number(const std::string& option, const std::string& text) {
  const double value = command_line_number(option, text);
  if (!std::isfinite(value) || !(value > 0))
    throw UsageError(option + ": must be a finite number > 0, got '" + text + "'");
  return value;
}

std::uint64_t seed_number(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long long seed = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE)
    throw UsageError("--seed: must be an integer in [0, 2^64), got '" + text + "'");
  return static_cast<std::uint64_t>(seed);
}

// The world as planned, with the grid it came from (if any).
struct DriveWorld {
  Problem problem;
  PlanResult plan;
  std::optional<LoadedGrid> grid;
};

DriveWorld plan_world(const DriveCommand& command, const drive::RobotLimits& limits) {
  PlanOptions plan_options;
  plan_options.time_limit_s = time_limit_seconds(command.time_limit);
  DriveWorld world;
  if (is_grid_map(command.map)) {
    const GridOptions options = grid_options(command.unknown, command.min_obstacle_cells);
    if (command.start.empty() || command.goal.empty())
      throw UsageError(std::string(command.start.empty() ? "--start" : "--goal") +
                       ": required with an occupancy grid (map_server's YAML has no start or "
                       "goal)");
    const Vec2d start = command_line_point("--start", command.start);
    const Vec2d goal = command_line_point("--goal", command.goal);
    PlannerParameters parameters;
    for (const std::string& assignment : command.overrides)
      io::set_parameter(parameters, assignment);
    world.grid = load_grid(command.map, options);
    try {
      GridPlan planned =
          plan(world.grid->model, start, goal, limits.robot_radius, parameters, plan_options);
      world.plan = std::move(planned.result);
    } catch (const InvalidInput& e) {
      throw grid_error(command.map, e);
    }
    world.problem = grid_problem(world.grid->model, start, goal, limits.robot_radius);
    world.problem.name = std::filesystem::path(command.map).filename().string();
    return world;
  }
  refuse_grid_options_for_json(command.map, command.unknown, command.min_obstacle_cells);
  io::MapOverrides overrides;
  overrides.planner = command.overrides;
  if (!command.start.empty()) overrides.start = command_line_point("--start", command.start);
  if (!command.goal.empty()) overrides.goal = command_line_point("--goal", command.goal);
  overrides.robot_radius = limits.robot_radius;  // plan for the robot's disc
  const io::MapFile map = io::read_map(command.map, overrides);
  world.problem = map.problem;
  try {
    world.plan = plan(map.problem, map.parameters, plan_options);
  } catch (const InvalidInput& e) {
    throw io::MapError(command.map == "-" ? "<stdin>" : command.map, e.field(),
                       io::message_without_field(e));
  }
  return world;
}

// The shortest decimal that reads back as the same double.
void append_number(std::string& out, double value) {
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, value);
  out.append(text, end.ptr);
}

std::string trajectory_csv(const drive::DriveResult& result) {
  std::string out = "t,x,y,theta,v,omega\n";
  out.reserve(out.size() + result.trajectory.size() * 96);
  for (const drive::TrajectorySample& s : result.trajectory) {
    for (double value : {s.t, s.x, s.y, s.theta, s.v}) {
      append_number(out, value);
      out += ',';
    }
    append_number(out, s.omega);
    out += '\n';
  }
  return out;
}

std::vector<std::string> summary_lines(const DriveCommand& command, const drive::DriveResult& r,
                                       const drive::RobotLimits& limits,
                                       const drive::PathFeasibility& feasibility) {
  std::vector<std::string> lines;
  lines.push_back("mode " + std::string(drive::to_string(r.mode)) + ", simulator " +
                  drive::to_string(r.simulator) + ", robot " + command.robot + " (radius " +
                  format_short(limits.robot_radius) + " m)");
  lines.push_back(std::string("reached: ") + (r.reached ? "yes" : "no") + " (final distance " +
                  format_short(r.final_distance_to_goal) + " m)" +
                  (r.detail.empty() ? "" : ": " + r.detail));
  lines.push_back("time to goal: " + format_short(r.time_to_goal) + " s, driven " +
                  format_short(r.driven_length) + " m");
  std::string tracking = "max cross-track error: " + format_short(r.max_cross_track_error) + " m";
  if (r.mode == drive::FollowMode::smooth)
    tracking += " (tube " + format_short(r.cross_track_bound) + " to " +
                format_short(r.widest_tube) + " m, smallest room left " +
                format_short(r.min_tube_room) + " m)";
  lines.push_back(tracking);
  lines.push_back("min clearance of the driven trajectory: " + format_short(r.check.min_clearance) +
                  " m (exact check, chords at radius + " +
                  format_short(r.check.max_chord_deviation) + " m)" +
                  (r.check.collision_free ? "" : ": " + r.check.message));
  lines.push_back("largest curvature: " + format_short(feasibility.max_curvature) +
                  " 1/m at vertex " + std::to_string(feasibility.max_curvature_vertex) +
                  "; rotate-then-drive follows any polyline; smooth: " +
                  (feasibility.smooth ? "corners at up to " +
                                            format_short(feasibility.smooth_corner_speed) + " m/s"
                                      : std::string("no")));
  return lines;
}

}  // namespace

CLI::App* add_drive_command(CLI::App& app, DriveCommand& command) {
  CLI::App* sub = app.add_subcommand(
      "drive", "Plan a map for a robot and drive the path in simulation (trajectory CSV)");
  sub->add_option("map", command.map,
                  "Map file (JSON; - reads standard input) or occupancy grid (map_server .yaml)")
      ->required();
  sub->add_option("-o,--output", command.output, "Trajectory CSV: t,x,y,theta,v,omega (.csv)")
      ->required();
  sub->add_option("--png", command.png, "Picture: trajectory over the map, v(t), omega(t) (.png)");
  sub->add_option("--robot", command.robot, "Robot: p3dx (Pioneer 3-DX)")->capture_default_str();
  sub->add_option("--mode", command.mode,
                  "rotate (turn in place, then drive straight: the paper's) or smooth")
      ->capture_default_str();
  sub->add_option("--start", command.start, "Start X Y instead of the map's")
      ->expected(2)
      ->type_name("X Y");
  sub->add_option("--goal", command.goal, "Goal X Y instead of the map's")
      ->expected(2)
      ->type_name("X Y");
  sub->add_option("--robot-radius", command.robot_radius,
                  "Robot radius instead of the robot's (plans and checks with it)");
  sub->add_option("--dt", command.dt, "Control period, s")->capture_default_str();
  sub->add_option("--timeout", command.timeout, "Simulated seconds before giving up")
      ->capture_default_str();
  sub->add_option("--noise", command.noise,
                  "Wheel-speed noise, standard deviation as a fraction (0: none)")
      ->capture_default_str();
  sub->add_option("--seed", command.seed, "Seed of the noise")->capture_default_str();
  sub->add_option("--simulator", command.simulator,
                  "mrpt (MRPT's CVehicleSimul_DiffDriven) or kinematic; default mrpt when built "
                  "with MRPT");
  sub->add_option("--time-limit", command.time_limit, "Planning wall-clock limit, s")
      ->capture_default_str();
  sub->add_option("--set", command.overrides, "Override a planner key: key=value (see plan)")
      ->take_all()
      ->allow_extra_args(false);
  sub->add_option("--unknown", command.unknown,
                  "Grid maps: unknown cells are occupied (default) or free");
  sub->add_option("--min-obstacle-cells", command.min_obstacle_cells,
                  "Grid maps: free the blobs of blocked cells smaller than N cells");
  sub->footer(kDriveExitCodesHelp);
  return sub;
}

int run_drive(const DriveCommand& command, bool robot_radius_given) {
  // The command line first, before any work.
  if (command.robot != "p3dx")
    throw UsageError("--robot: unknown robot '" + command.robot + "' (expected p3dx)");
  drive::RobotLimits limits = drive::p3dx();
  if (robot_radius_given) {
    const double radius = command_line_number("--robot-radius", command.robot_radius);
    if (!std::isfinite(radius) || !(radius >= 0))
      throw UsageError("--robot-radius: must be a finite number >= 0");
    limits.robot_radius = radius;
  }
  drive::FollowMode mode = drive::FollowMode::rotate_then_drive;
  if (command.mode == "smooth") {
    mode = drive::FollowMode::smooth;
  } else if (command.mode != "rotate") {
    throw UsageError("--mode: expected rotate or smooth, got '" + command.mode + "'");
  }
  drive::DriveOptions options;
  options.dt = positive_number("--dt", command.dt);
  options.timeout_s = positive_number("--timeout", command.timeout);
  if (options.timeout_s / options.dt > 1e7)
    throw UsageError("--timeout: more than 1e7 steps of --dt");
  const double noise = command_line_number("--noise", command.noise);
  if (!std::isfinite(noise) || !(noise >= 0) || noise > 1)
    throw UsageError("--noise: must be a number in [0, 1]");
  options.simulator_options.wheel_noise = noise;
  options.simulator_options.seed = seed_number(command.seed);
  if (command.simulator == "kinematic") {
    options.simulator = drive::SimulatorKind::kinematic;
  } else if (command.simulator == "mrpt") {
    if (!drive::simulator_available(drive::SimulatorKind::mrpt))
      throw UsageError("--simulator: mrpt is not available: homotopath was built without MRPT");
    options.simulator = drive::SimulatorKind::mrpt;
  } else if (!command.simulator.empty()) {
    throw UsageError("--simulator: expected mrpt or kinematic, got '" + command.simulator + "'");
  }
  OutputFile csv("--output", command.output, ".csv", false);
  OutputFile png("--png", command.png, ".png", false);
  const OutputFile no_svg("--svg", "", ".svg", false);
  require_distinct({&csv, &png});
  require_pictures_available(png, no_svg);

  const DriveWorld world = plan_world(command, limits);
  if (!world.plan.success()) {
    std::cerr << "homotopath: no path: " << to_string(world.plan.reason)
              << (world.plan.detail.empty() ? "" : ": " + world.plan.detail) << "\n";
    return kExitNoPath;
  }
  if (world.grid) options.grid = &world.grid->model;

  drive::DriveResult result;
  try {
    result = drive::drive(world.problem, world.plan, limits, mode, options);
  } catch (const InvalidInput& e) {
    if (e.field() != "path" && e.field() != "path_min_clearance") throw UsageError(e.what());
    std::cerr << "homotopath: cannot drive the path in " << command.mode << " mode: " << e.what()
              << "\n";
    return kExitNotReached;
  }
  const double tube =
      mode == drive::FollowMode::smooth
          ? result.cross_track_bound
          : drive::smooth_cross_track_bound(world.plan.min_clearance, world.problem.robot_radius,
                                            limits.robot_radius);
  const drive::PathFeasibility feasibility = drive::path_feasibility(world.plan.path, limits, tube);
  const std::vector<std::string> lines = summary_lines(command, result, limits, feasibility);

  csv.write(trajectory_csv(result));
#ifdef HOMOTOPATH_HAVE_RENDER
  if (png.wanted()) {
    render::DrivePlot plot;
    for (const drive::TrajectorySample& s : result.trajectory) {
      plot.t.push_back(s.t);
      plot.x.push_back(s.x);
      plot.y.push_back(s.y);
      plot.v.push_back(s.v);
      plot.omega.push_back(s.omega);
    }
    plot.max_linear_speed = limits.max_linear_speed;
    plot.max_angular_speed = limits.max_angular_speed;
    plot.caption = lines;
    render::RenderOptions render_options;
    render_options.title = world.problem.name + ": " + drive::to_string(mode) + " drive";
    render::GridRaster raster;
    if (world.grid) {
      const OccupancyGrid& g = world.grid->file.grid;
      raster = {g.width, g.height, g.resolution, g.origin, g.yaw, g.cells};
      render_options.grid = &raster;
    }
    try {
      render::render_drive_png(world.problem, plot, png.temporary(), render_options);
    } catch (const std::exception& e) {
      throw UsageError(png.path() + ": " + e.what());
    }
  }
#endif
  csv.commit();
  png.commit();
  for (const std::string& line : lines) std::cout << line << "\n";
  return result.reached && result.check.collision_free ? kExitSuccess : kExitNotReached;
}

}  // namespace homotopath::cli
