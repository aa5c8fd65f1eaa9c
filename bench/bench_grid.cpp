// Occupancy grids: the modelling of a generated office floor (validation, blocked
// cells, rectangles, world obstacles) at 1000 x 1000 and 4000 x 4000 cells, with the
// memory it takes (measured in a child process), and the exact check of a path across
// the floor.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "../src/grid/office_floor.hpp"
#include "homotopath/occupancy_grid.hpp"

namespace homotopath {
namespace {

const OccupancyGrid& floor_of_side(int side) {
  static std::map<int, OccupancyGrid> floors;
  auto it = floors.find(side);
  if (it == floors.end()) {
    detail::OfficeFloorOptions o;
    o.width = o.height = side;
    o.speckles = side / 4;
    it = floors.emplace(side, detail::office_floor(o)).first;
  }
  return it->second;
}

// A line "Key:   N kB" of /proc/self/status, in MB; -1 when it cannot be read.
double status_mb(const char* key) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  double mb = -1;
  const std::size_t n = std::strlen(key);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, key, n) == 0 && line[n] == ':') mb = std::atof(line + n + 1) / 1024.0;
  std::fclose(f);
  return mb;
}

// The peak memory (MB) that generating the floor and modelling it add to a process: a
// child resets its peak resident set (/proc/self/clear_refs, "5"), does both, and
// reports its peak (VmHWM) above the resident set it started with (VmRSS); -1 when the
// kernel does not offer that. (glibc and Linux.)
double model_peak_mb(int side, const GridOptions& options) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    // Freed memory the parent left in malloc's heap would be reused without raising the
    // resident set: give it back, and have large blocks mapped afresh.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    malloc_trim(0);
    double mb = -1;
    if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
      const bool reset = std::fputs("5", f) >= 0;
      if (std::fclose(f) == 0 && reset) {
        const double start = status_mb("VmRSS");
        detail::OfficeFloorOptions o;
        o.width = o.height = side;
        o.speckles = side / 4;
        const OccupancyGrid grid = detail::office_floor(o);
        const GridModel model = model_grid(grid, options);
        const std::vector<Obstacle> obstacles = grid_obstacles(model);
        benchmark::DoNotOptimize(obstacles.data());
        const double peak = status_mb("VmHWM");
        if (start >= 0 && peak >= 0) mb = peak - start;
      }
    }
    const ssize_t written = write(fds[1], &mb, sizeof mb);
    _exit(written == sizeof mb ? 0 : 1);
  }
  close(fds[1]);
  double mb = -1;
  if (read(fds[0], &mb, sizeof mb) != sizeof mb) mb = -1;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? mb : -1;
}

// Arguments: side (cells), min_obstacle_cells.
void BM_GridModel(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  GridOptions options;
  options.min_obstacle_cells = static_cast<std::size_t>(state.range(1));
  const OccupancyGrid& grid = floor_of_side(side);
  GridModel model;
  std::size_t obstacles = 0;
  for (auto _ : state) {
    model = model_grid(grid, options);
    const std::vector<Obstacle> world = grid_obstacles(model);
    benchmark::DoNotOptimize(world.data());
    obstacles = world.size();
  }
  state.counters["blocked_cells"] = static_cast<double>(model.blocked_cells);
  state.counters["rectangles"] = static_cast<double>(model.rectangles.size());
  state.counters["cells_per_rectangle"] =
      static_cast<double>(model.blocked_cells) / static_cast<double>(model.rectangles.size());
  state.counters["removed_blobs"] = static_cast<double>(model.removed_blobs);
  state.counters["obstacles"] = static_cast<double>(obstacles);
  state.counters["peak_mb"] = model_peak_mb(side, options);
}
BENCHMARK(BM_GridModel)
    ->ArgNames({"side", "min_cells"})
    ->Args({1000, 0})
    ->Args({1000, 10})
    ->Args({4000, 0})
    ->Args({4000, 10})
    ->Unit(benchmark::kMillisecond);

// The exact check of a polyline that crosses the floor from corner to corner in 50
// segments (through walls: the check goes on to the end for min_clearance).
void BM_GridCheck(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const GridModel model = model_grid(floor_of_side(side));
  std::vector<Vec2d> path;
  for (int k = 0; k <= 50; ++k) {
    const double t = k / 50.0;
    path.push_back(
        model.to_world({10 + t * (side - 20), 10 + t * (side - 20) * (k % 2 ? 0.9 : 1)}));
  }
  GridPathCheck check;
  for (auto _ : state) {
    check = check_path_on_grid(model, path, 0.2);
    benchmark::DoNotOptimize(check.message.data());
  }
  state.counters["segments"] = static_cast<double>(path.size() - 1);
}
BENCHMARK(BM_GridCheck)->Arg(1000)->Arg(4000)->Unit(benchmark::kMicrosecond);

// A plan across the 1000 x 1000 floor, rotated, from near one corner to near the other
// (auto mode; modelling, plan and grid check included).
void BM_GridPlan(benchmark::State& state) {
  OccupancyGrid grid = floor_of_side(1000);
  grid.yaw = 0.3;
  GridOptions options;
  options.min_obstacle_cells = 10;
  const GridModel model = model_grid(grid, options);
  const Vec2d start = model.to_world(detail::free_cell_near(model, {50, 50}, 0.3));
  const Vec2d goal = model.to_world(detail::free_cell_near(model, {950, 930}, 0.3));
  PlanOptions plan_options;
  plan_options.time_limit_s = 10;
  GridPlan p;
  for (auto _ : state) {
    p = plan(grid, options, start, goal, 0.2, {}, plan_options);
    benchmark::DoNotOptimize(p.result.path.data());
  }
  state.counters["success"] = p.result.success() && p.grid_check.ok ? 1 : 0;
  state.counters["rectangles"] = static_cast<double>(p.rectangles);
  state.counters["legs"] = static_cast<double>(p.result.legs);
  state.counters["length_m"] = p.result.length;
}
BENCHMARK(BM_GridPlan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace homotopath
