// Plans a small room in code, prints the result summary and the path.
// Build: part of the main build (build/bin/example_plan_room).
#include <iostream>

#include "homotopath/planner.hpp"

int main() {
  using homotopath::Obstacle;
  homotopath::Problem room;
  room.name = "example-room";
  room.start = {1, 1};
  room.goal = {9, 8};
  room.robot_radius = 0.25;
  room.bounds = homotopath::Bounds{{0, 0}, {10, 10}};
  room.obstacles = {
      Obstacle::rectangle({5, 4.5}, {2.5, 1}, 30),  // a table, rotated
      Obstacle::circle({3, 6}, 0.6),                // a round column
  };

  // Auto mode (the default): the planner chooses the repulsions and steps itself.
  // PlannerParameters::paper_mode() plans with the obstacles' repulsion values instead.
  homotopath::PlannerParameters parameters;
  homotopath::PlanOptions options;
  options.time_limit_s = 1;

  const homotopath::PlanResult r = homotopath::plan(room, parameters, options);
  std::cout << (r.success() ? "success" : "failed") << " (" << homotopath::to_string(r.reason)
            << "): " << r.detail << "\n"
            << "length " << r.length << " m, clearance " << r.min_clearance << " m, "
            << r.stats.steps << " steps, " << r.stats.time_ms << " ms\n";
  for (const homotopath::Vec2d& q : r.path) std::cout << q.x << " " << q.y << "\n";
  return r.success() ? 0 : 1;
}
