// A planning problem as the firmware carries it in flash: circles only, already
// in normalised coordinates, with the planner settings of its map file.
#pragma once

#include <cstddef>

namespace homotopath::fw {

struct CircleSpec {
  double cx, cy, radius, repulsion;
};

struct MapSpec {
  const char* name;
  double start_x, start_y, goal_x, goal_y;
  double x_min, y_min, x_max, y_max;  ///< the workspace: the map's bounds
  double m1, m2;
  double r0, delta;
  bool variable_radius;
  double tolerance;
  int max_newton;
  double rotation_deg, reversal_angle_deg;
  long max_steps;
  const CircleSpec* circles;
  std::size_t circle_count;
};

}  // namespace homotopath::fw
