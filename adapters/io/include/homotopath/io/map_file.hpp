// Map and result files (JSON), path and trace files (CSV). Sits on top of the
// core; the core itself performs no I/O.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopath/occupancy_grid.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::io {

/// What a map file holds: the problem AND the planner parameters of its `planner`
/// block (keys it does not set keep PlannerParameters{}'s defaults). Plan with both,
/// `plan(map.problem, map.parameters)`, to get the path `homotopath plan` gives.
struct MapFile {
  Problem problem;
  PlannerParameters parameters;
};

/// The largest inputs the readers accept; beyond them a file is refused with a
/// MapError naming the file and the field, and reading stops at the limit (so a
/// wrong file, or /dev/zero, costs neither the memory nor the time).
namespace limits {
/// Bytes of one map, result or path file (or of standard input).
inline constexpr std::size_t max_file_bytes = std::size_t{256} << 20;  // 256 MiB
/// Bytes of any string of a map file (the name, obstacle types, keys) after decoding.
inline constexpr std::size_t max_map_string_bytes = 1024;
/// Bytes of any string of a result file (another planner's fields may be long).
inline constexpr std::size_t max_result_string_bytes = std::size_t{1} << 20;  // 1 MiB
/// Obstacles of one map (and items of any other array of a map file).
inline constexpr std::size_t max_obstacles = 1000000;
/// Points of a path in a result or path file.
inline constexpr std::size_t max_path_points = 4000000;
/// Largest magnitude of a coordinate, size or radius (world units) in a map or path.
inline constexpr double max_coordinate = 1e300;  // the core's range (map_frame.hpp)
/// Bytes of one line of a CSV path file.
inline constexpr std::size_t max_csv_line_bytes = 65536;
}  // namespace limits

/// What `homotopath plan` changes in a map before it is checked: `--set key=value`
/// planner overrides (see set_parameter), `--start X Y`, `--goal X Y` and
/// `--robot-radius R`, so that one map serves many queries.
struct MapOverrides {
  std::vector<std::string> planner;
  std::optional<Vec2d> start, goal;
  std::optional<double> robot_radius;
};

/// Bad input with its location. what() reads "FILE:LINE:COLUMN: FIELD: message"
/// with the parts that are known, e.g. "maps/a.json: obstacles[3].radius: must be > 0".
class MapError : public std::runtime_error {
 public:
  MapError(std::string file, std::string field, const std::string& message, int line = 0,
           int column = 0);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }  ///< e.g. "obstacles[3].radius"; may be empty
  int line() const { return line_; }                   ///< 1-based; 0 when unknown
  int column() const { return column_; }

 private:
  std::string file_, field_;
  int line_, column_;
};

/// Reads a map file into what the CLI plans with: the problem and the map's planner
/// parameters, with `overrides` applied, checked by homotopath::validate(). `path`
/// "-" reads standard input; pipes and other streams are read up to the limits.
/// Unknown keys, duplicate keys, non-finite numbers, wrong types and values beyond
/// `limits` are errors. Throws MapError.
MapFile read_map(const std::string& path, const MapOverrides& overrides = {});
/// The same as read_map(): returns the problem AND the map's planner parameters
/// (MapFile::parameters). Taking only `.problem` and planning with other parameters
/// plans a different problem from the one the map describes.
MapFile read_map_file(const std::string& path);
/// read_map() with only `--set`-style planner overrides.
MapFile read_map_file(const std::string& path, const std::vector<std::string>& overrides);
/// The same on text already in memory; `source` names it in messages.
MapFile parse_map(const std::string& text, const std::string& source = "<map>");
MapFile parse_map(const std::string& text, const std::string& source,
                  const std::vector<std::string>& overrides);
MapFile parse_map(const std::string& text, const std::string& source,
                  const MapOverrides& overrides);

/// InvalidInput's what() is "field: message": the message alone, for a MapError that
/// names the field itself.
std::string message_without_field(const InvalidInput& e);

/// A number written in decimal, as JSON writes numbers (an optional leading '+'
/// aside): "-1.5", "2e-3", "40". Empty when `text` is anything else (hexadecimal,
/// "inf", "nan", spaces, a trailing character) or overflows a double.
std::optional<double> parse_decimal(const std::string& text);

/// `value` with at most 6 significant digits ("%.6g"), as numbers appear in messages.
std::string short_number(double value);

/// Applies one "key=value" override of a planner key (the CLI's --set). Throws MapError.
void set_parameter(PlannerParameters& parameters, const std::string& assignment);

/// A map file's JSON text for this problem (and parameters, when given). Without
/// `with_query` the start and goal are left out: such a map is planned with --start and
/// --goal (MapOverrides), and read_map() requires them.
std::string map_to_json(const Problem& problem, const PlannerParameters* parameters = nullptr,
                        bool with_query = true);

/// The result file's JSON text (see README, "Result file"), plus "stats.legs" and
/// "attempts" (auto mode). Non-finite numbers are written as null:
/// "min_clearance" is null when there are no obstacles.
std::string result_to_json(const PlanResult& result);
/// The result file of a plan on an occupancy grid: result_to_json(plan.result) and a
/// "grid" object (the file, its size, resolution and origin, its blocked cells and
/// rectangles, the speckle removed, and the exact check against the cells).
std::string result_to_json(const GridPlan& plan, const OccupancyGrid& grid,
                           const std::string& grid_file);

/// A planner key of kPlannerKeys (homotopath/parameter_table.hpp) for help texts: its
/// name, its default (PlannerParameters{}'s, written as `--set` takes it: "auto", "1",
/// "1e-06", "true"), what it means, its unit ("" for none) and the values it takes.
struct PlannerKeyHelp {
  std::string name, default_value, meaning, unit, range;
};
const std::vector<PlannerKeyHelp>& planner_key_help();
/// README's table of planner keys: one Markdown row per key of planner_key_help(), the
/// default as a map file writes it.
std::string planner_keys_markdown();

/// The path in a path file, whatever wrote it: a result file (ours or another
/// planner's: only its "path" is read, other fields are ignored), a bare JSON array
/// of points `[[x, y], ...]`, or CSV with rows "x,y[,...]" (columns after the second
/// are ignored; a first line whose first field is not a number is a header), as
/// `homotopath plan --csv` writes it. "-" reads standard input. Throws MapError.
std::vector<Vec2d> read_path_file(const std::string& path);
/// The "path" array of a result file (ours or another planner's); the same as
/// read_path_file(). Throws MapError.
std::vector<Vec2d> read_result_path(const std::string& path);

/// A result file read back, for pictures: the path (required, as in
/// read_result_path), and whatever of status, reason, detail, lambda,
/// min_clearance, stats and planner parameters the file carries. `length` is
/// recomputed from the path. Fields from another planner's file that are not
/// ours, or not of our types, are ignored; planner keys the file does not
/// carry, or carry with values that are not ours (another planner's "mode"), keep
/// their values from `parameters`. Throws MapError for a missing or bad path, a
/// syntax error or a file beyond `limits`.
PlanResult read_result_file(const std::string& path, const PlannerParameters& parameters = {});

/// "x,y,lambda" rows with a header line.
void write_path_csv(std::ostream& out, const PlanResult& result);
/// The trace: a header line, then one row per tracking step (see README, "Trace file").
void write_trace_header(std::ostream& out);
void write_trace_row(std::ostream& out, const StepRecord<double>& record);

}  // namespace homotopath::io
