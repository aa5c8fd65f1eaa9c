// libFuzzer target for the map parser: any byte string either parses into a
// valid map or is rejected with MapError. Nothing else may escape, crash or hang.
// A parsed map must come back from the writer unchanged: the writer's text is
// parsed again (a MapError there is a bug, not a rejected input), every field of
// the problem and the planner parameters compared, and written again identically.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "homotopath/io/map_file.hpp"

namespace {

using homotopath::Obstacle;
using homotopath::PlannerParameters;
using homotopath::Problem;
using homotopath::Vec2d;

[[noreturn]] void round_trip_bug(const char* what, const std::string& written) {
  std::fprintf(stderr, "map round trip: %s\nthe writer wrote:\n%s\n", what, written.c_str());
  std::abort();
}

// Equal values; -0 and 0 count as equal (the writer prints "-0", which reads back as -0).
bool same(Vec2d a, Vec2d b) {
  return a.x == b.x && a.y == b.y;
}

const char* first_difference(const Obstacle& a, const Obstacle& b) {
  if (a.shape != b.shape) return "obstacle shape";
  if (!same(a.center, b.center)) return "obstacle center";
  if (a.radius != b.radius) return "obstacle radius";
  if (!same(a.size, b.size)) return "obstacle size";
  if (a.angle_deg != b.angle_deg) return "obstacle angle_deg";
  if (a.repulsion.has_value() != b.repulsion.has_value()) return "obstacle repulsion given";
  if (a.repulsion && *a.repulsion != *b.repulsion) return "obstacle repulsion";
  return nullptr;
}

const char* first_difference(const Problem& a, const Problem& b) {
  if (a.name != b.name) return "name";
  if (!same(a.start, b.start)) return "start";
  if (!same(a.goal, b.goal)) return "goal";
  if (a.robot_radius != b.robot_radius) return "robot_radius";
  if (a.bounds.has_value() != b.bounds.has_value()) return "bounds given";
  if (a.bounds && (!same(a.bounds->min, b.bounds->min) || !same(a.bounds->max, b.bounds->max)))
    return "bounds";
  if (a.obstacles.size() != b.obstacles.size()) return "obstacle count";
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    if (const char* d = first_difference(a.obstacles[i], b.obstacles[i])) return d;
  return nullptr;
}

const char* first_difference(const PlannerParameters& a, const PlannerParameters& b) {
  if (a.mode != b.mode) return "planner.mode";
  if (a.m1 != b.m1) return "planner.m1";
  if (a.m2 != b.m2) return "planner.m2";
  if (a.r0 != b.r0) return "planner.r0";
  if (a.delta != b.delta) return "planner.delta";
  if (a.tolerance != b.tolerance) return "planner.tolerance";
  if (a.max_newton != b.max_newton) return "planner.max_newton";
  if (a.rotation_deg != b.rotation_deg) return "planner.rotation_deg";
  if (a.variable_radius != b.variable_radius) return "planner.variable_radius";
  if (a.eta != b.eta) return "planner.eta";
  if (a.max_steps != b.max_steps) return "planner.max_steps";
  if (a.rectangle_model != b.rectangle_model) return "planner.rectangle_model";
  if (a.reversal_angle_deg != b.reversal_angle_deg) return "planner.reversal_angle_deg";
  if (a.workspace_margin != b.workspace_margin) return "planner.workspace_margin";
  if (a.clearance != b.clearance) return "planner.clearance";
  return nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace io = homotopath::io;
  const std::string text(reinterpret_cast<const char*>(data), size);
  io::MapFile map;
  try {
    map = io::parse_map(text, "<fuzz>");
  } catch (const io::MapError&) {
    return 0;  // rejected input: fine
  }
  const std::string written = io::map_to_json(map.problem, &map.parameters);
  io::MapFile again;
  try {
    again = io::parse_map(written, "<again>");
  } catch (const io::MapError& e) {
    round_trip_bug(e.what(), written);
  }
  if (const char* d = first_difference(map.problem, again.problem)) round_trip_bug(d, written);
  if (const char* d = first_difference(map.parameters, again.parameters))
    round_trip_bug(d, written);
  if (io::map_to_json(again.problem, &again.parameters) != written)
    round_trip_bug("the second write differs from the first", written);
  return 0;
}
