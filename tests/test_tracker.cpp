// The tracker's parts and its honest endings: every status and every plan reason is
// produced by a test here (no_path_exists in test_auto_mode.cpp), and nothing runs past
// its budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "homotopath/obstacle_store.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/sphere_tracker.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

TEST(RadiusPolicy, StaysWithinR0AndDeltaR0) {
  RadiusPolicy<double> p;
  p.r0 = 0.01;
  p.delta = 2;
  for (double a : {0.0, 0.1, 1.0, 10.0})
    for (double b : {1e-9, 0.1, 1.0, 10.0}) {
      const double r = p.next(a, b);
      EXPECT_GE(r, 0.01);
      EXPECT_LE(r, 0.02);
    }
  EXPECT_DOUBLE_EQ(p.next(1.0, 0.0), 0.01);                // mu = 0: exp(-inf) = 0
  EXPECT_NEAR(p.next(2.76462, 2.739132), 0.013644, 1e-6);  // eq. 54
  p.variable = false;
  EXPECT_DOUBLE_EQ(p.next(2.76462, 2.739132), 0.01);
}

TEST(ReversalGuard, DetectsThePointBehind) {
  ReversalGuard<double> g;  // 60 degrees
  const Point3<double> c{0, 0, 0}, back{-1, 0, 0};
  EXPECT_TRUE(g.is_reversal(c, {-0.01, 0.001, 0}, back));
  EXPECT_FALSE(g.is_reversal(c, {0.01, 0.001, 0}, back));
  EXPECT_FALSE(g.is_reversal(c, {0, 0.01, 0}, back));  // 90 degrees off: not behind
}

// One circle at (0.5, 0.5), r = 0.1, p = 1e-3, between A = (0, 0) and B = (1, 1).
struct OneCircleSystem {
  OneCircleSystem() = default;
  OneCircleSystem(const OneCircleSystem&) = delete;
  OneCircleSystem& operator=(const OneCircleSystem&) = delete;
  static ObstacleField<double> with_circle(ObstacleStore<double>& store) {
    ObstacleField<double> f = store.field();
    f.add_circle(0.5, 0.5, 0.1, 1e-3);
    return f;
  }
  ObstacleStore<double> store{1, 0};
  ObstacleField<double> field = with_circle(store);
  HomotopySystem<double> sys{field, {0, 0}, {1, 1}, 4, 1};
};

TEST(NewtonCorrector, ConvergesOnTheSphereAndTheCurve) {
  const OneCircleSystem one;
  const HomotopySystem<double>& sys = one.sys;
  NewtonCorrector<double> n;
  n.tolerance = 1e-12;
  const CorrectorResult<double> r = n.correct(sys, {0, 0, 0}, 0.05, {0.03, 0.03, 0.03});
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(norm(r.point), 0.05, 1e-10);
  const HomotopyValue<double> v = sys.evaluate(r.point);
  EXPECT_NEAR(v.h1, 0, 1e-12);
  EXPECT_NEAR(v.h2, 0, 1e-12);
  EXPECT_LT(r.iterations, 10);
  // An impossible budget reports failure rather than a bad point.
  n.max_iterations = 1;
  n.tolerance = 1e-300;
  EXPECT_FALSE(n.correct(sys, {0, 0, 0}, 0.05, {0.03, 0.03, 0.03}).converged);
}

// The relative tolerance holds the residual below that fraction of a small radius,
// and the absolute tolerance caps it on large ones.
TEST(NewtonCorrector, RelativeToleranceScalesWithTheRadius) {
  const OneCircleSystem one;
  const HomotopySystem<double>& sys = one.sys;
  NewtonCorrector<double> strict;
  strict.tolerance = 1e-13;
  NewtonCorrector<double> n;
  n.tolerance = 1e-4;
  n.relative_tolerance = 1e-2;
  for (const double radius : {1e-4, 1e-3, 0.05}) {
    const Point3<double> guess{0.6 * radius, 0.6 * radius, 0.6 * radius};
    const CorrectorResult<double> exact = strict.correct(sys, {0, 0, 0}, radius, guess);
    ASSERT_TRUE(exact.converged) << radius;
    // 2e-5 off the curve: within the absolute tolerance, not within 1 % of 1e-4.
    const Point3<double> off = exact.point + Point3<double>{2e-5, -2e-5, 0};
    const CorrectorResult<double> r = n.correct(sys, {0, 0, 0}, radius, off);
    ASSERT_TRUE(r.converged) << radius;
    EXPECT_LT(r.residual, std::min(1e-4, 1e-2 * radius)) << radius;
    if (radius == 1e-4) {
      EXPECT_GE(r.iterations, 1);
      // Without it the corrector takes the point as it is.
      n.relative_tolerance = 0;
      const CorrectorResult<double> loose = n.correct(sys, {0, 0, 0}, radius, off);
      n.relative_tolerance = 1e-2;
      ASSERT_TRUE(loose.converged);
      EXPECT_EQ(loose.iterations, 0);
      EXPECT_GT(loose.residual, 1e-6);
    }
  }
}

// A run that stops contracting is given up at once: with an unreachable tolerance
// Newton stalls at the rounding floor, and with contraction 0.5 the corrector stops
// there instead of using all its updates; on a reachable one it converges as before.
TEST(NewtonCorrector, ContractionGivesUpOnAStalledRun) {
  const OneCircleSystem one;
  const auto correct = [&one](const NewtonCorrector<double>& n) {
    return n.correct(one.sys, {0, 0, 0}, 0.05, {0.03, 0.03, 0.03});
  };
  NewtonCorrector<double> n;
  n.tolerance = 1e-300;
  const CorrectorResult<double> plain = correct(n);
  n.contraction = 0.5;
  const CorrectorResult<double> stopped = correct(n);
  EXPECT_FALSE(plain.converged);
  EXPECT_FALSE(stopped.converged);
  EXPECT_EQ(plain.iterations, n.max_iterations);
  EXPECT_LT(stopped.iterations, 10);
  n.tolerance = 1e-12;
  const CorrectorResult<double> reached = correct(n);
  n.contraction = 0;
  const CorrectorResult<double> reference = correct(n);
  ASSERT_TRUE(reached.converged);
  EXPECT_EQ(reached.iterations, reference.iterations);
  EXPECT_EQ(reached.point.x, reference.point.x);
  EXPECT_EQ(reached.point.y, reference.point.y);
}

Problem one_circle() {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::circle({0.5, 0.5}, 0.1, 1e-3)};
  return p;
}

TEST(TrackerEndings, MaxSteps) {
  PlannerParameters k = PlannerParameters::paper_mode();
  k.max_steps = 5;
  const PlanResult r = plan(one_circle(), k);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::max_steps);
  EXPECT_EQ(r.stats.steps, 5);
  EXPECT_EQ(r.path.size(), 6u);  // the start and five accepted points
}

TEST(TrackerEndings, TimeLimitStopsTheTrace) {
  PlanOptions o;
  o.time_limit_s = 1e-9;
  const PlanResult r = plan(one_circle(), PlannerParameters::paper_mode(), o);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::time_limit);
}

TEST(TrackerEndings, LeftWorkspace) {
  // A strong repulsion pushes the curve out of the tight bounds.
  Problem p = one_circle();
  p.obstacles[0].repulsion = 0.5;
  const PlanResult r = plan(p, PlannerParameters::paper_mode());
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::left_workspace) << to_string(r.reason);
}

TEST(TrackerEndings, StartInsideTheModelOnly) {
  // The start is free of the true rectangle but inside its containing super-ellipse.
  Problem p;
  p.start = {0.202,
             0.5};  // 0.002 from the rectangle; its models reach 0.2044 (eta 8), 0.219 (eta 2)
  p.goal = {1, 1};
  p.obstacles = {Obstacle::rectangle({0.1, 0.5}, {0.2, 0.2})};
  const PlanResult paper = plan(p, PlannerParameters::paper_mode());
  EXPECT_FALSE(paper.success());
  EXPECT_EQ(paper.reason, PlanReason::start_inside_model);
  // Auto mode shrinks the model for the leg that starts inside it.
  const PlanResult automatic = plan(p);
  EXPECT_TRUE(automatic.success()) << to_string(automatic.reason) << ": " << automatic.detail;
  EXPECT_TRUE(independent::independently_valid(p, automatic.path));
}

TEST(TrackerEndings, StopEndsWithTimeLimit) {
  ObstacleStore<double> store(0, 0);
  ObstacleField<double> f = store.field();
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  SphereTracker<double> t(sys, TrackerOptions<double>{});
  EXPECT_EQ(t.step(), TrackStatus::tracking);
  t.stop();
  EXPECT_EQ(t.step(), TrackStatus::time_limit);
  EXPECT_STREQ(to_string(TrackStatus::time_limit), "time_limit");
}

TEST(TrackerEndings, FloatTrackerReachesTheGoal) {
  StaticObstacleStore<float, 3, 0> store;
  ObstacleField<float> f = store.field();
  f.add_circle(0.2f, 0.2f, 0.1f, 1e-3f);
  f.add_circle(0.5f, 0.5f, 0.1f, -1e-3f);
  f.add_circle(0.8f, 0.8f, 0.1f, 1e-3f);
  const HomotopySystem<float> sys(f, {0, 0}, {1, 1}, 4, 1);
  TrackerOptions<float> o;
  o.tolerance = 1e-5f;  // float carries about 7 digits
  SphereTracker<float> t(sys, o);
  TrackStatus s = TrackStatus::tracking;
  while (s == TrackStatus::tracking) s = t.step();
  EXPECT_EQ(s, TrackStatus::success);
  EXPECT_EQ(t.state().point.x, 1.0f);
}

// The angle between consecutive chords of a traced path, degrees.
double turn_deg(const Point3<double>& a, const Point3<double>& b, const Point3<double>& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  const double cosine = (ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy));
  return std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180 / 3.14159265358979323846;
}

// Adaptive step control with a largest radius of 0.2 (auto mode's) and a turn limit.
TrackerOptions<double> adaptive_turn_limited(double max_turn_deg) {
  TrackerOptions<double> o;
  o.step_control = StepControl::adaptive;
  o.r_max = 0.2;
  o.max_turn_deg = max_turn_deg;
  return o;
}

// Steps the tracker to its end: the accepted points from A on (B not included), the
// status, and whether a point was refused for turning too sharply.
struct TracedPoints {
  std::vector<Point3<double>> points;
  TrackStatus status = TrackStatus::tracking;
  bool refused_sharp = false;
};
TracedPoints trace_points(SphereTracker<double>& t) {
  TracedPoints out{{t.state().point}};
  StepRecord<double> rec;
  while (out.status == TrackStatus::tracking) {
    out.status = t.step(&rec);
    out.refused_sharp |= rec.too_sharp;
    if (rec.accepted && out.status == TrackStatus::tracking) out.points.push_back(t.state().point);
  }
  return out;
}

// Adaptive control with max_turn_deg: no accepted chord turns from the one before by
// more than the limit (the step into the goal excepted: it is not a traced chord).
// Without the limit the same curve, at the same largest radius, turns more.
TEST(TrackerTurnLimit, ChordsTurnNoMoreThanTheLimit) {
  ObstacleStore<double> store(3, 0);
  ObstacleField<double> f = store.field();
  f.add_circle(0.3, 0.25, 0.08, 2e-3);
  f.add_circle(0.5, 0.55, 0.1, -2e-3);
  f.add_circle(0.75, 0.7, 0.06, 2e-3);
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  double largest[2] = {0, 0};
  for (const double limit : {0.0, 12.0}) {
    const TrackerOptions<double> o = adaptive_turn_limited(limit);
    SphereTracker<double> t(sys, o);
    const TracedPoints traced = trace_points(t);
    const std::vector<Point3<double>>& points = traced.points;
    ASSERT_EQ(traced.status, TrackStatus::success);
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
      largest[limit > 0] =
          std::max(largest[limit > 0], turn_deg(points[i - 1], points[i], points[i + 1]));
    if (limit > 0) {
      EXPECT_TRUE(traced.refused_sharp);
      EXPECT_LE(largest[1], limit + 1e-9);
    }
  }
  EXPECT_GT(largest[0], 12.0);
}

// Refusing an iterate whose chord already turns far beyond the limit, before Newton
// converges, saves corrector updates and keeps the limit: every accepted chord still
// turns at most max_turn_deg.
TEST(TrackerTurnLimit, EarlyRefusalSavesNewtonUpdates) {
  // Walls (eta = 8, auto mode's form) around which the curve bends sharply.
  ObstacleStore<double> store(1, 3);
  ObstacleField<double> f = store.field(8);
  f.set_rational_super_ellipses(true);
  f.add_circle(0.55, 0.62, 0.06, -2e-3);
  f.add_super_ellipse(0.15, 0.3, 0.12, 0.04, 0.4, -1e-3);
  f.add_super_ellipse(0.45, 0.35, 0.1, 0.05, -0.7, 2e-3);
  f.add_super_ellipse(0.7, 0.9, 0.15, 0.03, 0.2, -1e-3);
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  long updates[2] = {0, 0};
  for (const int early : {0, 1}) {
    TrackerOptions<double> o = adaptive_turn_limited(12);
    o.tolerance = 1e-4;
    o.relative_tolerance = 1e-2;
    o.early_turn_factor = early ? 1.5 : 0.0;
    SphereTracker<double> t(sys, o);
    const TracedPoints traced = trace_points(t);
    const std::vector<Point3<double>>& points = traced.points;
    ASSERT_EQ(traced.status, TrackStatus::success) << early;
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
      EXPECT_LE(turn_deg(points[i - 1], points[i], points[i + 1]), 12 + 1e-9) << early;
    updates[early] = t.state().newton_iterations;
  }
  EXPECT_LT(updates[1], updates[0]);
}

// Adaptive steps keep each chord inside the free space, so the tracker skips the
// collision test of the accepted point (SphereTracker::chords_stay_free()): every
// accepted point and every chord to it stays outside every model, here among circles
// and eta = 8 super-ellipses close to the curve, on both sides.
// With the chord rule (TrackerOptions::chord_reach) instead of the sphere rule too.
TEST(TrackerAdaptive, AcceptedChordsStayOutsideEveryModel) {
  ObstacleStore<double> store(3, 3);
  ObstacleField<double> f = store.field(8);
  f.set_rational_super_ellipses(true);
  f.add_circle(0.3, 0.22, 0.07, 2e-3);
  f.add_circle(0.55, 0.62, 0.06, -2e-3);
  f.add_circle(0.82, 0.75, 0.05, 2e-3);
  f.add_super_ellipse(0.15, 0.3, 0.12, 0.04, 0.4, -1e-3);
  f.add_super_ellipse(0.45, 0.35, 0.1, 0.05, -0.7, 2e-3);
  f.add_super_ellipse(0.7, 0.9, 0.15, 0.03, 0.2, -1e-3);
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  for (const double r_max : {0.05, 0.2})
    for (const double reach : {0.0, 1.4, 1.9}) {
      TrackerOptions<double> o;
      o.step_control = StepControl::adaptive;
      o.r_max = r_max;
      o.clearance_fraction = 0.9;
      o.chord_reach = reach;
      o.max_turn_deg = 15;
      SphereTracker<double> t(sys, o);
      Point3<double> last = t.state().point;
      StepRecord<double> rec;
      TrackStatus s = TrackStatus::tracking;
      int accepted = 0;
      while (s == TrackStatus::tracking) {
        s = t.step(&rec);
        if (!rec.accepted) continue;
        const Point3<double> x = t.state().point;
        for (int k = 1; k <= 16; ++k) {
          const double u = k / 16.0;
          EXPECT_FALSE(
              f.first_containing(last.x + u * (x.x - last.x), last.y + u * (x.y - last.y)).inside)
              << "r_max " << r_max << " reach " << reach << " step " << rec.step;
        }
        last = x;
        ++accepted;
      }
      EXPECT_EQ(s, TrackStatus::success) << "r_max " << r_max << " reach " << reach;
      EXPECT_GT(accepted, 10);
    }
}

// Along a wall the chord rule takes chords longer than the sphere rule allows (up to
// clearance_fraction (c1 + c2) instead of clearance_fraction c1), so fewer steps; a
// sphere reaching further than that (chord_reach 3) has its points refused.
TEST(TrackerAdaptive, ChordRuleReachesPastTheSphereAlongAWall) {
  ObstacleStore<double> store(0, 1);
  ObstacleField<double> f = store.field(8);
  f.set_rational_super_ellipses(true);
  // A long thin wall just below the diagonal, parallel to it.
  f.add_super_ellipse(0.52, 0.45, 0.45, 0.02, std::atan2(1.0, 1.0), 1e-3);
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  const double reaches[3] = {0.0, 1.4, 3.0};
  long steps[3] = {0, 0, 0};
  bool longer_than_sphere = false, refused_too_close = false;
  for (int rule = 0; rule < 3; ++rule) {
    TrackerOptions<double> o = adaptive_turn_limited(15);
    o.clearance_fraction = 0.9;
    o.chord_reach = reaches[rule];
    SphereTracker<double> t(sys, o);
    StepRecord<double> rec;
    TrackStatus s = TrackStatus::tracking;
    while (s == TrackStatus::tracking) {
      const Point3<double> from = t.state().point;
      const double c1 = f.clearance(from.x, from.y);
      s = t.step(&rec);
      if (rule == 0) continue;
      if (rule == 2 && rec.too_close) refused_too_close = true;
      if (!rec.accepted) continue;
      const Point3<double> x = t.state().point;
      const double chord = std::hypot(x.x - from.x, x.y - from.y);
      EXPECT_LT(chord, 0.9 * (c1 + f.clearance(x.x, x.y)) + 1e-12)
          << "reach " << reaches[rule] << " step " << rec.step;
      if (chord > 0.9 * c1 * 1.05) longer_than_sphere = true;
    }
    EXPECT_EQ(s, TrackStatus::success) << "reach " << reaches[rule];
    steps[rule] = t.state().steps;
  }
  EXPECT_TRUE(longer_than_sphere);
  EXPECT_TRUE(refused_too_close);
  EXPECT_LT(steps[1], steps[0]);
}

// Paper mode on the paper's bounds-free setting: A = (0, 0), B = (1, 1), bounds
// [-0.5, 1.5]^2 (normalised: scale 0.5), m1 = 1, m2 = 4, one circle.
PlanResult plan_one_circle(Vec2d centre, double radius, double repulsion, double r0,
                           bool variable_radius) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{-0.5, -0.5}, {1.5, 1.5}};
  p.obstacles = {Obstacle::circle(centre, radius, repulsion)};
  PlannerParameters k = PlannerParameters::paper_mode();
  k.m1 = 1;
  k.m2 = 4;
  k.r0 = r0;
  k.variable_radius = variable_radius;
  return plan(p, k);
}

// The signed angle the path sweeps around c (radians).
double winding(const std::vector<Vec2d>& path, Vec2d c) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2d u = path[i - 1] - c, v = path[i] - c;
    total += std::atan2(cross(u, v), dot(u, v));
  }
  return total;
}

// A repelling circle just below and right of the start: the curve through A is an
// isolated closed curve around it (Section VI), and the tracker comes back to A.
TEST(TrackerEndings, ClosedCurve) {
  const Vec2d centre{0.25, -0.05};
  const PlanResult r = plan_one_circle(centre, 0.07, -0.1, 0.1, false);
  EXPECT_FALSE(r.success());
  ASSERT_EQ(r.reason, PlanReason::closed_curve) << to_string(r.reason) << ": " << r.detail;
  ASSERT_GE(r.path.size(), 4u);
  // Back within one sphere radius (0.1 normalised, 0.2 world) of A, and the loop closed
  // by that last chord goes round the circle once.
  EXPECT_LT(std::hypot(r.path.back().x, r.path.back().y), 0.2);
  std::vector<Vec2d> loop = r.path;
  loop.push_back(loop.front());
  EXPECT_NEAR(std::fabs(winding(loop, centre)), 2 * 3.14159265358979323846, 1e-9);
}

// Large steps (r0 = 0.1 normalised) across a circle on the diagonal: a corrected point
// lands inside the model, which the tracker reports instead of accepting.
TEST(TrackerEndings, CollisionOfAnAcceptedPoint) {
  const Vec2d centre{0.45, 0.5};
  const PlanResult r = plan_one_circle(centre, 0.1, 1e-4, 0.1, true);
  EXPECT_FALSE(r.success());
  ASSERT_EQ(r.reason, PlanReason::collision) << to_string(r.reason) << ": " << r.detail;
  EXPECT_EQ(r.detail.find("exact check"), std::string::npos) << r.detail;  // the tracker's
  // The last point is inside the true circle (the model is the circle: robot radius 0).
  const Obstacle circle = Obstacle::circle(centre, 0.1);
  EXPECT_EQ(independent::segment_margin(r.path.back(), r.path.back(), circle, 0).verdict,
            independent::Verdict::collides);
}

// A sphere of r0 = 0.3 around A reaches past a circle next to it: Newton fails from the
// predictor and from both rotated predictors (eqs. 29-36).
TEST(TrackerEndings, CorrectorFailed) {
  const PlanResult r = plan_one_circle({0.1, 0.1}, 0.08, 0.01, 0.3, true);
  EXPECT_FALSE(r.success());
  ASSERT_EQ(r.reason, PlanReason::corrector_failed) << to_string(r.reason) << ": " << r.detail;
  EXPECT_EQ(r.stats.steps, 1);
  EXPECT_EQ(r.stats.rotations, 2);
}

TEST(TrackerEndings, GoalInsideTheModelOnly) {
  // The goal is free of the true rectangle but inside its containing super-ellipse.
  Problem p;
  p.start = {1, 1};
  p.goal = {0.202, 0.5};
  p.obstacles = {Obstacle::rectangle({0.1, 0.5}, {0.2, 0.2})};
  EXPECT_EQ(independent::segment_margin(p.goal, p.goal, p.obstacles[0], 0).verdict,
            independent::Verdict::clear);
  const PlanResult r = plan(p, PlannerParameters::paper_mode());
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::goal_inside_model) << to_string(r.reason) << ": " << r.detail;
}

// The tangent is the cross product of H's gradients: at a start on a circle's boundary
// W is infinite, the tangent is not finite, and the trace ends before its first step.
TEST(TrackerEndings, SingularPointWhereTheTangentIsNotFinite) {
  ObstacleStore<double> store(1, 0);
  ObstacleField<double> f = store.field();
  f.add_circle(0.5, 0, 0.5, 1e-3);  // through A = (0, 0): C(A) = 0.25 - 0.25 = 0 exactly
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  SphereTracker<double> t(sys, TrackerOptions<double>{});
  EXPECT_EQ(t.state().status, TrackStatus::singular_point);
  StepRecord<double> rec;
  EXPECT_EQ(t.step(&rec), TrackStatus::singular_point);
  EXPECT_EQ(rec.step, 0);
  EXPECT_EQ(reason_for(TrackStatus::singular_point), PlanReason::singular_point);
}

// A rank-deficient Jacobian: without obstacles and with equal slopes the two rows of
// dH are equal (f1 = f2), so their cross product, the tangent, is exactly zero. (The
// planner refuses m1 == m2; the tracker reports the rank drop.)
TEST(TrackerEndings, SingularPointWhereTheJacobianLosesRank) {
  ObstacleStore<double> store(0, 0);
  ObstacleField<double> f = store.field();
  const HomotopySystem<double> sys(f, {0, 0}, {1, 2}, 3, 3);
  const HomotopyValue<double> v = sys.evaluate(sys.start_point());
  const Point3<double> t = EulerPredictor<double>::tangent(v, sys.sg());
  EXPECT_EQ(norm(t), 0.0);
  SphereTracker<double> tracker(sys, TrackerOptions<double>{});
  EXPECT_EQ(tracker.step(), TrackStatus::singular_point);
}

// Adaptive steps keep the sphere within half the clearance: at a start 0.01 from a
// circle that bound is 0.005, below an r_min of 0.01.
TEST(TrackerEndings, StepSizeTooSmall) {
  ObstacleStore<double> store(1, 0);
  ObstacleField<double> f = store.field();
  f.add_circle(0.06, 0, 0.05, 1e-3);
  const HomotopySystem<double> sys(f, {0, 0}, {1, 1}, 4, 1);
  TrackerOptions<double> o;
  o.step_control = StepControl::adaptive;
  o.r_min = 0.01;
  SphereTracker<double> t(sys, o);
  StepRecord<double> rec;
  EXPECT_EQ(t.step(&rec), TrackStatus::step_size_too_small);
  EXPECT_LT(rec.radius, 0.01);
  EXPECT_EQ(reason_for(TrackStatus::step_size_too_small), PlanReason::step_size_too_small);
  // With r_min below the bound the same start is tracked.
  o.r_min = 1e-4;
  SphereTracker<double> small(sys, o);
  EXPECT_EQ(small.step(), TrackStatus::tracking);
}

// The rejection branch of plan(): the tracker reaches the goal, the exact check of the
// traced path fails, and the plan is no success. With rectangle_model = paper the model
// of eq. 6 (alpha = w/2 + r, beta = h/2 + r, eta = 2) lies inside the rectangle's corners,
// and the curve traced round it cuts one.
TEST(TrackerEndings, ExactCheckRejectsAPathThroughAClippedCorner) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.obstacles = {Obstacle::rectangle({0.5, 0.5}, {0.2, 0.3}, 30, 0.3)};
  PlannerParameters k = PlannerParameters::paper_mode();
  k.rectangle_model = RectangleModel::inscribed;
  const PlanResult r = plan(p, k);
  EXPECT_FALSE(r.success());
  ASSERT_EQ(r.reason, PlanReason::collision) << to_string(r.reason) << ": " << r.detail;
  EXPECT_NE(r.detail.find("failed the exact check"), std::string::npos) << r.detail;
  // The tracker reached the goal: the path ends exactly there, at lambda = 1.
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.back().x, 1.0);
  EXPECT_EQ(r.path.back().y, 1.0);
  EXPECT_EQ(r.lambda.back(), 1.0);
  EXPECT_LT(r.min_clearance, 0);
  // The independent verifier agrees: the traced path collides.
  const independent::PathVerdict v = independent::verify_path(p, r.path);
  EXPECT_EQ(v.obstacles, independent::Verdict::collides) << v.message;
  EXPECT_NEAR(static_cast<double>(v.min_margin), r.min_clearance, 1e-12);
  // With the containing model the same map is planned and the path is valid.
  k.rectangle_model = RectangleModel::contain;
  const PlanResult contained = plan(p, k);
  ASSERT_TRUE(contained.success()) << to_string(contained.reason) << ": " << contained.detail;
  EXPECT_TRUE(independent::independently_valid(p, contained.path));
}

TEST(TrackerEndings, ReasonNamesAreDistinct) {
  const PlanReason all[] = {PlanReason::goal_reached,        PlanReason::corrector_failed,
                            PlanReason::max_steps,           PlanReason::left_workspace,
                            PlanReason::closed_curve,        PlanReason::collision,
                            PlanReason::singular_point,      PlanReason::time_limit,
                            PlanReason::start_inside_model,  PlanReason::goal_inside_model,
                            PlanReason::step_size_too_small, PlanReason::no_path_exists};
  for (PlanReason a : all)
    for (PlanReason b : all)
      if (a != b) {
        EXPECT_STRNE(to_string(a), to_string(b));
      }
}

}  // namespace
}  // namespace homotopath
