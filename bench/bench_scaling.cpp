// How plan() scales with the number of obstacles, and whether it keeps its time budget.
//
// Maps: random circles at the density of maps/random-circles-200.json (radii in
// [0.002, 0.05] scaled by sqrt(200 / n), so the circles' total area stays about 0.5 of
// the unit square), and random rotated rectangles at a fixed density likewise (sides in
// [0.02, 0.1] x [0.005, 0.03] scaled by sqrt(200 / n), any angle, robot radius
// 0.001 sqrt(200 / n)). Start (0, 0), goal (1, 1), bounds the unit square.
//
// Each case runs in a child process (fork), so that its peak resident memory is its own:
// the table gives the median plan() time over --repeat plans, the path's length over the
// exact shortest path's (shortest_path(), in a child of its own), the child's peak RSS,
// that peak per obstacle and its excess over the peak of the same plans on an empty map
// (the process's own memory) per obstacle, and the growth exponents fitted to the times (log-log
// least squares over the circle sizes, and between consecutive sizes). --time-limits gives, for
// every case and budget, the wall time of plan() against the budget, the reason and the detail
// (which phase the budget ran out in).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "homotopath/generators.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"

namespace hp = homotopath;

namespace {

using Clock = std::chrono::steady_clock;

struct Case {
  std::string kind;  // "circles" or "rectangles"
  int count = 0;
};

double density_scale(int count) {
  return std::sqrt(200.0 / count);
}

hp::Problem circles_map(int count, std::uint64_t seed) {
  return hp::random_circles(hp::RandomCirclesOptions::at_density_of_200(count, seed));
}

hp::Problem rectangles_map(int count, std::uint64_t seed) {
  const double s = density_scale(count);
  hp::Problem p;
  p.name = "random-rectangles-" + std::to_string(count);
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = hp::Bounds{{0, 0}, {1, 1}};
  p.robot_radius = 0.001 * s;
  hp::SplitMix64 rng(seed);
  while (static_cast<int>(p.obstacles.size()) < count) {
    const hp::Vec2d c{rng.uniform(0, 1), rng.uniform(0, 1)};
    const hp::Vec2d size{rng.uniform(0.02, 0.1) * s, rng.uniform(0.005, 0.03) * s};
    const double angle = rng.uniform(0, 180);
    // Redrawn when its holding circle comes near the start or goal.
    const double reach = 0.5 * std::hypot(size.x, size.y) + p.robot_radius + 0.01 * s;
    if (std::hypot(c.x, c.y) < reach || std::hypot(c.x - 1, c.y - 1) < reach) continue;
    p.obstacles.push_back(hp::Obstacle::rectangle(c, size, angle));
  }
  return p;
}

hp::Problem make_map(const Case& c, std::uint64_t seed) {
  return c.kind == "circles" ? circles_map(c.count, seed) : rectangles_map(c.count, seed);
}

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One line from the child: its measurements, separated by tabs.
std::string run_in_child(const std::string& what, const std::function<std::string()>& work,
                         double& peak_mb) {
  int fds[2];
  if (pipe(fds) != 0) {
    std::perror("pipe");
    std::exit(1);
  }
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::string line = work();
    const ssize_t written = write(fds[1], line.data(), line.size());
    close(fds[1]);
    _exit(written == static_cast<ssize_t>(line.size()) ? 0 : 1);
  }
  close(fds[1]);
  std::string line;
  char buffer[4096];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;)
    line.append(buffer, static_cast<std::size_t>(got));
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::cerr << "bench_scaling: " << what << ": the child failed (status " << status << ")\n";
  return line;
}

std::string fixed(double v, int digits) {
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, '\t');) out.push_back(field);
  return out;
}

std::string phases_of(const hp::PlanResult& r) {
  std::string s;
  for (const hp::PhaseTime& p : r.stats.phases)
    s += (s.empty() ? "" : ", ") + p.phase + " " + fixed(p.ms, 1);
  return s;
}

// The slope of log(t) against log(n), least squares.
double fitted_exponent(const std::vector<double>& n, const std::vector<double>& t) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = static_cast<double>(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(n[i]), y = std::log(t[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

struct Arguments {
  std::vector<Case> cases;
  int repeat = 3;
  std::uint64_t seed = 1;
  bool time_limits = false;
  std::vector<double> limits{0.05, 0.5, 2};
  double plan_limit = 600;  ///< the scaling table's budget (large: the time it takes)
};

// The growth exponent between each two consecutive sizes.
void print_steps(const std::vector<double>& n, const std::vector<double>& values) {
  for (std::size_t i = 1; i < n.size(); ++i)
    std::cout << " " << n[i - 1] << "->" << n[i] << " "
              << fixed(std::log(values[i] / values[i - 1]) / std::log(n[i] / n[i - 1]), 2);
}

void scaling_table(const Arguments& a) {
  std::cout
      << "| map | obstacles | median plan() ms | reason | legs | length / shortest | peak RSS "
         "MB | bytes / obstacle | above an empty map's | phases (ms, last plan) |\n"
         "|---|---:|---:|---|---:|---:|---:|---:|---:|---|\n";
  std::vector<double> circle_n, circle_t, rect_n, rect_t, circle_mb, rect_mb;
  // The same plans on a map without obstacles: the process's own memory (code, the C++
  // runtime, the pools' first blocks), which no obstacle adds.
  double empty_mb = 0;
  run_in_child(
      "empty map",
      [&]() {
        hp::Problem p = make_map({"circles", 1}, a.seed);
        p.obstacles.clear();
        for (int i = 0; i < a.repeat; ++i) hp::plan(p, {});
        return std::string("done");
      },
      empty_mb);
  for (const Case& c : a.cases) {
    double peak_mb = 0;
    const std::string line = run_in_child(
        c.kind + " " + std::to_string(c.count),
        [&]() {
          const hp::Problem p = make_map(c, a.seed);
          hp::PlanOptions options;
          options.time_limit_s = a.plan_limit;
          std::vector<double> times;
          hp::PlanResult r;
          for (int i = 0; i < a.repeat; ++i) {
            const auto t = Clock::now();
            r = hp::plan(p, {}, options);
            times.push_back(ms_since(t));
          }
          return fixed(median(times), 3) + "\t" + hp::to_string(r.reason) + "\t" +
                 std::to_string(r.legs) + "\t" + phases_of(r) + "\t" +
                 (r.success() ? fixed(r.length, 12) : "-");
        },
        peak_mb);
    const std::vector<std::string> f = split_tabs(line);
    if (f.size() < 5) continue;
    const double ms = std::stod(f[0]);
    // The exact shortest path's length, in a child of its own (its graph is not the plan's
    // memory).
    std::string ratio = "-";
    if (f[4] != "-") {
      double unused_mb = 0;
      const std::string shortest = run_in_child(
          c.kind + " " + std::to_string(c.count) + " (shortest path)",
          [&]() { return fixed(hp::shortest_path(make_map(c, a.seed)).length, 12); }, unused_mb);
      if (!shortest.empty()) ratio = fixed(std::stod(f[4]) / std::stod(shortest), 4);
    }
    std::cout << "| " << c.kind << " | " << c.count << " | " << f[0] << " | " << f[1] << " | "
              << f[2] << " | " << ratio << " | " << fixed(peak_mb, 1) << " | "
              << fixed(peak_mb * 1024 * 1024 / c.count, 0) << " | "
              << fixed((peak_mb - empty_mb) * 1024 * 1024 / c.count, 0) << " | " << f[3] << " |\n";
    std::cout.flush();
    (c.kind == "circles" ? circle_n : rect_n).push_back(c.count);
    (c.kind == "circles" ? circle_t : rect_t).push_back(ms);
    (c.kind == "circles" ? circle_mb : rect_mb).push_back(peak_mb - empty_mb);
  }
  std::cout << "\nA map without obstacles, planned the same way: peak RSS " << fixed(empty_mb, 1)
            << " MB (the process's own).\n";
  for (const auto& [name, n, t, mb] : {std::make_tuple("circles", circle_n, circle_t, circle_mb),
                                       std::make_tuple("rectangles", rect_n, rect_t, rect_mb)}) {
    if (n.size() < 2) continue;
    std::cout << "\n"
              << name << ": fitted growth exponent " << fixed(fitted_exponent(n, t), 2)
              << " (time ~ n^k over " << n.front() << ".." << n.back() << "); between sizes:";
    print_steps(n, t);
    std::cout << "\n"
              << name << ": memory above the empty map's, fitted growth exponent "
              << fixed(fitted_exponent(n, mb), 2) << "; between sizes:";
    print_steps(n, mb);
    std::cout << "\n";
  }
}

void time_limit_table(const Arguments& a) {
  std::cout << "| map | obstacles | limit s | wall ms | bound ms (limit + 10 % + 20 ms) | within "
               "| reason | detail |\n|---|---:|---:|---:|---:|---|---|---|\n";
  int outside = 0;
  for (const Case& c : a.cases)
    for (const double limit : a.limits) {
      double peak_mb = 0;
      const std::string line = run_in_child(
          c.kind + " " + std::to_string(c.count),
          [&]() {
            const hp::Problem p = make_map(c, a.seed);
            hp::PlanOptions options;
            options.time_limit_s = limit;
            const auto t = Clock::now();
            const hp::PlanResult r = hp::plan(p, {}, options);
            return fixed(ms_since(t), 1) + "\t" + hp::to_string(r.reason) + "\t" + r.detail + " (" +
                   phases_of(r) + ")";
          },
          peak_mb);
      const std::vector<std::string> f = split_tabs(line);
      if (f.size() < 3) continue;
      const double wall = std::stod(f[0]), bound = limit * 1000 * 1.1 + 20;
      const bool within = wall <= bound;
      outside += !within;
      std::cout << "| " << c.kind << " | " << c.count << " | " << limit << " | " << f[0] << " | "
                << fixed(bound, 0) << " | " << (within ? "yes" : "**no**") << " | " << f[1] << " | "
                << f[2] << " |\n";
      std::cout.flush();
    }
  std::cout << "\n" << outside << " runs outside the bound\n";
}

std::vector<Case> parse_cases(const std::string& list) {
  std::vector<Case> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) throw std::invalid_argument("a case is KIND:COUNT: " + item);
    Case c{item.substr(0, colon), std::stoi(item.substr(colon + 1))};
    if ((c.kind != "circles" && c.kind != "rectangles") || c.count < 1)
      throw std::invalid_argument("a case is circles:N or rectangles:N: " + item);
    out.push_back(c);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments a;
  a.cases = parse_cases(
      "circles:1000,circles:3000,circles:10000,circles:30000,circles:100000,rectangles:1000,"
      "rectangles:10000");
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        return argv[++i];
      };
      if (arg == "--cases")
        a.cases = parse_cases(value());
      else if (arg == "--repeat")
        a.repeat = std::max(1, std::stoi(value()));
      else if (arg == "--seed")
        a.seed = std::stoull(value());
      else if (arg == "--time-limits")
        a.time_limits = true;
      else if (arg == "--limits") {
        a.limits.clear();
        std::stringstream in(value());
        for (std::string v; std::getline(in, v, ',');) a.limits.push_back(std::stod(v));
      } else {
        std::cout
            << "usage: homotopath_scaling_bench [--cases KIND:N,...] [--repeat R] [--seed S]\n"
               "                                [--time-limits [--limits S,...]]\n"
               "  --cases        circles:N and rectangles:N (default: circles 1e3, 3e3, "
               "1e4, 3e4, 1e5,\n"
               "                 rectangles 1e3, 1e4)\n"
               "  --repeat R     plans per case, the median time is printed (default 3)\n"
               "  --time-limits  wall time of plan() against each budget (default 0.05, "
               "0.5, 2 s)\n";
        return arg == "--help" ? 0 : 2;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "homotopath_scaling_bench: " << e.what() << "\n";
    return 2;
  }
  if (a.time_limits)
    time_limit_table(a);
  else
    scaling_table(a);
  return 0;
}
