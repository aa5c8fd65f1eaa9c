// Analytic derivatives of W (eqs. 4-6) and of H (eq. 13) against central finite
// differences, for circles and rotated super-ellipses.
#include <gtest/gtest.h>

#include <cmath>

#include "homotopath/generators.hpp"
#include "homotopath/homotopy_system.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/sphere_tracker.hpp"

namespace homotopath {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Relative agreement with a central difference of step h (error O(h^2)).
void expect_gradient_matches(const ObstacleField<double>& f, double x, double y) {
  const double h = 1e-6;
  const FieldValue<double> v = f.evaluate(x, y);
  const double fd_x = (f.evaluate(x + h, y).w - f.evaluate(x - h, y).w) / (2 * h);
  const double fd_y = (f.evaluate(x, y + h).w - f.evaluate(x, y - h).w) / (2 * h);
  const double scale = std::abs(v.dw_dx) + std::abs(v.dw_dy) + 1e-12;
  EXPECT_NEAR(v.dw_dx, fd_x, 1e-6 * scale) << "at (" << x << ", " << y << ")";
  EXPECT_NEAR(v.dw_dy, fd_y, 1e-6 * scale) << "at (" << x << ", " << y << ")";
}

// Random points of the unit square that lie outside every obstacle by a margin
// (the field is singular on the boundaries).
template <class Check>
void at_free_points(const ObstacleField<double>& f, int count, Check check) {
  SplitMix64 rng(7);
  int done = 0;
  for (int tries = 0; done < count && tries < 100000; ++tries) {
    const double x = rng.uniform(0, 1), y = rng.uniform(0, 1);
    bool free = true;
    for (std::size_t i = 0; i < f.circle_count(); ++i) free &= f.circle_function(i, x, y) > 0.01;
    for (std::size_t i = 0; i < f.super_ellipse_count(); ++i)
      free &= f.super_ellipse_function(i, x, y) > 0.1;
    if (!free) continue;
    check(x, y);
    ++done;
  }
  EXPECT_EQ(done, count);
}

TEST(Jacobian, CircleFieldGradient) {
  ObstacleStore<double> store(3, 0);
  ObstacleField<double> f = store.field();
  f.add_circle(0.3, 0.4, 0.1, 1e-3);
  f.add_circle(0.7, 0.2, 0.05, -2e-3);
  f.add_circle(0.6, 0.8, 0.15, 5e-4);
  at_free_points(f, 200, [&](double x, double y) { expect_gradient_matches(f, x, y); });
}

class RotatedRectangleJacobian : public ::testing::TestWithParam<int> {};

TEST_P(RotatedRectangleJacobian, SuperEllipseFieldGradient) {
  ObstacleStore<double> store(0, 3);
  ObstacleField<double> f = store.field(GetParam());
  f.add_super_ellipse(0.3, 0.3, 0.15, 0.05, 30 * kPi / 180, 1.0);
  f.add_super_ellipse(0.7, 0.6, 0.1, 0.2, -65 * kPi / 180, -0.5);
  f.add_super_ellipse(0.2, 0.8, 0.05, 0.05, 0, 2.0);
  at_free_points(f, 200, [&](double x, double y) { expect_gradient_matches(f, x, y); });
}

INSTANTIATE_TEST_SUITE_P(Eta, RotatedRectangleJacobian, ::testing::Values(1, 2, 3, 4));

class RationalSuperEllipseJacobian : public ::testing::TestWithParam<int> {};

TEST_P(RationalSuperEllipseJacobian, GradientValueAndShape) {
  // Auto mode's R = (S - 1) / (a^(2 eta - 2) + b^(2 eta - 2) + eta - 1), a = u/alpha,
  // b = v/beta: same zero set as eq. 6, circle-like growth.
  const double eta = GetParam();
  ObstacleStore<double> store(0, 2);
  ObstacleField<double> f = store.field(GetParam());
  f.set_rational_super_ellipses(true);
  const double psi = 30 * kPi / 180;
  f.add_super_ellipse(0.3, 0.3, 0.15, 0.05, psi, 1.0);
  f.add_super_ellipse(0.7, 0.6, 0.1, 0.2, -65 * kPi / 180, -0.5);
  at_free_points(f, 200, [&](double x, double y) { expect_gradient_matches(f, x, y); });
  // The value, from the formula.
  auto rational = [&](double x, double y) {
    const double a = ((x - 0.3) * std::cos(psi) + (y - 0.3) * std::sin(psi)) / 0.15;
    const double b = (-(x - 0.3) * std::sin(psi) + (y - 0.3) * std::cos(psi)) / 0.05;
    return (std::pow(a, 2 * eta) + std::pow(b, 2 * eta) - 1) /
           (std::pow(a, 2 * eta - 2) + std::pow(b, 2 * eta - 2) + eta - 1);
  };
  for (const auto& [x, y] : {std::pair{0.52, 0.41}, {0.31, 0.36}, {0.05, 0.9}})
    EXPECT_NEAR(f.super_ellipse_function(0, x, y), rational(x, y),
                1e-12 * std::max(1.0, std::fabs(rational(x, y))));
  // On the boundary of eq. 6 it vanishes too.
  const double t = 0.7;
  const double u = 0.15 * std::copysign(std::pow(std::abs(std::cos(t)), 1 / eta), std::cos(t));
  const double v = 0.05 * std::copysign(std::pow(std::abs(std::sin(t)), 1 / eta), std::sin(t));
  const double x = 0.3 + u * std::cos(psi) - v * std::sin(psi);
  const double y = 0.3 + u * std::sin(psi) + v * std::cos(psi);
  EXPECT_NEAR(f.super_ellipse_function(0, x, y), 0, 1e-12);
  // Far away it grows like a squared distance (eq. 6's S - 1 grows like distance^(2 eta)):
  // twice as far along the long axis, four times the value.
  const double far = 40 * 0.15, far_x = 0.3 + far * std::cos(psi),
               far_y = 0.3 + far * std::sin(psi);
  const double twice_x = 0.3 + 2 * far * std::cos(psi), twice_y = 0.3 + 2 * far * std::sin(psi);
  if (GetParam() > 1) {
    EXPECT_NEAR(
        f.super_ellipse_function(0, twice_x, twice_y) / f.super_ellipse_function(0, far_x, far_y),
        4.0, 0.01);
  }
}

INSTANTIATE_TEST_SUITE_P(Eta, RationalSuperEllipseJacobian, ::testing::Values(1, 2, 4, 8));

TEST(Jacobian, SuperEllipseMatchesEquation6) {
  // R = (u/alpha)^(2 eta) + (v/beta)^(2 eta) - 1, u and v in the rotated frame.
  ObstacleStore<double> store(0, 1);
  ObstacleField<double> f = store.field(2);
  const double psi = 0.4, alpha = 0.2, beta = 0.1;
  f.add_super_ellipse(0.5, 0.5, alpha, beta, psi, 1.0);
  const double x = 0.83, y = 0.41;
  const double u = (x - 0.5) * std::cos(psi) + (y - 0.5) * std::sin(psi);
  const double v = -(x - 0.5) * std::sin(psi) + (y - 0.5) * std::cos(psi);
  EXPECT_NEAR(f.super_ellipse_function(0, x, y), std::pow(u / alpha, 4) + std::pow(v / beta, 4) - 1,
              1e-12);
  EXPECT_NEAR(f.evaluate(x, y).w, 1.0 / (std::pow(u / alpha, 4) + std::pow(v / beta, 4) - 1),
              1e-12);
}

TEST(Jacobian, HomotopyJacobianMatchesFiniteDifferences) {
  ObstacleStore<double> store(2, 1);
  ObstacleField<double> f = store.field(2);
  f.add_circle(0.3, 0.4, 0.1, 1e-3);
  f.add_circle(0.7, 0.3, 0.08, -1e-3);
  f.add_super_ellipse(0.6, 0.75, 0.12, 0.05, 0.7, 1.0);
  const HomotopySystem<double> sys(f, {0.05, 0.1}, {0.95, 0.9}, 1, 4);
  const double h = 1e-6;
  at_free_points(f, 100, [&](double x, double y) {
    const double lambda = 0.37;
    const HomotopyValue<double> v = sys.evaluate({x, y, lambda});
    const auto fd = [&](Point3<double> d) {
      const HomotopyValue<double> p = sys.evaluate(Point3<double>{x, y, lambda} + d * h);
      const HomotopyValue<double> m = sys.evaluate(Point3<double>{x, y, lambda} - d * h);
      return std::pair{(p.h1 - m.h1) / (2 * h), (p.h2 - m.h2) / (2 * h)};
    };
    const Point3<double> e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const double a1[3] = {v.dh1.x, v.dh1.y, v.dh1.lambda};
    const double a2[3] = {v.dh2.x, v.dh2.y, v.dh2.lambda};
    for (int k = 0; k < 3; ++k) {
      const auto [d1, d2] = fd(e[k]);
      EXPECT_NEAR(a1[k], d1, 1e-6 * (1 + std::abs(a1[k])));
      EXPECT_NEAR(a2[k], d2, 1e-6 * (1 + std::abs(a2[k])));
    }
  });
}

// EulerPredictor::tangent against a numerical Jacobian of H (central differences):
// J t = 0 (t spans the kernel of the 2x3 Jacobian, eqs. 18-23), its lambda component is
// mu of eq. 20 with n = 2, -sg det(dH/d(x, y)), and the unit tangent the tracker uses
// has length 1 and points along the curve: a corrected point one small sphere away
// from A lies in its direction.
TEST(Jacobian, TangentIsInTheKernel) {
  ObstacleStore<double> store(1, 1);
  ObstacleField<double> f = store.field(2);
  f.add_circle(0.4, 0.5, 0.1, 1e-3);
  f.add_super_ellipse(0.7, 0.3, 0.1, 0.05, 0.3, 1.0);
  for (const auto& [m1, m2] : {std::pair{4.0, 1.0}, std::pair{1.0, 4.0}}) {
    const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, m1, m2);
    const double h = 1e-6;
    int checked = 0;
    at_free_points(f, 50, [&](double x, double y) {
      const Point3<double> q{x, y, 0.25 + 0.5 * x};
      const Point3<double> t = EulerPredictor<double>::tangent(sys.evaluate(q), sys.sg());
      // Rows of the numerical Jacobian.
      Point3<double> j1{}, j2{};
      double* r1[3] = {&j1.x, &j1.y, &j1.lambda};
      double* r2[3] = {&j2.x, &j2.y, &j2.lambda};
      const Point3<double> e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      for (int k = 0; k < 3; ++k) {
        const HomotopyValue<double> p = sys.evaluate(q + e[k] * h);
        const HomotopyValue<double> m = sys.evaluate(q - e[k] * h);
        *r1[k] = (p.h1 - m.h1) / (2 * h);
        *r2[k] = (p.h2 - m.h2) / (2 * h);
      }
      const double nt = norm(t);
      ASSERT_GT(nt, 0);
      EXPECT_NEAR(dot(j1, t), 0, 1e-7 * norm(j1) * nt) << "at (" << x << ", " << y << ")";
      EXPECT_NEAR(dot(j2, t), 0, 1e-7 * norm(j2) * nt) << "at (" << x << ", " << y << ")";
      const double det = j1.x * j2.y - j1.y * j2.x;
      EXPECT_NEAR(t.lambda, -sys.sg() * det, 1e-6 * (1 + std::abs(det)));
      ++checked;
    });
    EXPECT_EQ(checked, 50);

    // The tracker's unit tangent at A, and the curve's direction there.
    SphereTracker<double> tracker(sys, TrackerOptions<double>{});
    const Point3<double> u = tracker.state().unit_tangent;
    EXPECT_NEAR(norm(u), 1, 1e-15);
    const Point3<double> ta =
        EulerPredictor<double>::tangent(sys.evaluate(sys.start_point()), sys.sg());
    EXPECT_NEAR(dot(u, ta), norm(ta), 1e-12 * norm(ta));  // same direction
    const double radius = 1e-4;
    const Point3<double> predicted = EulerPredictor<double>::predict(sys.start_point(), radius, u);
    EXPECT_NEAR(norm(predicted - sys.start_point()), radius, 1e-18);
    NewtonCorrector<double> newton;
    newton.tolerance = 1e-14;
    const CorrectorResult<double> c = newton.correct(sys, sys.start_point(), radius, predicted);
    ASSERT_TRUE(c.converged);
    const Point3<double> chord = (c.point - sys.start_point()) * (1 / radius);
    // The chord's direction differs from the tangent by O(radius times the curvature).
    EXPECT_GT(dot(chord, u), 1 - 1e-3) << "m1 " << m1 << " m2 " << m2;
  }
}

TEST(Jacobian, FloatFieldAgreesWithDouble) {
  ObstacleStore<double> sd(1, 1);
  ObstacleStore<float> sf(1, 1);
  ObstacleField<double> fd = sd.field(2);
  ObstacleField<float> ff = sf.field(2);
  fd.add_circle(0.4, 0.5, 0.1, 1e-3);
  ff.add_circle(0.4f, 0.5f, 0.1f, 1e-3f);
  fd.add_super_ellipse(0.7, 0.3, 0.1, 0.05, 0.3, 1.0);
  ff.add_super_ellipse(0.7f, 0.3f, 0.1f, 0.05f, 0.3f, 1.0f);
  const FieldValue<double> a = fd.evaluate(0.2, 0.3);
  const FieldValue<float> b = ff.evaluate(0.2f, 0.3f);
  EXPECT_NEAR(a.w, b.w, 1e-5 * std::abs(a.w));
  EXPECT_NEAR(a.dw_dx, b.dw_dx, 1e-4 * std::abs(a.dw_dx));
}

}  // namespace
}  // namespace homotopath
