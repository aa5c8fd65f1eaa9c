// The homotopath command-line tool: plan, validate, render and generate maps.
//
// Exit codes: 0 path found and verified (validate: the path is valid), 1 no path
// found (validate: the path is invalid), 2 invalid input or usage.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopath/generators.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

#ifdef HOMOTOPATH_HAVE_RENDER
#include "homotopath/render/render.hpp"
#endif

#ifndef HOMOTOPATH_VERSION
#define HOMOTOPATH_VERSION "unknown"
#endif

namespace {

constexpr int kExitSuccess = 0;
constexpr int kExitNoPath = 1;
constexpr int kExitInvalid = 2;

// Bad usage or an output that cannot be written: exit 2 with this message.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Circles are drawn in the unit square, away from start and goal; beyond this
// radius the generator could search forever for a place.
constexpr double kMaxGeneratorRadius = 0.5;
constexpr int kMaxGeneratorCount = 1000000;

// Writes `text` to `path`, or to standard output for "" or "-".
void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw UsageError("cannot write to standard output");
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw UsageError(path + ": cannot open for writing: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw UsageError(path + ": cannot write: " + std::strerror(errno));
}

template <class Writer>
void write_output_with(const std::string& path, Writer writer) {
  std::ostringstream text;
  writer(text);
  write_output(path, text.str());
}

void require_pictures_available(const std::string& png, const std::string& svg) {
#ifndef HOMOTOPATH_HAVE_RENDER
  if (!png.empty() || !svg.empty())
    throw UsageError(std::string(png.empty() ? "--svg" : "--png") +
                     ": pictures are not available: homotopath was built without cairo");
#else
  (void)png;
  (void)svg;
#endif
}

void write_pictures(const homotopath::Problem& problem, const homotopath::PlanResult* result,
                    const homotopath::PlannerParameters& parameters, const std::string& png,
                    const std::string& svg) {
  require_pictures_available(png, svg);
#ifdef HOMOTOPATH_HAVE_RENDER
  homotopath::render::RenderOptions options;
  options.parameters = parameters;
  // The renderer's messages may not name the file: make sure ours does.
  const auto render_one = [&](const std::string& path, auto render_function) {
    try {
      render_function(problem, result, path, options);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      throw UsageError(what.find(path) != std::string::npos ? what : path + ": " + what);
    }
  };
  if (!png.empty()) render_one(png, homotopath::render::render_png);
  if (!svg.empty()) render_one(svg, homotopath::render::render_svg);
#else
  (void)problem;
  (void)result;
  (void)parameters;
#endif
}

std::string format_short(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// ---- plan -------------------------------------------------------------------

struct PlanCommand {
  std::string map;
  std::string output;
  std::string csv, png, svg, trace;
  std::vector<std::string> overrides;
  double time_limit_s = 1;
};

int run_plan(const PlanCommand& command) {
  if (!std::isfinite(command.time_limit_s) || command.time_limit_s < 0)
    throw UsageError("--time-limit: must be a finite number of seconds >= 0 (0: no limit)");
  require_pictures_available(command.png, command.svg);
  const homotopath::io::MapFile map = homotopath::io::read_map_file(command.map, command.overrides);

  homotopath::PlanOptions options;
  options.time_limit_s = command.time_limit_s;
  std::ofstream trace;
  if (!command.trace.empty()) {
    trace.open(command.trace, std::ios::binary | std::ios::trunc);
    if (!trace)
      throw UsageError(command.trace + ": cannot open for writing: " + std::strerror(errno));
    homotopath::io::write_trace_header(trace);
    options.on_step = [&trace](const homotopath::StepRecord<double>& record) {
      homotopath::io::write_trace_row(trace, record);
    };
  }

  homotopath::PlanResult result;
  try {
    result = homotopath::plan(map.problem, map.parameters, options);
  } catch (const homotopath::InvalidInput& e) {
    // Only reachable if plan() is stricter than validate(); keep the file name in the message.
    const std::string what = e.what();
    const std::string prefix = e.field() + ": ";
    throw homotopath::io::MapError(command.map, e.field(),
                                   what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }

  if (trace.is_open()) {
    trace.close();
    if (!trace) throw UsageError(command.trace + ": cannot write: " + std::strerror(errno));
  }

  // plan() verifies a success itself; checking again keeps exit code 0 honest.
  bool verified = false;
  if (result.success) {
    const homotopath::PathCheck check = homotopath::check_path(map.problem, result.path);
    verified = check.ok;
    if (!verified)
      std::cerr << "homotopath: warning: the planner reported success but the path fails the "
                   "check: "
                << check.message << "\n";
  }

  write_output(command.output, homotopath::io::result_to_json(result));
  if (!command.csv.empty())
    write_output_with(command.csv,
                      [&](std::ostream& out) { homotopath::io::write_path_csv(out, result); });
  write_pictures(map.problem, &result, map.parameters, command.png, command.svg);

  std::cerr << "homotopath: " << (result.success ? "success" : "failed") << " ("
            << homotopath::to_string(result.reason) << "), length " << format_short(result.length)
            << ", " << result.stats.steps << " steps";
  if (result.legs > 1) std::cerr << " in " << result.legs << " legs";
  std::cerr << ", " << format_short(result.stats.time_ms) << " ms";
  if (!result.success && !result.detail.empty()) std::cerr << ": " << result.detail;
  std::cerr << "\n";
  return verified ? kExitSuccess : kExitNoPath;
}

// ---- validate ---------------------------------------------------------------

struct ValidateCommand {
  std::string map, result;
};

int run_validate(const ValidateCommand& command) {
  const homotopath::io::MapFile map = homotopath::io::read_map_file(command.map);
  const std::vector<homotopath::Vec2d> path = homotopath::io::read_result_path(command.result);
  const homotopath::PathCheck check = homotopath::check_path(map.problem, path);
  if (!check.ok) {
    std::cerr << command.result << ": path invalid: " << check.message << "\n";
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
  if (command.png.empty() && command.svg.empty())
    throw UsageError("render: give --png PIC.png and/or --svg PIC.svg");
  require_pictures_available(command.png, command.svg);
  const homotopath::io::MapFile map = homotopath::io::read_map_file(command.map);
  if (command.result.empty()) {
    write_pictures(map.problem, nullptr, map.parameters, command.png, command.svg);
    return kExitSuccess;
  }
  homotopath::PlanResult result = homotopath::io::read_result_file(command.result, map.parameters);
  // The picture shows what the path really is in this map, whatever the file claims.
  const homotopath::PathCheck check = homotopath::check_path(map.problem, result.path);
  if (result.success && !check.ok)
    std::cerr << "homotopath: warning: " << command.result
              << " says success but the path is invalid: " << check.message << "\n";
  if (check.ok) {
    result.reason = homotopath::PlanReason::goal_reached;
  } else if (result.success || (check.starts_at_start && check.ends_at_goal)) {
    // A complete path that fails the check collides or leaves the bounds.
    result.reason = homotopath::PlanReason::collision;
    result.detail = check.message;
  }
  result.success = check.ok;
  result.min_clearance = check.min_clearance;
  result.normalisation = homotopath::normalisation_for(map.problem);
  result.model = homotopath::obstacle_models(map.problem, result.parameters);
  write_pictures(map.problem, &result, result.parameters, command.png, command.svg);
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
  write_output(command.output, homotopath::io::map_to_json(problem));
  return kExitSuccess;
}

// ---- command line -----------------------------------------------------------

int run(int argc, char** argv) {
  CLI::App app{"homotopath: robot path planning by homotopy continuation (EHPPM)", "homotopath"};
  app.set_version_flag("--version", "homotopath " HOMOTOPATH_VERSION);
  app.require_subcommand(1);

  PlanCommand plan_command;
  CLI::App* plan = app.add_subcommand("plan",
                                      "Plan a path on a map; the result JSON goes to -o "
                                      "or standard output");
  plan->add_option("map", plan_command.map, "Map file (JSON)")->required();
  plan->add_option("-o,--output", plan_command.output, "Result file (JSON); default stdout");
  plan->add_option("--csv", plan_command.csv, "Path as CSV (x,y,lambda)");
  plan->add_option("--png", plan_command.png, "Picture (PNG)");
  plan->add_option("--svg", plan_command.svg, "Picture (SVG)");
  plan->add_option("--trace", plan_command.trace, "One CSV row per tracking step");
  plan->add_option("--set", plan_command.overrides, "Override a planner key: key=value")
      ->take_all()
      ->allow_extra_args(false);
  plan->add_option("--time-limit", plan_command.time_limit_s,
                   "Wall-clock limit in seconds (0: none)")
      ->capture_default_str();

  ValidateCommand validate_command;
  CLI::App* validate =
      app.add_subcommand("validate", "Check a result file's path exactly against a map");
  validate->add_option("map", validate_command.map, "Map file (JSON)")->required();
  validate->add_option("result", validate_command.result, "Result file (JSON, any planner)")
      ->required();

  RenderCommand render_command;
  CLI::App* render = app.add_subcommand("render", "Draw a map and optionally a result's path");
  render->add_option("map", render_command.map, "Map file (JSON)")->required();
  render->add_option("result", render_command.result, "Result file (JSON)");
  render->add_option("--png", render_command.png, "Picture (PNG)");
  render->add_option("--svg", render_command.svg, "Picture (SVG)");

  GenerateCommand generate_command;
  CLI::App* generate = app.add_subcommand("generate", "Generate a map");
  generate->require_subcommand(1);
  CLI::App* random_circles = generate->add_subcommand(
      "random-circles", "Circles with uniform centres and radii in the unit square (Sec. VII-D)");
  random_circles->add_option("--count", generate_command.count, "Number of circles")->required();
  random_circles->add_option("--seed", generate_command.seed, "Random seed")->required();
  random_circles->add_option("--rmin", generate_command.r_min, "Smallest radius")
      ->capture_default_str();
  random_circles->add_option("--rmax", generate_command.r_max, "Largest radius")
      ->capture_default_str();
  random_circles->add_option("-o,--output", generate_command.output,
                             "Map file (JSON); default stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitInvalid;
  }

  if (plan->parsed()) return run_plan(plan_command);
  if (validate->parsed()) return run_validate(validate_command);
  if (render->parsed()) return run_render(render_command);
  if (random_circles->parsed()) return run_generate_random_circles(generate_command);
  std::cerr << app.help();
  return kExitInvalid;
}

}  // namespace

int main(int argc, char** argv) {
  // Nothing escapes: every failure is a message and exit code 2.
  try {
    return run(argc, argv);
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
  return kExitInvalid;
}
