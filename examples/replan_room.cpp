// A robot that replans as it drives: the room is checked and modelled once
// (PreparedWorld), then each replan takes only the robot's position and the goal.
// Here the robot drives 2 m along each plan before it plans again.
// Build: part of the main build (build/bin/example_replan_room).
#include <cmath>
#include <iostream>
#include <vector>

#include "homotopath/planner.hpp"

namespace {

// The point `distance` along a polyline (its end when the polyline is shorter).
homotopath::Vec2d point_along(const std::vector<homotopath::Vec2d>& path, double distance) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const homotopath::Vec2d d = path[i + 1] - path[i];
    const double length = std::hypot(d.x, d.y);
    if (distance <= length) return path[i] + d * (distance / length);
    distance -= length;
  }
  return path.back();
}

}  // namespace

int main() {
  using homotopath::Obstacle;
  homotopath::Problem room;
  room.name = "example-room";
  room.robot_radius = 0.25;
  room.bounds = homotopath::Bounds{{0, 0}, {10, 10}};
  room.obstacles = {
      Obstacle::rectangle({5, 4.5}, {2.5, 1}, 30),  // a table, rotated
      Obstacle::circle({3, 6}, 0.6),                // a round column
      Obstacle::rectangle({7.5, 7}, {0.2, 4}),      // a partition wall
  };
  const homotopath::PreparedWorld world(room);  // auto mode
  const homotopath::Vec2d goal{9, 8};
  homotopath::Vec2d robot{1, 1};
  for (int replan = 0; replan < 20; ++replan) {
    const homotopath::PlanResult r = world.plan(robot, goal);
    std::cout << "from (" << robot.x << ", " << robot.y << "): " << homotopath::to_string(r.reason)
              << ", " << r.length << " m to go, " << r.stats.time_ms << " ms\n";
    if (!r.success()) return 1;
    if (r.length <= 2) {
      std::cout << "arrived\n";
      return 0;
    }
    robot = point_along(r.path, 2);
  }
  return 1;
}
