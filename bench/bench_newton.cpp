// Cost of one Newton-Raphson iteration against the number of obstacles (Fig. 34):
// the bare field W (eqs. 4, 5), H with its Jacobian (eq. 13) plus one 3x3 update of
// HS = (H1, H2, S) (eqs. 15, 25), and NewtonCorrector::correct with one update.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_common.hpp"
#include "homotopath/homotopy_system.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/sphere_tracker.hpp"

namespace hp = homotopath;

namespace {

// The circles of bench_common's random map in their own (unit-square) coordinates;
// the cost of W does not depend on where the circles are.
struct RandomField {
  explicit RandomField(int count)
      : problem(hp::bench::random_problem(count)),
        store(problem.obstacles.size(), 0),
        field(store.field()) {
    for (const hp::Obstacle& o : problem.obstacles)
      field.add_circle(o.center.x, o.center.y, o.radius, *o.repulsion);
  }
  hp::Problem problem;
  hp::ObstacleStore<double> store;
  hp::ObstacleField<double> field;
};

// A point in free space near the middle of the map, with lambda from eq. 30.
hp::Point3<double> free_point(const hp::HomotopySystem<double>& system) {
  const hp::ObstacleField<double>& f = system.field();
  double x = 0.5, y = 0.45;
  while (f.first_containing(x, y).inside) x += 0.003, y += 0.001;
  return {x, y, system.lambda_on_plane(x, y)};
}

void set_counters(benchmark::State& state, std::size_t obstacles) {
  state.counters["obstacles"] = static_cast<double>(obstacles);
  // Time per obstacle: should be flat if the cost is linear.
  state.counters["per_obstacle"] = benchmark::Counter(
      static_cast<double>(obstacles),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FieldEvaluate(benchmark::State& state) {
  const RandomField rf(static_cast<int>(state.range(0)));
  double x = 0.5, y = 0.45;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(y);
    const hp::FieldValue<double> v = rf.field.evaluate(x, y);
    benchmark::DoNotOptimize(v);
  }
  set_counters(state, rf.field.size());
}

// The same for rotated super-ellipses (eq. 6, eta = 2): rectangles of the indoor maps.
void BM_FieldEvaluateSuperEllipses(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  hp::ObstacleStore<double> store(0, n);
  hp::ObstacleField<double> field = store.field(2);
  hp::SplitMix64 rng(n);
  for (std::size_t i = 0; i < n; ++i)
    field.add_super_ellipse(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0.01, 0.1),
                            rng.uniform(0.005, 0.05), rng.uniform(0, 3.14159), 1.0);
  double x = 0.5, y = 0.45;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(y);
    const hp::FieldValue<double> v = field.evaluate(x, y);
    benchmark::DoNotOptimize(v);
  }
  set_counters(state, field.size());
}

// One Newton iteration as the corrector performs it: evaluate H and its Jacobian,
// then solve the 3x3 system by the inverse with columns (b x c, c x a, a x b) / det.
void BM_NewtonIteration(benchmark::State& state) {
  const RandomField rf(static_cast<int>(state.range(0)));
  const hp::HomotopySystem<double> system(rf.field, {0, 0}, {1, 1}, 1, 4);
  const hp::Point3<double> x0 = free_point(system);
  const hp::Point3<double> centre = x0 - hp::Point3<double>{0.005, 0.004, 0.003};
  const double radius = 0.01;
  hp::Point3<double> x = x0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    const hp::HomotopyValue<double> v = system.evaluate(x);
    const hp::Point3<double> s = x - centre;
    const double sphere = hp::dot(s, s) - radius * radius;
    const hp::Point3<double> c = s * 2.0;
    const hp::Point3<double> bc = hp::cross(v.dh2, c);
    const double det = hp::dot(v.dh1, bc);
    const hp::Point3<double> step =
        (bc * v.h1 + hp::cross(c, v.dh1) * v.h2 + hp::cross(v.dh1, v.dh2) * sphere) * (1.0 / det);
    hp::Point3<double> next = x - step;
    benchmark::DoNotOptimize(next);
  }
  set_counters(state, rf.field.size());
}

// NewtonCorrector::correct with tolerance 0 and max_iterations = 1: one update and
// two evaluations of H (before and after the update), as the library runs it.
void BM_CorrectOneIteration(benchmark::State& state) {
  const RandomField rf(static_cast<int>(state.range(0)));
  const hp::HomotopySystem<double> system(rf.field, {0, 0}, {1, 1}, 1, 4);
  const hp::Point3<double> x0 = free_point(system);
  const hp::Point3<double> centre = x0 - hp::Point3<double>{0.005, 0.004, 0.003};
  hp::NewtonCorrector<double> corrector;
  corrector.tolerance = 0;
  corrector.max_iterations = 1;
  hp::Point3<double> x = x0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    const hp::CorrectorResult<double> r = corrector.correct(system, centre, 0.01, x);
    benchmark::DoNotOptimize(r);
  }
  set_counters(state, rf.field.size());
}

BENCHMARK(BM_FieldEvaluate)->ArgName("n")->DenseRange(10, 200, 10);
BENCHMARK(BM_FieldEvaluateSuperEllipses)->ArgName("n")->Arg(10)->Arg(20)->Arg(50)->Arg(200);
BENCHMARK(BM_NewtonIteration)->ArgName("n")->DenseRange(10, 200, 10);
BENCHMARK(BM_CorrectOneIteration)->ArgName("n")->DenseRange(10, 200, 10);

}  // namespace
