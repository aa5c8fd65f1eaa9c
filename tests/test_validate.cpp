// validate(): the field at fault is named, down to the obstacle and the coordinate.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "homotopath/problem.hpp"

namespace homotopath {
namespace {

std::string field_at_fault(const Problem& p, const PlannerParameters& k) {
  try {
    validate(p, k);
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "(none)";
}

TEST(Validate, NamesTheFieldAtFault) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.obstacles = {Obstacle::circle({0.5, 0.2}, 0.1), Obstacle::circle({0.2, 0.5}, 0.1),
                 Obstacle::rectangle({0.7, 0.3}, {0.1, 0.2}, 10)};
  EXPECT_EQ(field_at_fault(p, {}), "(none)");
  Problem bad = p;
  bad.obstacles[1].radius = -1;
  EXPECT_EQ(field_at_fault(bad, {}), "obstacles[1].radius");
  bad = p;
  bad.obstacles[0].center.y = std::nan("");
  EXPECT_EQ(field_at_fault(bad, {}), "obstacles[0].center[1]");
  bad = p;
  bad.obstacles[2].size.x = 0;
  EXPECT_EQ(field_at_fault(bad, {}), "obstacles[2].size[0]");
  bad = p;
  bad.obstacles[2].angle_deg = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_at_fault(bad, {}), "obstacles[2].angle_deg");
  bad = p;
  bad.obstacles[1].repulsion = std::nan("");
  EXPECT_EQ(field_at_fault(bad, {}), "obstacles[1].repulsion");
  bad = p;
  bad.start.x = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_at_fault(bad, {}), "start[0]");
  PlannerParameters k;
  k.reversal_angle_deg = 200;
  EXPECT_EQ(field_at_fault(p, k), "planner.reversal_angle_deg");
}

}  // namespace
}  // namespace homotopath
