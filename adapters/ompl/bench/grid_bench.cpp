// homotopath-grid-bench: planners side by side on occupancy grids, in one process, runs
// interleaved, every path checked exactly against the blocked cells.
//
//   homotopath    plan() on the grid's problem (its blocked cells merged into rectangles)
//   A*            8-connected A* over the cell centres, cells grown by the robot
//                 (bench/grid_astar.hpp): the classic grid planner
//   RRTConnect    OMPL's RRTConnect + simplifySolution() with a grid validity checker
//
// and the any-angle optimum: the exact shortest path among the rectangles
// (shortest_path()). Times are medians of the runs of each query, warm (a first run of
// each planner is made and not counted). Lengths are over the optimum.
//
//   homotopath-grid-bench [--maps DIR] [--runs N] [--time-limit S] [--speckle P]
//                         [--seed N] [--min-obstacle-cells N] [--check]
// --speckle P adds a blocked cell with probability P to every free cell (seeded) and
// keeps the query ends' surroundings free, to measure plans on noisy scans;
// --min-obstacle-cells N models the grid with that speckle removal. --check exits 1
// when a path of homotopath or A* fails the exact grid check (RRTConnect's failures,
// from its sampled motion checks, are counted and printed).
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "grid_astar.hpp"
#include "homotopath/io/grid_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;
using homotopath::Vec2d;

struct Options {
  std::string maps = HOMOTOPATH_MAPS_DIR "/grids";
  int runs = 5;
  double time_limit_s = 2;
  double speckle = 0;
  unsigned seed = 1;
  std::size_t min_obstacle_cells = 0;
  bool check = false;
};

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Query {
  Vec2d start, goal;
};

// One planner's runs of one query.
struct Runs {
  std::vector<double> ms;
  int found = 0, failed_check = 0;
  double length = std::nan("");
};

struct Row {
  std::string map;
  int query = 0;
  double optimum = std::nan("");
  std::map<std::string, Runs> planners;
};

const char* const kPlanners[] = {"homotopath", "A*", "RRTConnect"};

// Speckle: a blocked cell with probability p in every free cell, except within
// `keep_free` cells of the query ends.
void add_speckle(homotopath::OccupancyGrid& grid, double p, unsigned seed,
                 const std::vector<Query>& queries, double keep_free_world) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  const double c = std::cos(grid.yaw), s = std::sin(grid.yaw);
  std::vector<Vec2d> ends;
  for (const Query& q : queries) {
    for (Vec2d w : {q.start, q.goal}) {
      const double dx = w.x - grid.origin.x, dy = w.y - grid.origin.y;
      ends.push_back({(c * dx + s * dy) / grid.resolution, (-s * dx + c * dy) / grid.resolution});
    }
  }
  const double keep = keep_free_world / grid.resolution + 2;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      std::int8_t& cell = grid.cells[static_cast<std::size_t>(y) * grid.width + x];
      if (cell != 0 || uniform(random) >= p) continue;
      bool near_end = false;
      for (Vec2d e : ends) near_end |= std::hypot(x + 0.5 - e.x, y + 0.5 - e.y) < keep;
      if (!near_end) cell = 100;
    }
}

// OMPL's view of the grid: a point is valid when its cell centre is free for A* (the
// blocked cells grown by the robot and half a cell's diagonal).
class GridValidity : public ob::StateValidityChecker {
 public:
  GridValidity(const ob::SpaceInformationPtr& si, const homotopath::bench::GridAStar& astar)
      : ob::StateValidityChecker(si), astar_(astar) {}
  bool isValid(const ob::State* state) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    return astar_.free_at({v->values[0], v->values[1]});
  }

 private:
  const homotopath::bench::GridAStar& astar_;
};

Row bench_query(const std::string& map, int index, const homotopath::GridModel& model,
                const homotopath::bench::GridAStar& astar, const Query& q, double radius,
                const Options& opt) {
  Row row;
  row.map = map;
  row.query = index;
  const homotopath::Problem problem = homotopath::grid_problem(model, q.start, q.goal, radius);
  const homotopath::ShortestPath optimum = homotopath::shortest_path(problem);
  if (optimum.exists) row.optimum = optimum.length;

  // OMPL on the grid's world box.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (Vec2d g : {Vec2d{0, 0}, Vec2d{double(model.width), 0}, Vec2d{0, double(model.height)},
                  Vec2d{double(model.width), double(model.height)}}) {
    const Vec2d w = model.to_world(g);
    lo_x = std::min(lo_x, w.x), lo_y = std::min(lo_y, w.y);
    hi_x = std::max(hi_x, w.x), hi_y = std::max(hi_y, w.y);
  }
  bounds.setLow(0, lo_x), bounds.setLow(1, lo_y), bounds.setHigh(0, hi_x), bounds.setHigh(1, hi_y);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker(std::make_shared<GridValidity>(ss.getSpaceInformation(), astar));
  // Motions checked every quarter cell.
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.25 * model.resolution /
                                                               space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  start[0] = q.start.x, start[1] = q.start.y, goal[0] = q.goal.x, goal[1] = q.goal.y;
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ss.setup();

  homotopath::PlanOptions plan_options;
  plan_options.time_limit_s = opt.time_limit_s;
  const auto record = [&](const std::string& name, bool found, double ms,
                          const std::vector<Vec2d>& path, bool counted) {
    if (!counted) return;
    Runs& runs = row.planners[name];
    if (!found) return;
    const homotopath::GridPathCheck check = homotopath::check_path_on_grid(model, path, radius);
    if (!check.ok) {
      ++runs.failed_check;
      std::cerr << "EXACT GRID CHECK FAILED: " << map << " query " << index << " " << name << ": "
                << check.message << "\n";
      return;
    }
    ++runs.found;
    runs.ms.push_back(ms);
    runs.length = homotopath::path_length(path);
  };
  // Run 0 warms every planner up and is not counted.
  for (int run = 0; run <= opt.runs; ++run) {
    const bool counted = run > 0;
    {
      const auto t = Clock::now();
      const homotopath::PlanResult r = homotopath::plan(problem, {}, plan_options);
      record("homotopath", r.success(), ms_since(t), r.path, counted);
    }
    {
      const auto t = Clock::now();
      const homotopath::bench::GridAStarResult r = astar.plan(q.start, q.goal);
      record("A*", r.found, ms_since(t), r.path, counted);
    }
    {
      ss.clear();
      const auto t = Clock::now();
      const ob::PlannerStatus status = ss.solve(opt.time_limit_s);
      bool found = status == ob::PlannerStatus::EXACT_SOLUTION;
      std::vector<Vec2d> path;
      if (found) {
        ss.simplifySolution(opt.time_limit_s);
        for (const ob::State* st : ss.getSolutionPath().getStates()) {
          const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
          path.push_back({v->values[0], v->values[1]});
        }
      }
      record("RRTConnect", found, ms_since(t), path, counted);
    }
  }
  return row;
}

int run(const Options& opt) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const std::string queries_path = opt.maps + "/queries.json";
  std::ifstream queries_file(queries_path);
  if (!queries_file) {
    std::cerr << "homotopath-grid-bench: cannot open " << queries_path << "\n";
    return 2;
  }
  const nlohmann::json queries_json = nlohmann::json::parse(queries_file);
  const double radius = queries_json.at("robot_radius").get<double>();

  std::vector<Row> rows;
  // Paths that fail the exact grid check, by planner. RRTConnect validates motions by
  // sampling them (every quarter cell), so its paths may cut a cell; homotopath's and
  // A*'s may not.
  std::map<std::string, int> check_failures;
  std::printf("%-16s %5s %9s %9s %9s | %6s %6s %6s | %6s %6s %6s | %s\n", "map", "query", "cells",
              "blocked", "rects", "h ms", "A* ms", "RRT ms", "h len", "A* len", "RRT len",
              "model ms");
  for (const auto& [map_name, entries] : queries_json.at("maps").items()) {
    const auto t_read = Clock::now();
    const homotopath::io::GridFile file = homotopath::io::read_grid_file(opt.maps + "/" + map_name);
    homotopath::OccupancyGrid grid = file.grid;
    const double read_ms = ms_since(t_read);
    std::vector<Query> queries;
    for (const auto& e : entries)
      queries.push_back({{e.at("start")[0].get<double>(), e.at("start")[1].get<double>()},
                         {e.at("goal")[0].get<double>(), e.at("goal")[1].get<double>()}});
    if (opt.speckle > 0) add_speckle(grid, opt.speckle, opt.seed, queries, radius);
    const auto t_model = Clock::now();
    homotopath::GridOptions grid_options;
    grid_options.min_obstacle_cells = opt.min_obstacle_cells;
    const homotopath::GridModel model = homotopath::model_grid(grid, grid_options);
    const double model_ms = ms_since(t_model);
    const homotopath::bench::GridAStar astar(model.blocked, model.width, model.height,
                                             model.resolution, model.origin, model.yaw, radius);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      Row row = bench_query(map_name, static_cast<int>(i), model, astar, queries[i], radius, opt);
      const auto cell = [&](const char* name, bool time) {
        const Runs& r = row.planners[name];
        if (r.found == 0) return std::string("fail");
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", time ? median(r.ms) : r.length / row.optimum);
        return std::string(text);
      };
      std::printf("%-16s %5zu %9zu %9zu %9zu | %6s %6s %6s | %6s %6s %6s | %.1f (read %.1f)\n",
                  map_name.c_str(), i, model.blocked.size(), model.blocked_cells,
                  model.rectangles.size(), cell("homotopath", true).c_str(),
                  cell("A*", true).c_str(), cell("RRTConnect", true).c_str(),
                  cell("homotopath", false).c_str(), cell("A*", false).c_str(),
                  cell("RRTConnect", false).c_str(), model_ms, read_ms);
      for (const auto& [name, runs] : row.planners) check_failures[name] += runs.failed_check;
      rows.push_back(std::move(row));
    }
  }
  // Medians over the queries: time, and length over the optimum, of each planner; the
  // time ratios of the others to homotopath's, per query.
  std::size_t solvable = 0;
  for (const Row& row : rows) solvable += std::isfinite(row.optimum);
  std::printf(
      "\nover %zu queries (%zu solvable: the exact shortest path exists), %d counted runs "
      "each (medians):\n",
      rows.size(), solvable, opt.runs);
  for (const char* name : kPlanners) {
    std::vector<double> ms, length, ratio;
    int solved = 0;
    for (Row& row : rows) {
      const Runs& r = row.planners[name];
      if (r.found == 0) continue;
      ++solved;
      ms.push_back(median(r.ms));
      length.push_back(r.length / row.optimum);
      const Runs& h = row.planners["homotopath"];
      if (h.found > 0) ratio.push_back(median(r.ms) / median(h.ms));
    }
    std::printf(
        "  %-11s solved %d of the %zu solvable, time %.3g ms, length/optimum %.4f, time / "
        "homotopath's "
        "%.3g (worst query %.3g)\n",
        name, solved, solvable, median(ms), median(length), median(ratio),
        ratio.empty() ? std::nan("") : *std::min_element(ratio.begin(), ratio.end()));
  }
  for (const auto& [name, failures] : check_failures)
    if (failures > 0)
      std::printf("%s: %d paths failed the exact grid check\n", name.c_str(), failures);
  const bool defect = check_failures["homotopath"] > 0 || check_failures["A*"] > 0;
  return opt.check && defect ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "homotopath-grid-bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--maps")
      opt.maps = value();
    else if (a == "--runs")
      opt.runs = std::max(1, std::atoi(value().c_str()));
    else if (a == "--time-limit")
      opt.time_limit_s = std::atof(value().c_str());
    else if (a == "--speckle")
      opt.speckle = std::atof(value().c_str());
    else if (a == "--seed")
      opt.seed = static_cast<unsigned>(std::atoi(value().c_str()));
    else if (a == "--min-obstacle-cells")
      opt.min_obstacle_cells = static_cast<std::size_t>(std::atol(value().c_str()));
    else if (a == "--check")
      opt.check = true;
    else {
      std::cerr << "usage: homotopath-grid-bench [--maps DIR] [--runs N] [--time-limit S] "
                   "[--speckle P] [--seed N] [--min-obstacle-cells N] [--check]\n";
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  try {
    return run(opt);
  } catch (const std::exception& e) {
    std::cerr << "homotopath-grid-bench: " << e.what() << "\n";
    return 2;
  }
}
