// trace(): the tracking loop of the planners and the firmware. It takes the tracker's
// steps as they are, asks the stop condition at the stride it is given, and ends where
// the stop condition or the per-step callback says; paper_tracker_options() and
// point_segment_distance(), shared by the planners and the checks.
#include <gtest/gtest.h>

#include <vector>

#include "homotopath/obstacle_store.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/trace.hpp"

namespace homotopath {
namespace {

// The worked example's three circles between A = (0, 0) and B = (1, 1) (Section VII-A).
template <class T>
struct ThreeCircles {
  ThreeCircles() = default;
  ThreeCircles(const ThreeCircles&) = delete;
  ThreeCircles& operator=(const ThreeCircles&) = delete;
  static ObstacleField<T> with_circles(ObstacleStore<T>& store) {
    ObstacleField<T> f = store.field();
    f.add_circle(T(0.2), T(0.2), T(0.1), T(1e-3));
    f.add_circle(T(0.5), T(0.5), T(0.1), T(-1e-3));
    f.add_circle(T(0.8), T(0.8), T(0.1), T(1e-3));
    return f;
  }
  static TrackerOptions<T> options() {
    TrackerOptions<T> o;
    if (sizeof(T) == sizeof(float)) o.tolerance = T(1e-5);  // binary32's floor
    return o;
  }
  ObstacleStore<T> store{3, 0};
  ObstacleField<T> field = with_circles(store);
  HomotopySystem<T> sys{field, {T(0), T(0)}, {T(1), T(1)}, T(4), T(1)};
  Workspace<T> box{T(0), T(0), T(1), T(1)};
};

// The points a plain loop over step() accepts, and how it ends.
template <class T>
std::vector<Point3<T>> stepped(SphereTracker<T>& tracker, TrackStatus& status) {
  std::vector<Point3<T>> points{tracker.state().point};
  StepRecord<T> rec;
  do {
    status = tracker.step(&rec);
    if (rec.accepted) points.push_back(tracker.state().point);
  } while (status == TrackStatus::tracking);
  return points;
}

template <class T>
void expect_same_as_stepping() {
  const ThreeCircles<T> m;
  SphereTracker<T> reference(m.sys, m.options(), m.box);
  TrackStatus reference_status{};
  const std::vector<Point3<T>> expected = stepped(reference, reference_status);
  ASSERT_EQ(reference_status, TrackStatus::success);

  SphereTracker<T> tracker(m.sys, m.options(), m.box);
  std::vector<Point3<T>> points{tracker.state().point};
  long calls = 0;
  const TrackStatus status = trace(
      tracker, 1, [] { return false; },
      [&](const StepRecord<T>& rec, TrackStatus after) {
        ++calls;
        EXPECT_EQ(rec.step, tracker.state().steps);
        if (rec.accepted) points.push_back(tracker.state().point);
        return after;
      });
  EXPECT_EQ(status, reference_status);
  EXPECT_EQ(calls, reference.state().steps);
  EXPECT_EQ(tracker.state().steps, reference.state().steps);
  EXPECT_EQ(tracker.state().newton_iterations, reference.state().newton_iterations);
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) {  // bit for bit
    EXPECT_EQ(points[i].x, expected[i].x) << i;
    EXPECT_EQ(points[i].y, expected[i].y) << i;
    EXPECT_EQ(points[i].lambda, expected[i].lambda) << i;
  }
}

TEST(Trace, TakesTheTrackersStepsAsAPlainLoopDoes) {
  expect_same_as_stepping<double>();
  expect_same_as_stepping<float>();  // the firmware's scalar
}

TEST(Trace, AsksTheStopConditionEveryStrideSteps) {
  const ThreeCircles<double> m;
  SphereTracker<double> tracker(m.sys, m.options(), m.box);
  std::vector<long> asked_at;
  const TrackStatus status = trace(
      tracker, 8,
      [&] {
        asked_at.push_back(tracker.state().steps);
        return false;
      },
      [](const StepRecord<double>&, TrackStatus after) { return after; });
  ASSERT_EQ(status, TrackStatus::success);
  const long steps = tracker.state().steps;
  ASSERT_GT(steps, 16);
  // Before steps 0, 8, 16, ... while the trace runs: the last step taken is steps - 1.
  ASSERT_EQ(static_cast<long>(asked_at.size()), (steps - 1) / 8 + 1);
  for (std::size_t i = 0; i < asked_at.size(); ++i)
    EXPECT_EQ(asked_at[i], static_cast<long>(8 * i));
}

TEST(Trace, StopsWithTimeLimitWhenTheStopConditionSaysSo) {
  const ThreeCircles<double> m;
  SphereTracker<double> tracker(m.sys, m.options(), m.box);
  long after_stop = 0;
  const TrackStatus status = trace(
      tracker, 1, [&] { return tracker.state().steps == 5; },
      [&](const StepRecord<double>&, TrackStatus after) {
        if (tracker.state().steps > 5) ++after_stop;
        return after;
      });
  EXPECT_EQ(status, TrackStatus::time_limit);
  EXPECT_EQ(tracker.state().status, TrackStatus::time_limit);
  EXPECT_EQ(tracker.state().steps, 5);
  EXPECT_EQ(after_stop, 0);
}

TEST(Trace, EndsWithTheStatusTheCallbackReturns) {
  const ThreeCircles<double> m;
  SphereTracker<double> tracker(m.sys, m.options(), m.box);
  const TrackStatus status = trace(
      tracker, 1, [] { return false; },
      [](const StepRecord<double>& rec, TrackStatus after) {
        return rec.step == 3 ? TrackStatus::collision : after;
      });
  EXPECT_EQ(status, TrackStatus::collision);
  EXPECT_EQ(tracker.state().steps, 3);
  // The tracker is left as it was: the caller's check ended the trace, not the tracker.
  EXPECT_EQ(tracker.state().status, TrackStatus::tracking);
}

TEST(Trace, EndsWithTheTrackersStepBudget) {
  const ThreeCircles<double> m;
  TrackerOptions<double> o = m.options();
  o.max_steps = 4;
  SphereTracker<double> tracker(m.sys, o, m.box);
  long calls = 0;
  const TrackStatus status = trace(
      tracker, 1, [] { return false; },
      [&](const StepRecord<double>&, TrackStatus after) {
        ++calls;
        return after;
      });
  EXPECT_EQ(status, TrackStatus::max_steps);
  EXPECT_EQ(calls, 4);  // no call for the budget's end, which takes no step
}

TEST(PaperTrackerOptions, TakesEveryPaperParameter) {
  PlannerParameters k = PlannerParameters::paper_mode();
  k.r0 = 0.02;
  k.delta = 3;
  k.variable_radius = false;
  k.tolerance = 1e-7;
  k.max_newton = 12;
  k.rotation_deg = 30;
  k.reversal_angle_deg = 50;
  k.max_steps = 777;
  const TrackerOptions<double> o = paper_tracker_options(k);
  EXPECT_EQ(o.r0, 0.02);
  EXPECT_EQ(o.delta, 3);
  EXPECT_FALSE(o.variable_radius);
  EXPECT_EQ(o.tolerance, 1e-7);
  EXPECT_EQ(o.max_newton, 12);
  EXPECT_EQ(o.rotation_deg, 30);
  EXPECT_EQ(o.reversal_angle_deg, 50);
  EXPECT_EQ(o.max_steps, 777);
  EXPECT_EQ(o.step_control, StepControl::paper);  // the paper's eq. 37 and eq. 38
}

TEST(PointSegmentDistance, ToTheNearestPointOfTheSegment) {
  EXPECT_EQ(point_segment_distance({1, 2}, {0, 0}, {2, 0}), 2);    // above its middle
  EXPECT_EQ(point_segment_distance({5, 4}, {0, 0}, {2, 0}), 5);    // past b: to b
  EXPECT_EQ(point_segment_distance({-3, -4}, {0, 0}, {2, 0}), 5);  // before a: to a
  EXPECT_EQ(point_segment_distance({3, 4}, {0, 0}, {0, 0}), 5);    // a == b
  EXPECT_EQ(point_segment_distance({1, 0}, {0, 0}, {2, 0}), 0);    // on it
}

}  // namespace
}  // namespace homotopath
