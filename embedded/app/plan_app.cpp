// The firmware application: plans the worked example and the 200-circle map with
// the core's ObstacleField, HomotopySystem and SphereTracker into static buffers,
// and prints one block of lines per plan. The same source is built for the host
// and for the Cortex-M4F, so that the tests can compare the two outputs.
//
// Output: "key value..." lines. Lines starting with '#' are measurements that
// only the target can make (instructions, stack); the comparison skips them.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "decimal_format.hpp"
#include "homotopath/homotopy_system.hpp"
#include "homotopath/obstacle_field.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/sphere_tracker.hpp"
#include "homotopath/trace.hpp"
#include "map_spec.hpp"
#include "platform.hpp"
#include "random_circles_200_map.hpp"

#ifndef HOMOTOPATH_FW_SCALAR
#define HOMOTOPATH_FW_SCALAR double
#endif

namespace homotopath::fw {

namespace {

using Scalar = HOMOTOPATH_FW_SCALAR;

// Capacities fixed at compile time: nothing is allocated.
constexpr std::size_t kMaxCircles = 200;
constexpr std::size_t kMaxPathPoints = 4096;
static_assert(kRandomCircles200.circle_count <= kMaxCircles, "the map exceeds the capacity");

// The worked example of Section VII-A: A = (0, 0), B = (1, 1), m1 = 4, m2 = 1, the
// tracker's defaults (r0 = 0.01, Delta = 2, variable radius) and the map file's
// unit-square bounds as the workspace.
constexpr CircleSpec kWorkedCircles[] = {
    {0.2, 0.2, 0.1, +1e-3}, {0.5, 0.5, 0.1, -1e-3}, {0.8, 0.8, 0.1, +1e-3}};

constexpr MapSpec worked_example() {
  constexpr TrackerOptions<double> defaults{};
  MapSpec m{};
  m.name = "worked_example";
  m.start_x = 0;
  m.start_y = 0;
  m.goal_x = 1;
  m.goal_y = 1;
  m.x_min = 0;
  m.y_min = 0;
  m.x_max = 1;
  m.y_max = 1;
  m.m1 = 4;
  m.m2 = 1;
  m.r0 = defaults.r0;
  m.delta = defaults.delta;
  m.variable_radius = defaults.variable_radius;
  m.tolerance = defaults.tolerance;
  m.max_newton = defaults.max_newton;
  m.rotation_deg = defaults.rotation_deg;
  m.reversal_angle_deg = defaults.reversal_angle_deg;
  m.max_steps = defaults.max_steps;
  m.circles = kWorkedCircles;
  m.circle_count = sizeof kWorkedCircles / sizeof kWorkedCircles[0];
  return m;
}
constexpr MapSpec kWorkedExample = worked_example();

// The buffers, in .bss: 200 circles and 4096 path points.
StaticObstacleStore<Scalar, kMaxCircles, 0> g_store;
Vec2<Scalar> g_path[kMaxPathPoints];

// One output line, built in place.
class Line {
 public:
  Line& text(const char* s) {
    while (*s != '\0' && used_ + 1 < kSize) buffer_[used_++] = *s++;
    buffer_[used_] = '\0';
    return *this;
  }
  Line& number(double v) {
    char digits[64];
    format_g(v, std::numeric_limits<Scalar>::max_digits10, digits);
    return text(digits);
  }
  Line& integer(std::uint64_t v) {
    char digits[24];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    char reversed[24];
    for (int i = 0; i < n; ++i) reversed[i] = digits[n - 1 - i];
    reversed[n] = '\0';
    return text(reversed);
  }
  void emit() { write_line(buffer_); }

 private:
  static constexpr std::size_t kSize = 160;
  char buffer_[kSize] = {};
  std::size_t used_ = 0;
};

template <class T>
struct PlanSummary {
  const char* status = "";
  bool success = false;
  std::size_t points = 0;
  T length = 0;
  long steps = 0;
  long newton_iterations = 0;
};

// In binary32, ||HS|| cannot always get below 1e-6: where the field is steep, one
// rounding of x (6e-8 * 0.7) moves H2 by |grad H2| times that, and |grad H2| reaches 61
// on the 200-circle map (a floor of 2.5e-6; Newton then fails there). The float
// build asks for 1e-5, as the README's float example does.
constexpr double kFloatMinTolerance = 1e-5;

template <class T>
TrackerOptions<T> tracker_options(const MapSpec& map) {
  TrackerOptions<T> o;
  o.r0 = T(map.r0);
  o.delta = T(map.delta);
  o.variable_radius = map.variable_radius;
  const bool single = sizeof(T) == sizeof(float);
  o.tolerance =
      T(single && map.tolerance < kFloatMinTolerance ? kFloatMinTolerance : map.tolerance);
  o.max_newton = map.max_newton;
  o.rotation_deg = T(map.rotation_deg);
  o.reversal_angle_deg = T(map.reversal_angle_deg);
  o.max_steps = map.max_steps;
  return o;
}

// Plans `map` with the obstacles in `store` and the accepted points in `path`.
template <class T, std::size_t Circles>
PlanSummary<T> plan(const MapSpec& map, StaticObstacleStore<T, Circles, 0>& store, Vec2<T>* path,
                    std::size_t capacity) {
  PlanSummary<T> out;
  if (map.circle_count > Circles) {
    out.status = "too_many_obstacles";
    return out;
  }
  ObstacleField<T> field = store.field();
  for (std::size_t i = 0; i < map.circle_count; ++i) {
    const CircleSpec& c = map.circles[i];
    field.add_circle(T(c.cx), T(c.cy), T(c.radius), T(c.repulsion));
  }
  const Vec2<T> start{T(map.start_x), T(map.start_y)};
  const Vec2<T> goal{T(map.goal_x), T(map.goal_y)};
  if (field.first_containing(start.x, start.y).inside) {
    out.status = "start_inside_model";
    return out;
  }
  if (field.first_containing(goal.x, goal.y).inside) {
    out.status = "goal_inside_model";
    return out;
  }
  const HomotopySystem<T> system(field, start, goal, T(map.m1), T(map.m2));
  const Workspace<T> workspace{T(map.x_min), T(map.y_min), T(map.x_max), T(map.y_max)};
  SphereTracker<T> tracker(system, tracker_options<T>(map), workspace);

  std::size_t n = 0;
  path[n++] = {tracker.state().point.x, tracker.state().point.y};
  // The only stop condition is a full buffer (there is no time budget): asked before
  // every step, as a step may add a point.
  bool full = false;
  const TrackStatus status = trace(
      tracker, 1, [&] { return full = n == capacity; },
      [&](const StepRecord<T>& record, TrackStatus after) {
        if (record.accepted) path[n++] = {tracker.state().point.x, tracker.state().point.y};
        return after;
      });
  out.status = full ? "path_buffer_full" : to_string(status);
  out.success = status == TrackStatus::success;
  out.points = n;
  for (std::size_t i = 1; i < n; ++i) {
    const T dx = path[i].x - path[i - 1].x;
    const T dy = path[i].y - path[i - 1].y;
    out.length += std::sqrt(dx * dx + dy * dy);
  }
  out.steps = tracker.state().steps;
  out.newton_iterations = tracker.state().newton_iterations;
  return out;
}

// Plans one map, prints its block and returns whether it succeeded.
bool run(const MapSpec& map) {
  const std::size_t depth_before = stack_paint();
  const std::uint32_t t0 = clock_ticks();
  const PlanSummary<Scalar> s = plan(map, g_store, g_path, kMaxPathPoints);
  const std::uint32_t t1 = clock_ticks();
  const std::size_t depth = stack_used();

  Line().text("plan ").text(map.name).emit();
  Line().text("scalar ").text(sizeof(Scalar) == sizeof(float) ? "float" : "double").emit();
  Line().text("circles ").integer(map.circle_count).emit();
  Line().text("status ").text(s.status).emit();
  Line().text("points ").integer(s.points).emit();
  Line().text("length ").number(s.length).emit();
  if (s.points > 0) {
    const Vec2<Scalar>& last = g_path[s.points - 1];
    Line().text("last ").number(last.x).text(" ").number(last.y).emit();
  }
  Line().text("steps ").integer(static_cast<std::uint64_t>(s.steps)).emit();
  Line().text("newton_iterations ").integer(static_cast<std::uint64_t>(s.newton_iterations)).emit();
  for (std::size_t i = 0; i < s.points; ++i)
    Line().text("pt ").number(g_path[i].x).text(" ").number(g_path[i].y).emit();
  if (clock_ns_per_tick() != 0) {
    // Under QEMU -icount shift=0 one instruction takes 1 ns of virtual time.
    const std::uint64_t ns = std::uint64_t(t1 - t0) * clock_ns_per_tick();
    Line().text("# instructions ").integer(ns).emit();
    Line().text("# ms_at_168MHz ").number(double(ns) / 168e3).emit();
  }
  // The stack that planning itself takes, below the application's frames.
  if (depth > depth_before) Line().text("# plan_stack_bytes ").integer(depth - depth_before).emit();
  return s.success;
}

}  // namespace

int run_application() {
  const bool worked = run(kWorkedExample);
  const bool random = run(kRandomCircles200);
  Line().text("end ").text(worked && random ? "ok" : "failed").emit();
  return worked && random ? 0 : 1;
}

}  // namespace homotopath::fw
