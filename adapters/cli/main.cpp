// The homotopath command-line tool: plan, validate, render and generate maps, and import
// occupancy grids.
//
// Exit codes: 0 path found and verified (validate: the path is valid), 1 no path
// found (validate: the path is invalid), 2 invalid input or usage.

#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "homotopath/generators.hpp"
#include "homotopath/io/grid_file.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

#ifdef HOMOTOPATH_HAVE_DRIVE
#include "drive_command.hpp"
#endif

#ifdef HOMOTOPATH_HAVE_RENDER
#include "homotopath/render/render.hpp"
#endif

#ifndef HOMOTOPATH_VERSION
#define HOMOTOPATH_VERSION "unknown"
#endif

namespace homotopath::cli {

// Circles are drawn in the unit square, away from start and goal; beyond this
// radius the generator could search forever for a place.
constexpr double kMaxGeneratorRadius = 0.5;
constexpr int kMaxGeneratorCount = 1000000;

// ---- output files ------------------------------------------------------------

// Two outputs naming one file would overwrite each other.
void require_distinct(const std::vector<const OutputFile*>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const OutputFile& a = *outputs[i];
      const OutputFile& b = *outputs[j];
      if (!a.wanted() || !b.wanted()) continue;
      if (a.to_stdout() && b.to_stdout())
        throw UsageError(a.option() + " and " + b.option() + " both name standard output");
      if (a.to_stdout() || b.to_stdout()) continue;
      std::error_code ec_a, ec_b;
      const auto path_a = std::filesystem::weakly_canonical(a.path(), ec_a);
      const auto path_b = std::filesystem::weakly_canonical(b.path(), ec_b);
      if (ec_a || ec_b ? a.path() == b.path() : path_a == path_b)
        throw UsageError(a.option() + " and " + b.option() + " name the same file " + a.path());
    }
  }
}

void require_pictures_available(const OutputFile& png, const OutputFile& svg) {
#ifndef HOMOTOPATH_HAVE_RENDER
  if (png.wanted() || svg.wanted())
    throw UsageError(std::string(png.wanted() ? "--png" : "--svg") +
                     ": pictures are not available: homotopath was built without cairo");
#else
  (void)png;
  (void)svg;
#endif
}

// Draws into the pictures' temporary files; commit() them afterwards.
// `grid`: the occupancy grid the problem was modelled from, drawn under it, or null.
void write_pictures(const homotopath::Problem& problem, const homotopath::PlanResult* result,
                    const homotopath::PlannerParameters& parameters, OutputFile& png,
                    OutputFile& svg, const homotopath::OccupancyGrid* grid = nullptr) {
  require_pictures_available(png, svg);
#ifdef HOMOTOPATH_HAVE_RENDER
  homotopath::render::RenderOptions options;
  options.parameters = parameters;
  homotopath::render::GridRaster raster;
  if (grid) {
    raster = {grid->width, grid->height, grid->resolution, grid->origin, grid->yaw, grid->cells};
    options.grid = &raster;
  }
  // The renderer names the file it was given, the temporary one: name ours.
  const auto render_one = [&](OutputFile& picture, auto render_function) {
    if (!picture.wanted()) return;
    const std::string temporary = picture.temporary();
    try {
      render_function(problem, result, temporary, options);
    } catch (const std::exception& e) {
      std::string what = e.what();
      for (std::size_t at = what.find(temporary); at != std::string::npos;
           at = what.find(temporary, at + picture.path().size()))
        what.replace(at, temporary.size(), picture.path());
      throw UsageError(
          what.find(picture.path()) != std::string::npos ? what : picture.path() + ": " + what);
    }
  };
  render_one(png, homotopath::render::render_png);
  render_one(svg, homotopath::render::render_svg);
#else
  (void)problem;
  (void)result;
  (void)parameters;
  (void)grid;
#endif
}

std::string format_short(double value) {
  return homotopath::io::short_number(value);
}

// A number given on the command line, in decimal; `option` names it in messages.
double command_line_number(const std::string& option, const std::string& text) {
  const std::optional<double> value = homotopath::io::parse_decimal(text);
  if (!value) {
    const std::string shown = text.size() > 40 ? text.substr(0, 37) + "..." : text;
    throw UsageError(option + ": expected a number in decimal, got '" + shown + "'");
  }
  return *value;
}

// What went wrong with a path, with numbers short (the core's message prints
// std::to_string's six decimals, or hundreds of digits for a large clearance).
std::string path_check_message(const homotopath::PathCheck& check) {
  if (check.starts_at_start && check.ends_at_goal && !check.collision_free &&
      check.closest_obstacle >= 0)
    return "segment " + std::to_string(check.closest_segment) + " cuts obstacle " +
           std::to_string(check.closest_obstacle) + " (clearance " +
           format_short(check.min_clearance) + ")";
  return check.message;
}

// ---- plan -------------------------------------------------------------------

// --time-limit: at most this many seconds count as a limit; anything above (a
// year of seconds, 1e10) means no limit, as 0 does: max_steps still ends every plan.
constexpr double kMaxTimeLimitSeconds = 1e6;

struct PlanCommand {
  std::string map;
  std::string output;
  std::string csv, png, svg, trace;
  std::vector<std::string> overrides;
  std::vector<std::string> start, goal;
  std::string robot_radius;
  bool robot_radius_given = false;  // even as ""
  std::string time_limit = "1";
  bool verbose = false;
  // Occupancy grids only (a map_server YAML file).
  std::string unknown, min_obstacle_cells;
};

// ---- occupancy grids ------------------------------------------------------------

// A map_server YAML file (its image is read through it); anything else is a JSON map.
bool is_grid_map(const std::string& path) {
  const std::string extension = lower_case(std::filesystem::path(path).extension().string());
  return extension == ".yaml" || extension == ".yml";
}

// --unknown free|occupied and --min-obstacle-cells N.
homotopath::GridOptions grid_options(const std::string& unknown, const std::string& min_cells) {
  homotopath::GridOptions options;
  if (unknown == "free") {
    options.unknown_is_free = true;
  } else if (!unknown.empty() && unknown != "occupied") {
    throw UsageError("--unknown: expected free or occupied, got '" + unknown + "'");
  }
  if (!min_cells.empty()) {
    errno = 0;
    char* end = nullptr;
    const unsigned long long cells = std::strtoull(min_cells.c_str(), &end, 10);
    if (min_cells.find_first_not_of("0123456789") != std::string::npos || *end != '\0' ||
        errno == ERANGE || cells > homotopath::kMaxGridCells)
      throw UsageError("--min-obstacle-cells: expected a whole number of cells in [0, " +
                       std::to_string(homotopath::kMaxGridCells) + "], got '" + min_cells + "'");
    options.min_obstacle_cells = static_cast<std::size_t>(cells);
  }
  return options;
}

void refuse_grid_options_for_json(const std::string& map, const std::string& unknown,
                                  const std::string& min_cells) {
  if (!unknown.empty())
    throw UsageError("--unknown: only for occupancy grids (a map_server .yaml), not " + map);
  if (!min_cells.empty())
    throw UsageError("--min-obstacle-cells: only for occupancy grids (a map_server .yaml), not " +
                     map);
}

// InvalidInput from the grid library as a MapError naming the file, and the command
// line's option for a start or goal.
homotopath::io::MapError grid_error(const std::string& file, const homotopath::InvalidInput& e) {
  std::string field = e.field();
  if (field.rfind("start", 0) == 0) field = "--start";
  if (field.rfind("goal", 0) == 0) field = "--goal";
  if (field == "robot_radius") field = "--robot-radius";
  return homotopath::io::MapError(file, field, homotopath::io::message_without_field(e));
}

// --robot-radius for a grid, which carries none: 0 unless given.
double grid_robot_radius(const std::string& text) {
  const double radius = command_line_number("--robot-radius", text);
  if (!(radius >= 0) || !std::isfinite(radius))
    throw UsageError("--robot-radius: must be a finite number >= 0");
  return radius;
}

LoadedGrid load_grid(const std::string& path, const homotopath::GridOptions& options) {
  if (path == "-") throw UsageError("an occupancy grid cannot be read from standard input");
  const auto t = std::chrono::steady_clock::now();
  LoadedGrid grid;
  grid.file = homotopath::io::read_grid_file(path);
  try {
    grid.model = homotopath::model_grid(grid.file.grid, options);
  } catch (const homotopath::InvalidInput& e) {
    throw grid_error(path, e);
  }
  grid.read_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  return grid;
}

std::string grid_summary(const homotopath::GridModel& model) {
  std::string text = std::to_string(model.width) + " x " + std::to_string(model.height) +
                     " cells, " + std::to_string(model.blocked_cells) + " blocked in " +
                     std::to_string(model.rectangles.size()) + " rectangles";
  if (model.removed_blobs > 0)
    text += ", " + std::to_string(model.removed_blobs) + " speckle blobs (" +
            std::to_string(model.removed_cells) + " cells) removed";
  return text;
}

// --verbose: one line on stderr per phase with its time, in the order the phases ran.
void print_phases(const std::string& read_what, double read_ms,
                  const homotopath::PlanResult& result, double write_ms) {
  std::cerr << "homotopath: " << read_what << " " << format_short(read_ms) << " ms\n";
  double phases_ms = 0;
  for (const homotopath::PhaseTime& phase : result.stats.phases) {
    std::cerr << "homotopath: " << phase.phase << " " << format_short(phase.ms) << " ms\n";
    phases_ms += phase.ms;
  }
  std::cerr << "homotopath: the rest of the plan "
            << format_short(std::max(0.0, result.stats.time_ms - phases_ms)) << " ms\n"
            << "homotopath: writing the outputs " << format_short(write_ms) << " ms\n";
}

double ms_since(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

double time_limit_seconds(const std::string& text) {
  const double seconds = command_line_number("--time-limit", text);
  if (seconds < 0) throw UsageError("--time-limit: must be >= 0 seconds (0: no limit)");
  return seconds > kMaxTimeLimitSeconds ? 0 : seconds;
}

homotopath::Vec2d command_line_point(const std::string& option,
                                     const std::vector<std::string>& values) {
  if (values.size() != 2) throw UsageError(option + ": expected two numbers, X Y");
  return {command_line_number(option, values[0]), command_line_number(option, values[1])};
}

// --trace: the file's header now, a row per tracking step from the plan.
void open_trace(OutputFile& trace_file, std::ofstream& trace, homotopath::PlanOptions& options) {
  if (!trace_file.wanted()) return;
  trace.open(trace_file.temporary(), std::ios::binary | std::ios::trunc);
  if (!trace)
    throw UsageError(trace_file.path() + ": cannot open for writing: " + std::strerror(errno));
  homotopath::io::write_trace_header(trace);
  options.on_step = [&trace](const homotopath::StepRecord<double>& record) {
    homotopath::io::write_trace_row(trace, record);
  };
}

void close_trace(OutputFile& trace_file, std::ofstream& trace) {
  if (!trace.is_open()) return;
  trace.close();
  if (!trace) throw UsageError(trace_file.path() + ": cannot write: " + std::strerror(errno));
}

void print_plan_summary(const homotopath::PlanResult& result) {
  std::cerr << "homotopath: " << (result.success() ? "success" : "failed") << " ("
            << homotopath::to_string(result.reason) << "), length " << format_short(result.length)
            << ", " << result.stats.steps << " steps";
  if (result.legs > 1) std::cerr << " in " << result.legs << " legs";
  std::cerr << ", " << format_short(result.stats.time_ms) << " ms";
  if (!result.success() && !result.detail.empty()) std::cerr << ": " << result.detail;
  std::cerr << "\n";
}

struct PlanOutputs {
  OutputFile output, csv, png, svg, trace;
};

// plan on a map_server grid: the grid modelled once, planned, and a success checked
// exactly against the cells (check_path_on_grid) as well as against the rectangles.
int run_plan_on_grid(const PlanCommand& command, const homotopath::io::MapOverrides& overrides,
                     homotopath::PlanOptions options, PlanOutputs& out) {
  const homotopath::GridOptions grid_opts =
      grid_options(command.unknown, command.min_obstacle_cells);
  if (!overrides.start || !overrides.goal)
    throw UsageError(std::string(!overrides.start ? "--start" : "--goal") +
                     ": required with an occupancy grid (map_server's YAML has no start or goal)");
  const double radius = overrides.robot_radius.value_or(0);
  homotopath::PlannerParameters parameters;
  for (const std::string& assignment : overrides.planner)
    homotopath::io::set_parameter(parameters, assignment);
  const LoadedGrid grid = load_grid(command.map, grid_opts);

  std::ofstream trace;
  open_trace(out.trace, trace, options);
  homotopath::GridPlan planned;
  try {
    planned = homotopath::plan(grid.model, *overrides.start, *overrides.goal, radius, parameters,
                               options);
  } catch (const homotopath::InvalidInput& e) {
    throw grid_error(command.map, e);
  }
  close_trace(out.trace, trace);
  const homotopath::PlanResult& result = planned.result;
  // plan() checked the path against the rectangles and the cells; check the cells again
  // here so that exit code 0 rests on this program's own check.
  bool verified = false;
  if (result.success()) {
    const homotopath::GridPathCheck check =
        homotopath::check_path_on_grid(grid.model, result.path, radius);
    verified = check.ok;
    if (!verified)
      std::cerr << "homotopath: warning: the planner reported success but the path fails the "
                   "grid check: "
                << check.message << "\n";
  }

  const auto t_write = std::chrono::steady_clock::now();
  const std::string result_text =
      homotopath::io::result_to_json(planned, grid.file.grid, command.map);
  if (!out.output.to_stdout()) out.output.write(result_text);
  if (out.csv.wanted()) {
    std::ostringstream csv_text;
    homotopath::io::write_path_csv(csv_text, result);
    out.csv.write(csv_text.str());
  }
  if (out.png.wanted() || out.svg.wanted()) {
    homotopath::Problem problem =
        homotopath::grid_problem(grid.model, *overrides.start, *overrides.goal, radius);
    problem.name = std::filesystem::path(command.map).filename().string();
    write_pictures(problem, &result, parameters, out.png, out.svg, &grid.file.grid);
  }
  for (OutputFile* file : {&out.output, &out.csv, &out.png, &out.svg, &out.trace}) file->commit();
  if (out.output.to_stdout()) out.output.write(result_text);
  if (command.verbose) {
    std::cerr << "homotopath: grid " << grid_summary(grid.model) << "; read and modelled in "
              << format_short(grid.read_ms) << " ms\n";
    print_phases("the start and goal checks", planned.model_ms, result, ms_since(t_write));
    std::cerr << "homotopath: the exact check against the cells "
              << format_short(planned.grid_check_ms) << " ms\n";
  }
  print_plan_summary(result);
  return verified ? kExitSuccess : kExitNoPath;
}

int run_plan(const PlanCommand& command) {
  // Everything the command line says is checked before the map is read and planned.
  homotopath::PlanOptions options;
  options.time_limit_s = time_limit_seconds(command.time_limit);
  homotopath::io::MapOverrides overrides;
  overrides.planner = command.overrides;
  if (!command.start.empty()) overrides.start = command_line_point("--start", command.start);
  if (!command.goal.empty()) overrides.goal = command_line_point("--goal", command.goal);
  if (command.robot_radius_given)
    overrides.robot_radius = command_line_number("--robot-radius", command.robot_radius);
  PlanOutputs outputs{{"--output", command.output.empty() ? "-" : command.output, ".json", true},
                      {"--csv", command.csv, ".csv", false},
                      {"--png", command.png, ".png", false},
                      {"--svg", command.svg, ".svg", false},
                      {"--trace", command.trace, ".csv", false}};
  OutputFile& output = outputs.output;
  OutputFile& csv = outputs.csv;
  OutputFile& png = outputs.png;
  OutputFile& svg = outputs.svg;
  OutputFile& trace_file = outputs.trace;
  require_distinct({&output, &csv, &png, &svg, &trace_file});
  require_pictures_available(png, svg);
  if (is_grid_map(command.map)) return run_plan_on_grid(command, overrides, options, outputs);
  refuse_grid_options_for_json(command.map, command.unknown, command.min_obstacle_cells);

  const auto t_read = std::chrono::steady_clock::now();
  const homotopath::io::MapFile map = homotopath::io::read_map(command.map, overrides);
  const double read_ms = ms_since(t_read);

  std::ofstream trace;
  open_trace(trace_file, trace, options);

  homotopath::PlanResult result;
  try {
    result = homotopath::plan(map.problem, map.parameters, options);
  } catch (const homotopath::InvalidInput& e) {
    // Only reachable if plan() is stricter than validate(); keep the file name in the message.
    throw homotopath::io::MapError(command.map == "-" ? "<stdin>" : command.map, e.field(),
                                   homotopath::io::message_without_field(e));
  }

  close_trace(trace_file, trace);

  // plan() verifies a success itself; checking again keeps exit code 0 honest.
  bool verified = false;
  if (result.success()) {
    const homotopath::PathCheck check = homotopath::check_path(map.problem, result.path);
    verified = check.ok;
    if (!verified)
      std::cerr << "homotopath: warning: the planner reported success but the path fails the "
                   "check: "
                << path_check_message(check) << "\n";
  }

  // Every file is complete before the first is renamed into place, and standard
  // output comes last, so that a failure leaves no output behind.
  const auto t_write = std::chrono::steady_clock::now();
  const std::string result_text = homotopath::io::result_to_json(result);
  if (!output.to_stdout()) output.write(result_text);
  if (csv.wanted()) {
    std::ostringstream csv_text;
    homotopath::io::write_path_csv(csv_text, result);
    csv.write(csv_text.str());
  }
  write_pictures(map.problem, &result, map.parameters, png, svg);
  for (OutputFile* file : {&output, &csv, &png, &svg, &trace_file}) file->commit();
  if (output.to_stdout()) output.write(result_text);
  if (command.verbose) print_phases("reading the map", read_ms, result, ms_since(t_write));
  print_plan_summary(result);
  return verified ? kExitSuccess : kExitNoPath;
}

// ---- validate ---------------------------------------------------------------

struct ValidateCommand {
  std::string map, result;
  // Occupancy grids only (a map_server YAML file).
  std::string robot_radius = "0", unknown, min_obstacle_cells;
  bool robot_radius_given = false;
};

// validate on a map_server grid: the path against the blocked cells themselves
// (check_path_on_grid); the grid has no start or goal, so the path's ends are free.
int run_validate_on_grid(const ValidateCommand& command) {
  const homotopath::GridOptions options = grid_options(command.unknown, command.min_obstacle_cells);
  const double radius = grid_robot_radius(command.robot_radius);
  const LoadedGrid grid = load_grid(command.map, options);
  const std::vector<homotopath::Vec2d> path = homotopath::io::read_path_file(command.result);
  if (path.empty()) {
    std::cerr << command.result << ": path invalid: the path has no points\n";
    return kExitNoPath;
  }
  const homotopath::GridPathCheck check = homotopath::check_path_on_grid(grid.model, path, radius);
  if (!check.ok) {
    std::cerr << command.result << ": path invalid against the grid's cells: " << check.message
              << "\n";
    return kExitNoPath;
  }
  std::cout << command.result << ": path valid against the grid's cells: " << path.size()
            << " points, length " << format_short(homotopath::path_length(path))
            << ", min clearance " << format_short(check.min_clearance) << "\n";
  return kExitSuccess;
}

int run_validate(const ValidateCommand& command) {
  if (command.map == "-" && command.result == "-")
    throw UsageError("validate: the map and the path cannot both be standard input");
  if (is_grid_map(command.map)) return run_validate_on_grid(command);
  refuse_grid_options_for_json(command.map, command.unknown, command.min_obstacle_cells);
  homotopath::io::MapOverrides overrides;
  if (command.robot_radius_given)
    overrides.robot_radius = command_line_number("--robot-radius", command.robot_radius);
  const homotopath::io::MapFile map = homotopath::io::read_map(command.map, overrides);
  const std::vector<homotopath::Vec2d> path = homotopath::io::read_path_file(command.result);
  const homotopath::PathCheck check = homotopath::check_path(map.problem, path);
  if (!check.ok) {
    std::cerr << command.result << ": path invalid: " << path_check_message(check) << "\n";
    return kExitNoPath;
  }
  std::cout << command.result << ": path valid: " << path.size() << " points, length "
            << format_short(homotopath::path_length(path)) << ", min clearance "
            << format_short(check.min_clearance) << "\n";
  return kExitSuccess;
}

// ---- render -----------------------------------------------------------------

struct RenderCommand {
  std::string map, result, png, svg;
};

int run_render(const RenderCommand& command) {
  OutputFile png("--png", command.png, ".png", false);
  OutputFile svg("--svg", command.svg, ".svg", false);
  if (!png.wanted() && !svg.wanted())
    throw UsageError("render: give --png PIC.png and/or --svg PIC.svg");
  require_distinct({&png, &svg});
  require_pictures_available(png, svg);
  if (command.map == "-" && command.result == "-")
    throw UsageError("render: the map and the result cannot both be standard input");
  const homotopath::io::MapFile map = homotopath::io::read_map(command.map);
  if (command.result.empty()) {
    write_pictures(map.problem, nullptr, map.parameters, png, svg);
    png.commit();
    svg.commit();
    return kExitSuccess;
  }
  homotopath::PlanResult result = homotopath::io::read_result_file(command.result, map.parameters);
  // The picture shows what the path really is in this map, whatever the file claims.
  const homotopath::PathCheck check = homotopath::check_path(map.problem, result.path);
  if (result.success() && !check.ok)
    std::cerr << "homotopath: warning: " << command.result
              << " says success but the path is invalid: " << path_check_message(check) << "\n";
  if (check.ok) {
    result.reason = homotopath::PlanReason::goal_reached;
  } else if (result.success() || (check.starts_at_start && check.ends_at_goal)) {
    // A complete path that fails the check collides or leaves the bounds.
    result.reason = homotopath::PlanReason::collision;
    result.detail = path_check_message(check);
  }
  result.min_clearance = check.min_clearance;
  result.normalisation = homotopath::normalisation_for(map.problem);
  // Parameters from a result file are another program's word: fall back to the map's
  // when they do not pass the checks the planner applies.
  try {
    homotopath::validate(map.problem, result.parameters);
  } catch (const homotopath::InvalidInput& e) {
    std::cerr << "homotopath: warning: " << command.result << ": parameters." << e.what()
              << "; drawing the map's planner parameters\n";
    result.parameters = map.parameters;
  }
  result.model = homotopath::obstacle_models(map.problem, result.parameters);
  write_pictures(map.problem, &result, result.parameters, png, svg);
  png.commit();
  svg.commit();
  return kExitSuccess;
}

// ---- import-grid ------------------------------------------------------------

struct ImportGridCommand {
  std::string map, output;
  std::vector<std::string> start, goal;
  std::string robot_radius = "0";
  std::string unknown, min_obstacle_cells;
};

// A map_server grid as a JSON map of its rectangles: plan it with --start and --goal
// (and --robot-radius) when the command gave none.
int run_import_grid(const ImportGridCommand& command) {
  OutputFile output("--output", command.output.empty() ? "-" : command.output, ".json", true);
  const homotopath::GridOptions options = grid_options(command.unknown, command.min_obstacle_cells);
  if (!is_grid_map(command.map))
    throw UsageError(command.map + ": expected a map_server YAML file (.yaml or .yml)");
  if (command.start.empty() != command.goal.empty())
    throw UsageError(std::string(command.start.empty() ? "--start" : "--goal") +
                     ": give both --start and --goal, or neither");
  const bool with_query = !command.start.empty();
  const homotopath::Vec2d start =
      with_query ? command_line_point("--start", command.start) : homotopath::Vec2d{};
  const homotopath::Vec2d goal =
      with_query ? command_line_point("--goal", command.goal) : homotopath::Vec2d{};
  const double radius = grid_robot_radius(command.robot_radius);
  const LoadedGrid grid = load_grid(command.map, options);
  homotopath::Problem problem;
  try {
    problem = homotopath::grid_problem(grid.model, start, goal, radius);
    problem.name = std::filesystem::path(command.map).filename().string();
    if (with_query) homotopath::validate(problem, homotopath::PlannerParameters{});
  } catch (const homotopath::InvalidInput& e) {
    throw grid_error(command.map, e);
  }
  output.write(homotopath::io::map_to_json(problem, nullptr, with_query));
  output.commit();
  std::cerr << "homotopath: " << command.map << ": " << grid_summary(grid.model) << " ("
            << problem.obstacles.size() - grid.model.rectangles.size()
            << " walls round the grid added)\n";
  return kExitSuccess;
}

// ---- generate ---------------------------------------------------------------

struct GenerateCommand {
  int count = 0;
  std::string seed;  // parsed here: CLI11 would wrap "-1" around to 2^64 - 1
  double r_min = 0.002;
  double r_max = 0.05;
  std::string output;
};

int run_generate_random_circles(const GenerateCommand& command) {
  OutputFile output("--output", command.output.empty() ? "-" : command.output, ".json", true);
  if (command.count < 0 || command.count > kMaxGeneratorCount)
    throw UsageError("--count: must be in [0, " + std::to_string(kMaxGeneratorCount) + "]");
  if (!(command.r_min > 0) || !(command.r_min <= kMaxGeneratorRadius))
    throw UsageError("--rmin: must be in (0, " + format_short(kMaxGeneratorRadius) + "]");
  if (!(command.r_max >= command.r_min) || !(command.r_max <= kMaxGeneratorRadius))
    throw UsageError("--rmax: must be in [rmin, " + format_short(kMaxGeneratorRadius) + "]");
  const bool seed_is_digits = !command.seed.empty() && command.seed.size() <= 20 &&
                              command.seed.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long long seed =
      seed_is_digits ? std::strtoull(command.seed.c_str(), nullptr, 10) : 0;
  if (!seed_is_digits || errno == ERANGE)
    throw UsageError("--seed: must be an integer in [0, 2^64), got '" + command.seed + "'");
  homotopath::RandomCirclesOptions options;
  options.count = command.count;
  options.seed = static_cast<std::uint64_t>(seed);
  options.r_min = command.r_min;
  options.r_max = command.r_max;
  homotopath::Problem problem;
  try {
    problem = homotopath::random_circles(options);
  } catch (const homotopath::InvalidInput& e) {
    throw UsageError("--" + std::string(e.what()));
  }
  output.write(homotopath::io::map_to_json(problem));
  output.commit();
  return kExitSuccess;
}

// ---- command line -----------------------------------------------------------

const char* const kExitCodesHelp =
    "Exit codes:\n"
    "  0  path found and verified (validate: the path is valid)\n"
    "  1  no path found; the result says why (validate: the path is invalid, and why)\n"
    "  2  invalid input or usage; the message names the file, field or option\n";

// One line per key of kPlannerKeys (homotopath/parameter_table.hpp).
std::string planner_keys_help() {
  std::string text =
      "Planner keys for --set key=value (default; meaning [values, unit]); lengths are in\n"
      "normalised units, where the map's box is the unit square:\n";
  for (const homotopath::io::PlannerKeyHelp& key : homotopath::io::planner_key_help()) {
    std::string line = "  " + key.name + "=" + key.default_value;
    if (line.size() < 28) line.resize(28, ' ');
    text += line + " " + key.meaning + " [" + key.range + (key.unit.empty() ? "" : ", ") +
            key.unit + "]\n";
  }
  return text;
}

const char* const kSubcommands[] = {"plan", "validate", "render", "generate", "import-grid",
#ifdef HOMOTOPATH_HAVE_DRIVE
                                    "drive"
#endif
};
const char* const kGenerators[] = {"random-circles"};

// CLI11 answers an unknown subcommand with "A subcommand is required": name it
// instead. Returns true when `word` is one of `names`.
template <std::size_t N>
bool is_one_of(const std::string& word, const char* const (&names)[N]) {
  for (const char* name : names)
    if (word == name) return true;
  return false;
}

template <std::size_t N>
std::string list_of(const char* const (&names)[N]) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i)
    text += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i]);
  return text;
}

// ---- the command line's subcommands: each adds its options to `app` ----------

// --unknown and --min-obstacle-cells, for the subcommands that read occupancy grids.
void add_grid_options(CLI::App* subcommand, std::string& unknown, std::string& min_cells) {
  subcommand->add_option("--unknown", unknown,
                         "Grid maps: unknown cells are occupied (default) or free");
  subcommand->add_option("--min-obstacle-cells", min_cells,
                         "Grid maps: free the blobs of blocked cells smaller than N cells "
                         "(default 0: keep all)");
}

CLI::App* add_plan_command(CLI::App& app, PlanCommand& command) {
  CLI::App* plan = app.add_subcommand("plan",
                                      "Plan a path on a map; the result JSON goes to -o "
                                      "or standard output");
  plan->add_option("map", command.map,
                   "Map file (JSON; - reads standard input) or occupancy grid (map_server .yaml)")
      ->required();
  plan->add_option("-o,--output", command.output, "Result file (.json); default stdout");
  plan->add_option("--csv", command.csv, "Path as CSV, x,y,lambda (.csv)");
  plan->add_option("--png", command.png, "Picture (.png)");
  plan->add_option("--svg", command.svg, "Picture (.svg)");
  plan->add_option("--trace", command.trace, "One CSV row per tracking step (.csv)");
  plan->add_option("--set", command.overrides, "Override a planner key: key=value (below)")
      ->take_all()
      ->allow_extra_args(false);
  plan->add_option("--start", command.start, "Start X Y instead of the map's")
      ->expected(2)
      ->type_name("X Y");
  plan->add_option("--goal", command.goal, "Goal X Y instead of the map's")
      ->expected(2)
      ->type_name("X Y");
  plan->add_option("--robot-radius", command.robot_radius, "Robot radius instead of the map's");
  plan->add_option("--time-limit", command.time_limit,
                   "Wall-clock limit in seconds; 0 or above 1e6: none (max_steps still applies)")
      ->capture_default_str();
  add_grid_options(plan, command.unknown, command.min_obstacle_cells);
  plan->add_flag("-v,--verbose", command.verbose,
                 "Each phase (reading, validation, model, route search, widening, tracking, "
                 "exact check, writing) with its time on stderr");
  plan->footer(planner_keys_help() + "\n" + kExitCodesHelp);
  return plan;
}

CLI::App* add_validate_command(CLI::App& app, ValidateCommand& command) {
  CLI::App* validate = app.add_subcommand("validate", "Check a path file exactly against a map");
  validate->add_option("map", command.map, "Map file (JSON) or occupancy grid (map_server .yaml)")
      ->required();
  validate
      ->add_option("path", command.result,
                   "Result file (JSON, any planner), JSON array [[x, y], ...] or CSV x,y rows")
      ->required();
  validate->add_option("--robot-radius", command.robot_radius,
                       "Robot radius instead of the map's (grid maps: default 0)");
  add_grid_options(validate, command.unknown, command.min_obstacle_cells);
  validate->footer(kExitCodesHelp);
  return validate;
}

CLI::App* add_render_command(CLI::App& app, RenderCommand& command) {
  CLI::App* render = app.add_subcommand("render", "Draw a map and optionally a result's path");
  render->add_option("map", command.map, "Map file (JSON)")->required();
  render->add_option("result", command.result, "Result file (JSON)");
  render->add_option("--png", command.png, "Picture (.png)");
  render->add_option("--svg", command.svg, "Picture (.svg)");
  return render;
}

CLI::App* add_import_grid_command(CLI::App& app, ImportGridCommand& command) {
  CLI::App* import_grid = app.add_subcommand(
      "import-grid", "Model an occupancy grid (map_server .yaml) as a JSON map of rectangles");
  import_grid->add_option("map", command.map, "Occupancy grid (map_server .yaml)")->required();
  import_grid->add_option("-o,--output", command.output, "Map file (.json); default stdout");
  import_grid->add_option("--start", command.start, "Start X Y written into the map")
      ->expected(2)
      ->type_name("X Y");
  import_grid->add_option("--goal", command.goal, "Goal X Y written into the map")
      ->expected(2)
      ->type_name("X Y");
  import_grid->add_option("--robot-radius", command.robot_radius, "Robot radius")
      ->capture_default_str();
  add_grid_options(import_grid, command.unknown, command.min_obstacle_cells);
  import_grid->footer(kExitCodesHelp);
  return import_grid;
}

// `generate` and its one generator; returns the generator's subcommand.
CLI::App* add_generate_command(CLI::App& app, GenerateCommand& command) {
  CLI::App* generate = app.add_subcommand("generate", "Generate a map");
  generate->require_subcommand(1);
  CLI::App* random_circles = generate->add_subcommand(
      "random-circles", "Circles with uniform centres and radii in the unit square (Sec. VII-D)");
  random_circles->add_option("--count", command.count, "Number of circles")->required();
  random_circles->add_option("--seed", command.seed, "Random seed")->required();
  random_circles->add_option("--rmin", command.r_min, "Smallest radius")->capture_default_str();
  random_circles->add_option("--rmax", command.r_max, "Largest radius")->capture_default_str();
  random_circles->add_option("-o,--output", command.output, "Map file (.json); default stdout");
  return random_circles;
}

// The first word names the subcommand ("help" prints the help), and the word after
// "generate" the generator; an unknown one is named. Returns the exit code when the
// first words decide it, before CLI11 parses the rest.
std::optional<int> answer_first_words(CLI::App& app, int argc, char** argv) {
  if (argc >= 2 && argv[1][0] != '-') {
    const std::string word = argv[1];
    if (word == "help") {
      if (argc >= 3 && is_one_of(argv[2], kSubcommands)) {
        std::cout << app.get_subcommand(argv[2])->help();
      } else {
        std::cout << app.help();
      }
      return kExitSuccess;
    }
    if (!is_one_of(word, kSubcommands)) {
      std::cerr << "homotopath: error: unknown subcommand '" << word << "' (expected "
                << list_of(kSubcommands) << ", or help)\nRun with --help for more information.\n";
      return kExitInvalid;
    }
    if (word == "generate" && argc >= 3 && argv[2][0] != '-' && !is_one_of(argv[2], kGenerators)) {
      std::cerr << "homotopath: error: unknown generator '" << argv[2] << "' (expected "
                << list_of(kGenerators) << ")\n";
      return kExitInvalid;
    }
  }
  return std::nullopt;
}

int run(int argc, char** argv) {
  CLI::App app{"homotopath: robot path planning by homotopy continuation (EHPPM)", "homotopath"};
  app.set_version_flag("--version", "homotopath " HOMOTOPATH_VERSION);
  app.require_subcommand(1);
  app.footer(kExitCodesHelp);
  PlanCommand plan_command;
  ValidateCommand validate_command;
  RenderCommand render_command;
  ImportGridCommand import_command;
  GenerateCommand generate_command;
  CLI::App* plan = add_plan_command(app, plan_command);
  CLI::App* validate = add_validate_command(app, validate_command);
  CLI::App* render = add_render_command(app, render_command);
  CLI::App* import_grid = add_import_grid_command(app, import_command);
  CLI::App* random_circles = add_generate_command(app, generate_command);
#ifdef HOMOTOPATH_HAVE_DRIVE
  DriveCommand drive_command;
  CLI::App* drive = add_drive_command(app, drive_command);
#endif
  if (const std::optional<int> code = answer_first_words(app, argc, argv)) return *code;

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitInvalid;
  }

  if (plan->parsed()) {
    plan_command.robot_radius_given = plan->count("--robot-radius") > 0;
    return run_plan(plan_command);
  }
  if (validate->parsed()) {
    validate_command.robot_radius_given = validate->count("--robot-radius") > 0;
    return run_validate(validate_command);
  }
  if (render->parsed()) return run_render(render_command);
  if (random_circles->parsed()) return run_generate_random_circles(generate_command);
  if (import_grid->parsed()) return run_import_grid(import_command);
#ifdef HOMOTOPATH_HAVE_DRIVE
  if (drive->parsed()) return run_drive(drive_command, drive->count("--robot-radius") > 0);
#endif
  std::cerr << app.help();
  return homotopath::cli::kExitInvalid;
}

}  // namespace homotopath::cli

int main(int argc, char** argv) {
  using homotopath::cli::UsageError;
  // Nothing escapes: every failure is a message and exit code 2.
  try {
    return homotopath::cli::run(argc, argv);
  } catch (const homotopath::io::MapError& e) {
    std::cerr << "homotopath: error: " << e.what() << "\n";
  } catch (const UsageError& e) {
    std::cerr << "homotopath: error: " << e.what() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "homotopath: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "homotopath: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "homotopath: error: unexpected failure\n";
  }
  return homotopath::cli::kExitInvalid;
}
