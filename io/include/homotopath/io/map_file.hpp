// Map and result files (JSON), path and trace files (CSV). Sits on top of the
// core; the core itself performs no I/O.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::io {

/// A map file: the problem and the planner parameters it sets (others default).
struct MapFile {
  Problem problem;
  PlannerParameters parameters;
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

/// Reads and validates a map file (including homotopath::validate()). Throws MapError.
/// Unknown keys, duplicate keys, non-finite numbers and wrong types are errors.
MapFile read_map_file(const std::string& path);
/// The same, with "key=value" planner overrides (see set_parameter) applied
/// before validation, so that e.g. `--set m1=2` can fix m1 == m2.
MapFile read_map_file(const std::string& path, const std::vector<std::string>& overrides);
/// The same on text already in memory; `source` names it in messages.
MapFile parse_map(const std::string& text, const std::string& source = "<map>");
MapFile parse_map(const std::string& text, const std::string& source,
                  const std::vector<std::string>& overrides);

/// Applies one "key=value" override of a planner key (the CLI's --set). Throws MapError.
void set_parameter(PlannerParameters& parameters, const std::string& assignment);

/// A map file's JSON text for this problem (and parameters, when given).
std::string map_to_json(const Problem& problem, const PlannerParameters* parameters = nullptr);

/// The result file's JSON text (see README, "Result file"), plus "stats.legs" and
/// "attempts" (auto mode). Non-finite numbers are written as null:
/// "min_clearance" is null when there are no obstacles.
std::string result_to_json(const PlanResult& result);

/// The "path" array of a result file (ours or another planner's). Throws MapError.
std::vector<Vec2d> read_result_path(const std::string& path);

/// A result file read back, for pictures: the path (required, as in
/// read_result_path), and whatever of status, reason, detail, lambda,
/// min_clearance, stats and planner parameters the file carries. `length` is
/// recomputed from the path. Fields from another planner's file that are not
/// ours, or not of our types, are ignored; planner keys the file does not
/// carry keep their values from `parameters`. Throws MapError.
PlanResult read_result_file(const std::string& path, const PlannerParameters& parameters = {});

/// "x,y,lambda" rows with a header line.
void write_path_csv(std::ostream& out, const PlanResult& result);
/// The trace: a header line, then one row per tracking step (see README, "Trace file").
void write_trace_header(std::ostream& out);
void write_trace_row(std::ostream& out, const StepRecord<double>& record);

}  // namespace homotopath::io
