// Problems shared by the benchmarks: the worked example of Section VII-A and the
// random-circle maps of Section VII-D.
#pragma once

#include "homotopath/generators.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::bench {

/// Repulsion put on every random circle. The paper's default (1e-4) often ends in
/// corrector_failed or collision on random maps; 1e-3 reaches the goal on most
/// (17 of the 20 maps with fixed radius, 16 with variable radius).
inline constexpr double kRandomRepulsion = 1e-3;

/// The worked example (Section VII-A, notes): three circles of radius 0.1,
/// p = (+1e-3, -1e-3, +1e-3), m1 = 4, m2 = 1, A = (0, 0), B = (1, 1), r0 = 0.01, Delta = 2.
inline Problem worked_example_problem() {
  Problem p;
  p.name = "paper-three-circles";
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::circle({0.2, 0.2}, 0.1, 1e-3), Obstacle::circle({0.5, 0.5}, 0.1, -1e-3),
                 Obstacle::circle({0.8, 0.8}, 0.1, 1e-3)};
  return p;
}

inline PlannerParameters worked_example_parameters() {
  PlannerParameters k;
  k.mode = PlannerMode::paper;
  k.m1 = 4;
  k.m2 = 1;
  k.r0 = 0.01;
  k.delta = 2;
  return k;
}

/// `count` circles with centres in the unit square and radii in [0.002, 0.05] (the
/// paper's protocol), A = (0, 0), B = (1, 1), seed = count, repulsion kRandomRepulsion.
/// The bounds are dropped: the curve may leave the unit square (the planner's
/// workspace is then the obstacles' box plus PlannerParameters::workspace_margin).
/// With bounds [0, 1]^2 the curve leaves them near the corner A on most maps.
inline Problem random_problem(int count) {
  RandomCirclesOptions o;
  o.count = count;
  o.seed = static_cast<std::uint64_t>(count);
  Problem p = random_circles(o);
  p.bounds.reset();
  for (Obstacle& c : p.obstacles) c.repulsion = kRandomRepulsion;
  return p;
}

/// The paper's method with the paper's defaults: m1 = 1, m2 = 4, r0 = 0.01, Delta = 2.
inline PlannerParameters paper_parameters(bool variable_radius) {
  PlannerParameters k;
  k.mode = PlannerMode::paper;
  k.variable_radius = variable_radius;
  return k;
}

}  // namespace homotopath::bench
