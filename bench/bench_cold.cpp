// The first plan in a fresh process against the warm plans that follow it, per map.
//
//   homotopath_cold_bench [--processes N] [--warm K] [MAP.json | GRID.yaml ...]
//
// For each map (default: every maps/*.json and the first query of every grid in
// maps/grids/queries.json) it starts N fresh processes of itself. Each child reads the
// map, then times plan() once (cold) and K more times (warm), and prints both; the
// parent reports the medians over the processes and their ratio. The map is read before
// the first plan, so the cold figure is the plan alone, as `homotopath plan`'s time_ms.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "homotopath/io/grid_file.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/planner.hpp"

extern char** environ;

namespace {

namespace hp = homotopath;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A shipped grid query: "GRID.yaml@sx,sy,gx,gy,r".
struct GridQuery {
  std::string file;
  hp::Vec2d start{}, goal{};
  double robot_radius = 0;
};

bool parse_grid_query(const std::string& spec, GridQuery& q) {
  const auto at = spec.find('@');
  if (at == std::string::npos) return false;
  q.file = spec.substr(0, at);
  return std::sscanf(spec.c_str() + at + 1, "%lf,%lf,%lf,%lf,%lf", &q.start.x, &q.start.y,
                     &q.goal.x, &q.goal.y, &q.robot_radius) == 5;
}

// Child: one map, one cold plan, `warm` warm plans. Prints "cold warm_median success".
int run_child(const std::string& spec, int warm) {
  std::vector<double> warm_ms;
  bool success = true;
  GridQuery q;
  if (parse_grid_query(spec, q)) {
    const hp::io::GridFile file = hp::io::read_grid_file(q.file);
    const hp::GridModel model = hp::model_grid(file.grid, hp::GridOptions{});
    auto t0 = Clock::now();
    hp::GridPlan first = hp::plan(model, q.start, q.goal, q.robot_radius);
    const double cold = ms_since(t0);
    success = first.result.success();
    for (int i = 0; i < warm; ++i) {
      t0 = Clock::now();
      hp::GridPlan again = hp::plan(model, q.start, q.goal, q.robot_radius);
      warm_ms.push_back(ms_since(t0));
      success = success && again.result.success();
    }
    std::printf("%.6f %.6f %d\n", cold, median(warm_ms), success ? 1 : 0);
    return 0;
  }
  const hp::io::MapFile map = hp::io::read_map_file(spec);
  auto t0 = Clock::now();
  hp::PlanResult first = hp::plan(map.problem, map.parameters);
  const double cold = ms_since(t0);
  success = first.success();
  for (int i = 0; i < warm; ++i) {
    t0 = Clock::now();
    hp::PlanResult again = hp::plan(map.problem, map.parameters);
    warm_ms.push_back(ms_since(t0));
    success = success && again.success();
  }
  std::printf("%.6f %.6f %d\n", cold, median(warm_ms), success ? 1 : 0);
  return 0;
}

// Runs a child and reads its line of output.
bool spawn_child(const std::string& self, const std::string& spec, int warm, double& cold,
                 double& warm_median, int& success) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return false;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
  const std::string warm_text = std::to_string(warm);
  std::vector<char*> argv = {const_cast<char*>(self.c_str()),      const_cast<char*>("--child"),
                             const_cast<char*>(spec.c_str()),      const_cast<char*>("--warm"),
                             const_cast<char*>(warm_text.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fd[1]);
  if (rc != 0) {
    close(pipe_fd[0]);
    return false;
  }
  std::string out;
  char buf[256];
  ssize_t n = 0;
  while ((n = read(pipe_fd[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(n));
  close(pipe_fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  return std::sscanf(out.c_str(), "%lf %lf %d", &cold, &warm_median, &success) == 3;
}

// The first query of each grid in maps/grids/queries.json.
std::vector<std::string> shipped_grid_queries(const std::filesystem::path& grids) {
  std::vector<std::string> specs;
  std::ifstream in(grids / "queries.json");
  if (!in) return specs;
  const nlohmann::json queries = nlohmann::json::parse(in);
  const double radius = queries.at("robot_radius").get<double>();
  for (const auto& [name, list] : queries.at("maps").items()) {
    if (list.empty()) continue;
    const auto& q = list.front();
    char spec[1024];
    std::snprintf(spec, sizeof spec, "%s@%.17g,%.17g,%.17g,%.17g,%.17g",
                  (grids / name).string().c_str(), q.at("start")[0].get<double>(),
                  q.at("start")[1].get<double>(), q.at("goal")[0].get<double>(),
                  q.at("goal")[1].get<double>(), radius);
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace

int main(int argc, char** argv) {
  int processes = 15, warm = 20;
  std::vector<std::string> specs;
  std::string child;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--child" && i + 1 < argc) {
      child = argv[++i];
    } else if (a == "--warm" && i + 1 < argc) {
      warm = std::atoi(argv[++i]);
    } else if (a == "--processes" && i + 1 < argc) {
      processes = std::atoi(argv[++i]);
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: homotopath_cold_bench [--processes N] [--warm K] [MAP.json | "
          "GRID.yaml@sx,sy,gx,gy,r ...]\n");
      return 0;
    } else {
      specs.push_back(a);
    }
  }
  try {
    if (!child.empty()) return run_child(child, warm);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "homotopath_cold_bench: %s\n", e.what());
    return 2;
  }
  if (processes < 1 || warm < 1) {
    std::fprintf(stderr, "homotopath_cold_bench: --processes and --warm must be >= 1\n");
    return 2;
  }
  if (specs.empty()) {
    const std::filesystem::path maps = HOMOTOPATH_MAPS_DIR;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(maps))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    specs = files;
    for (const std::string& q : shipped_grid_queries(maps / "grids")) specs.push_back(q);
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::printf("%-28s %10s %10s %8s %s\n", "map", "cold ms", "warm ms", "ratio", "ok");
  int failures = 0;
  for (const std::string& spec : specs) {
    std::vector<double> cold, warm_medians;
    int all_ok = 1;
    for (int p = 0; p < processes; ++p) {
      double c = 0, w = 0;
      int ok = 0;
      if (!spawn_child(self, spec, warm, c, w, ok)) {
        std::fprintf(stderr, "homotopath_cold_bench: the child for %s failed\n", spec.c_str());
        ++failures;
        all_ok = 0;
        break;
      }
      cold.push_back(c);
      warm_medians.push_back(w);
      all_ok &= ok;
    }
    std::string name = std::filesystem::path(spec.substr(0, spec.find('@'))).filename().string();
    const double c = median(cold), w = median(warm_medians);
    std::printf("%-28s %10.4f %10.4f %8.2f %s\n", name.c_str(), c, w, w > 0 ? c / w : 0.0,
                all_ok ? "yes" : "NO");
  }
  return failures ? 1 : 0;
}
