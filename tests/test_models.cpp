// The planner's obstacle models: the containing super-ellipse really contains the
// inflated rectangle and is tight; the paper's model lies inside the rectangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "homotopath/generators.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/planner.hpp"

namespace homotopath {
namespace {

constexpr double kPi = 3.14159265358979323846;

double super_ellipse(double u, double v, double alpha, double beta, int eta) {
  return std::pow(std::abs(u) / alpha, 2 * eta) + std::pow(std::abs(v) / beta, 2 * eta);
}

struct Case {
  double a, b, r;
  int eta;
};

class ContainingSuperEllipse : public ::testing::TestWithParam<Case> {};

TEST_P(ContainingSuperEllipse, ContainsTheRoundedRectangleAndTouchesIt) {
  const Case c = GetParam();
  const Vec2d ab = containing_super_ellipse(c.a, c.b, c.r, c.eta);
  // Dense points of the rounded rectangle's boundary (first quadrant; the shapes are symmetric).
  double worst = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = kPi / 2 * i / 20000;
    worst = std::max(
        worst, super_ellipse(c.a + c.r * std::cos(t), c.b + c.r * std::sin(t), ab.x, ab.y, c.eta));
  }
  for (int i = 0; i <= 1000; ++i) {
    worst = std::max(worst, super_ellipse(c.a + c.r, c.b * i / 1000, ab.x, ab.y, c.eta));
    worst = std::max(worst, super_ellipse(c.a * i / 1000, c.b + c.r, ab.x, ab.y, c.eta));
  }
  EXPECT_LE(worst, 1.0);
  // Tight: the boundary comes within 0.2 % of touching.
  EXPECT_GT(worst, 0.99) << "margin " << ab.x - c.a - c.r;
  EXPECT_NEAR(ab.x - c.a, ab.y - c.b, 1e-12);  // equal margins
}

INSTANTIATE_TEST_SUITE_P(Shapes, ContainingSuperEllipse,
                         ::testing::Values(Case{0.5, 0.5, 0, 2}, Case{0.5, 0.5, 0.25, 2},
                                           Case{1, 0.25, 0.25, 2}, Case{5, 0.1, 0, 2},
                                           Case{5, 0.1, 0.25, 2}, Case{0.3, 0.6, 0.25, 4},
                                           Case{5, 0.1, 0.25, 8}, Case{0.01, 2, 0.001, 1}));

TEST(ContainingSuperEllipse, ClosedFormWithoutRobotRadius) {
  // w = h, r = 0: m = (w/2)(2^(1/(2 eta)) - 1).
  for (int eta : {1, 2, 4}) {
    const Vec2d ab = containing_super_ellipse(0.5, 0.5, 0, eta);
    EXPECT_NEAR(ab.x, 0.5 * std::pow(2.0, 1.0 / (2 * eta)), 1e-8);
  }
}

TEST(ObstacleModels, PaperModelLiesInsideTheRectangle) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.robot_radius = 0.01;
  p.obstacles = {Obstacle::rectangle({0.5, 0.5}, {0.3, 0.1}, 30, 2.0),
                 Obstacle::circle({0.2, 0.8}, 0.05)};
  PlannerParameters k;
  k.rectangle_model = RectangleModel::inscribed;
  const std::vector<ModelObstacle> m = obstacle_models(p, k);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_DOUBLE_EQ(m[0].alpha, 0.15 + 0.01);
  EXPECT_DOUBLE_EQ(m[0].beta, 0.05 + 0.01);
  EXPECT_DOUBLE_EQ(m[0].repulsion, 2.0);
  EXPECT_DOUBLE_EQ(m[1].radius, 0.06);
  EXPECT_DOUBLE_EQ(m[1].repulsion, 1e-4);  // the default for circles
  k.rectangle_model = RectangleModel::contain;
  const std::vector<ModelObstacle> c = obstacle_models(p, k);
  EXPECT_GT(c[0].alpha, m[0].alpha);
}

TEST(Normalisation, BoundsBecomeTheUnitSquare) {
  Problem p;
  p.start = {6, 2};
  p.goal = {19, 13};
  p.bounds = Bounds{{0, 0}, {20, 20}};
  const Normalisation n = normalisation_for(p);
  EXPECT_DOUBLE_EQ(n.scale, 1.0 / 20);
  const Vec2d q = n.to_normalised({19, 13});
  EXPECT_DOUBLE_EQ(q.x, 0.95);
  EXPECT_DOUBLE_EQ(q.y, 0.65);
  const Vec2d w = n.to_world(q);
  EXPECT_DOUBLE_EQ(w.x, 19);
  EXPECT_DOUBLE_EQ(w.y, 13);
}

}  // namespace
}  // namespace homotopath

namespace homotopath {
namespace {

TEST(ObstacleFieldClearance, IsALowerBoundOfTheDistanceToTheModels) {
  ObstacleStore<double> store(1, 2);
  ObstacleField<double> f = store.field(8);
  f.add_circle(0.2, 0.2, 0.1, 1e-3);
  f.add_super_ellipse(0.6, 0.6, 0.3, 0.05, 0.5, 1.0);
  f.add_super_ellipse(0.3, 0.8, 0.1, 0.1, -0.3, 1.0);
  // Dense boundary points of the three models.
  std::vector<Vec2d> boundary;
  for (int k = 0; k < 4000; ++k) {
    const double t = 2 * kPi * k / 4000, c = std::cos(t), s = std::sin(t);
    boundary.push_back({0.2 + 0.1 * c, 0.2 + 0.1 * s});
    const struct {
      double cx, cy, a, b, psi;
    } e[2] = {{0.6, 0.6, 0.3, 0.05, 0.5}, {0.3, 0.8, 0.1, 0.1, -0.3}};
    for (const auto& q : e) {
      const double u = q.a * std::copysign(std::pow(std::abs(c), 1.0 / 8), c);
      const double v = q.b * std::copysign(std::pow(std::abs(s), 1.0 / 8), s);
      boundary.push_back({q.cx + u * std::cos(q.psi) - v * std::sin(q.psi),
                          q.cy + u * std::sin(q.psi) + v * std::cos(q.psi)});
    }
  }
  SplitMix64 rng(3);
  int positive_bounds = 0;
  for (int k = 0; k < 2000; ++k) {
    const double x = rng.uniform(0, 1), y = rng.uniform(0, 1);
    if (f.first_containing(x, y).inside) continue;
    double exact = 1e300;
    for (const Vec2d& b : boundary) exact = std::min(exact, std::hypot(x - b.x, y - b.y));
    const double bound = f.clearance(x, y);
    EXPECT_LE(bound, exact + 1e-9) << "at (" << x << ", " << y << ")";
    positive_bounds += bound > 0;
  }
  EXPECT_GT(positive_bounds, 0);
}

}  // namespace
}  // namespace homotopath
