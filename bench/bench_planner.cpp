// Whole-plan benchmarks: homotopath::plan() including the exact path check, on the
// worked example (Section VII-A), on every maps/*.json found at run time, on random
// circles 10, 20, ..., 200 with fixed and variable radius (Fig. 24a), auto mode on a
// 200-circle suite map planned on the calling thread and on a new thread, and auto mode
// on the OMPL comparison's maps, back to back and in rotation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench_common.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/suites.hpp"

#if HOMOTOPATH_BENCH_MAPS
#include <exception>
#include <iostream>

#include "homotopath/io/map_file.hpp"
#endif

namespace hp = homotopath;

namespace {

// Plans once per iteration and reports what the last plan did, so that the table
// shows whether a time belongs to a success or to an early failure.
void run_plans(benchmark::State& state, const hp::Problem& problem,
               const hp::PlannerParameters& parameters) {
  hp::PlanResult r;
  for (auto _ : state) {
    r = hp::plan(problem, parameters);
    benchmark::DoNotOptimize(r.path.data());
    benchmark::ClobberMemory();
  }
  state.counters["success"] = r.success() ? 1 : 0;
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["newton"] = static_cast<double>(r.stats.newton_iterations);
  state.counters["rotations"] = static_cast<double>(r.stats.rotations);
  state.counters["obstacles"] = static_cast<double>(problem.obstacles.size());
  if (!r.success()) state.SetLabel(hp::to_string(r.reason));
}

void BM_WorkedExample(benchmark::State& state) {
  const hp::Problem p = hp::bench::worked_example_problem();
  run_plans(state, p, hp::bench::worked_example_parameters());
}
BENCHMARK(BM_WorkedExample)->Unit(benchmark::kMicrosecond);

// Fig. 24a: plan time against the number of random circles; the same map for both
// radius modes. Arguments: circle count, variable radius (0 = fixed r0, 1 = eq. 37).
void BM_RandomCircles(benchmark::State& state) {
  const hp::Problem p = hp::bench::random_problem(static_cast<int>(state.range(0)));
  run_plans(state, p, hp::bench::paper_parameters(state.range(1) != 0));
}
BENCHMARK(BM_RandomCircles)
    ->ArgNames({"n", "variable"})
    ->ArgsProduct({benchmark::CreateDenseRange(10, 200, 10), {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Auto mode on a crowded suite map (paper-random-099: 200 circles), each plan on the
// calling thread (the baseline) or on a thread of its own, as harnesses and executors
// that start a thread per query do (OMPL's benchmark does): the route search's arrays
// come from a process-wide pool, so a new thread should cost little more.
void BM_AutoCrowded(benchmark::State& state) {
  const hp::Problem p = hp::suite_map("paper-random", 99).problem;
  const bool fresh_thread = state.range(0) != 0;
  hp::PlanResult r;
  for (auto _ : state) {
    if (fresh_thread) {
      std::thread worker([&] { r = hp::plan(p); });
      worker.join();
    } else {
      r = hp::plan(p);
    }
    benchmark::DoNotOptimize(r.path.data());
    benchmark::ClobberMemory();
  }
  state.counters["success"] = r.success() ? 1 : 0;
  state.counters["legs"] = static_cast<double>(r.legs);
}
BENCHMARK(BM_AutoCrowded)->ArgName("fresh_thread")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Auto mode on the maps of the OMPL comparison (docs/ompl-comparison.md), each map's plan
// timed back to back (rotated:0) or after untimed plans of the other maps (rotated:1):
// a deterministic plan repeated runs on predictors that have learnt it, a single query
// (OMPL's harness, a robot that replans now and then) on ones that have not; the ratio
// of the two is the cost of that. prepared:1 plans through a PreparedWorld, as the OMPL
// adapter does.
struct NamedProblem {
  std::string name;
  hp::Problem problem;
};

void register_comparison_benchmarks(const std::vector<NamedProblem>& maps) {
  auto worlds = std::make_shared<std::vector<hp::PreparedWorld>>();
  for (const NamedProblem& m : maps) worlds->emplace_back(m.problem);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const std::string name = "BM_ComparisonMap/" + maps[i].name;
    benchmark::RegisterBenchmark(
        name.c_str(),
        [maps, worlds, i](benchmark::State& state) {
          const bool rotated = state.range(0) != 0, prepared = state.range(1) != 0;
          const auto plan_map = [&](std::size_t k) {
            const hp::Problem& p = maps[k].problem;
            return prepared ? (*worlds)[k].plan(p.start, p.goal) : hp::plan(p);
          };
          hp::PlanResult r;
          for (auto _ : state) {
            if (rotated) {
              state.PauseTiming();
              for (std::size_t k = 0; k < maps.size(); ++k)
                if (k != i) benchmark::DoNotOptimize(plan_map(k).path.data());
              state.ResumeTiming();
            }
            r = plan_map(i);
            benchmark::DoNotOptimize(r.path.data());
            benchmark::ClobberMemory();
          }
          state.counters["success"] = r.success() ? 1 : 0;
          state.counters["steps"] = static_cast<double>(r.stats.steps);
        })
        ->ArgNames({"rotated", "prepared"})
        ->ArgsProduct({{0, 1}, {0, 1}})
        ->Unit(benchmark::kMicrosecond);
  }
}

std::vector<NamedProblem> comparison_suite_maps() {
  std::vector<NamedProblem> maps;
  for (const auto& [suite, index] :
       std::vector<std::pair<std::string, std::size_t>>{{"rooms", 2},
                                                        {"corridors", 10},
                                                        {"paper-random", 99},
                                                        {"dense-overlap", 0},
                                                        {"mixed", 29}}) {
    char name[64];
    std::snprintf(name, sizeof name, "%s-%03zu", suite.c_str(), index);
    maps.push_back({name, hp::suite_map(suite, index).problem});
  }
  return maps;
}

#if HOMOTOPATH_BENCH_MAPS
// One benchmark per maps/*.json, with the parameters the file sets; the comparison's
// maps among them join the suite samples in BM_ComparisonMap.
void register_map_benchmarks(std::vector<NamedProblem>& comparison) {
  static const char* const kComparisonFiles[] = {"paper-indoor-1", "paper-indoor-2",
                                                 "random-circles-200", "indoor-room", "corridor"};
  const char* env = std::getenv("HOMOTOPATH_MAPS_DIR");
  const std::filesystem::path dir = env && *env ? env : HOMOTOPATH_MAPS_DIR;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& f : files) {
    try {
      const hp::io::MapFile map = hp::io::read_map_file(f.string());
      const std::string name = "BM_Map/" + f.stem().string();
      for (const char* c : kComparisonFiles)
        if (f.stem() == c) comparison.push_back({f.stem().string(), map.problem});
      benchmark::RegisterBenchmark(name.c_str(), [map](benchmark::State& state) {
        run_plans(state, map.problem, map.parameters);
      })->Unit(benchmark::kMicrosecond);
    } catch (const std::exception& e) {
      std::cerr << "homotopath_bench: skipping " << f.string() << ": " << e.what() << "\n";
    }
  }
}
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::vector<NamedProblem> comparison;
#if HOMOTOPATH_BENCH_MAPS
  register_map_benchmarks(comparison);
#endif
  for (NamedProblem& m : comparison_suite_maps()) comparison.push_back(std::move(m));
  register_comparison_benchmarks(comparison);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
