// homotopath-bench: EHPPM, Bug2 and OMPL's sampling planners on homotopath maps, in
// OMPL's own harness (ompl::tools::Benchmark), as in Section VIII of the paper. Writes
// OMPL's .log files (ompl_benchmark_statistics.py, Planner Arena), a markdown summary
// per map and box plots of time and length per planner. EHPPM, Bug2 and the OMPL
// planners that stop at their first solution are then timed again by direct calls
// (time_direct_calls()).
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

#include "box_plot.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/ompl/adapter.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"
#include "progress.hpp"

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
namespace ot = ::ompl::tools;
namespace hb = homotopath::bench;
using Clock = std::chrono::steady_clock;

// The harness runs the planners in this order, all runs of one before the next. The
// planners timed to their first solution come first, back to back (for a small map a few
// seconds in all), and RRTstar and BITstar, which use the whole time limit, last: on this
// virtual machine the speed drifts by tens of percent over minutes, and a planner whose
// runs came after RRTstar's 20 x 10 s could meet another phase of it than EHPPM's did.
const std::vector<std::string> kAllPlanners = {"EHPPM", "Bug2",    "RRT",     "RRTConnect", "PRM",
                                               "EST",   "KPIECE1", "RRTstar", "BITstar"};
// One hard map of each generated suite (the regressions of tests/test_suites.cpp).
constexpr const char* kSuiteSamples[] = {"suite:paper-random-099", "suite:dense-overlap-000",
                                         "suite:rooms-002", "suite:corridors-010",
                                         "suite:mixed-029"};

bool is_optimising(const std::string& planner) {
  return planner == "RRTstar" || planner == "BITstar";
}
// EHPPM and Bug2 return their path as it is; a sampling planner's path is usable after
// simplification.
bool is_ours(const std::string& planner) {
  return planner == "EHPPM" || planner == "Bug2";
}

// BIT* without its progress properties: in OMPL 1.5.2 the harness's progress thread reads
// BIT*'s vertex queue while the planner thread changes it (a segfault in
// NearestNeighborsGNAT::list, seen here once in a few runs). Planning is unchanged.
class BITstarWithoutProgress : public og::BITstar {
 public:
  explicit BITstarWithoutProgress(const ob::SpaceInformationPtr& si) : og::BITstar(si) {
    plannerProgressProperties_.clear();
  }
};

struct Options {
  unsigned runs = 100;
  double time_limit_s = 10;
  std::vector<std::string> planners = kAllPlanners;
  std::vector<std::string> maps;
  std::string output = "comparison";
  bool check = false;               // exit 1 when any path fails the exact check
  bool ehppm_map_settings = false;  // plan with the map's planner keys instead of auto mode
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void usage() {
  std::cout
      << "usage: homotopath-bench [--runs N] [--time-limit S] [--planners A,B,...]\n"
         "                        [--maps M1.json,M2.json,...] [--output DIR] [--check]\n"
         "                        [--ehppm-map-settings]\n"
         "  --runs N          runs per planner and map (default 100, as the paper)\n"
         "  --time-limit S    seconds per run (default 10); RRTstar and BITstar use all of it\n"
         "  --planners LIST   from EHPPM,Bug2,RRT,RRTConnect,PRM,EST,KPIECE1,RRTstar,BITstar\n"
         "                    (run in the order given)\n"
         "  --maps LIST       map files, or suite:NAME-NNN for a generated suite map (default:\n"
         "                    the paper's indoor maps, the 200-circle map, indoor-room and\n"
         "                    corridor from maps/, and one hard map of each suite)\n"
         "  --output DIR      where the .log, .md and .png files go (default ./comparison)\n"
         "  --check           exit 1 unless every path found passes the exact check\n"
         "  --ehppm-map-settings  EHPPM uses the map's planner keys (default: auto mode)\n";
}

// One run as the summary needs it (the .log keeps everything OMPL records).
struct Run {
  bool exact = false;       // an exact solution was reported
  bool checked_ok = false;  // ... and it passed check_path (raw and simplified)
  std::string check_message;
  double run_time_s = 0;  // OMPL's "time REAL": the whole solve
  double first_s = 0;     // time to the first exact solution
  double simplify_s = 0;
  double length = 0, simplified_length = 0;
};

struct FirstSolutionClock {
  std::mutex mutex;
  Clock::time_point begin;
  double first_s = -1;
};

double median(const std::vector<double>& v) {
  return hb::quantile(v, 0.5);
}
double worst(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

// The CPUs this process may run on ("0" when pinned by `taskset -c 0`), and how many
// the machine has.
std::string allowed_cpus() {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return "unknown";
  std::string list;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) list += (list.empty() ? "" : ",") + std::to_string(c);
  return list + " (of " + std::to_string(std::thread::hardware_concurrency()) + ")";
#else
  return "unknown";
#endif
}

// What the harness adds to a short solve: Benchmark times planner->solve(condition, 0.1),
// which evaluates the condition in a thread that sleeps in 1 ms steps, and joins that
// thread before it returns. Measured around a busy wait of busy_ms: the time beyond it.
std::vector<double> condition_thread_overhead_ms(double busy_ms, int trials) {
  std::vector<double> extra;
  for (int k = 0; k < trials; ++k) {
    const Clock::time_point begin = Clock::now();
    {
      const ob::PlannerTerminationCondition condition([] { return false; }, 0.1);
      const Clock::time_point end = begin + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double, std::milli>(busy_ms));
      while (Clock::now() < end) {
      }
    }
    extra.push_back(std::chrono::duration<double, std::milli>(Clock::now() - begin).count() -
                    busy_ms);
  }
  return extra;
}

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

struct MapSummary {
  std::string name;
  double optimum = 0;
  std::map<std::string, std::vector<Run>> runs;
  // The same planners called directly (direct_runs), see time_direct_calls().
  std::map<std::string, std::vector<Run>> direct_runs;
};

// The time to a usable path of a run that succeeded (EHPPM and Bug2: as returned;
// sampling planners: plus simplification), in ms.
double usable_ms(const std::string& planner, const Run& r) {
  return (r.first_s + (is_ours(planner) ? 0 : r.simplify_s)) * 1e3;
}

// The median usable time of the runs that succeeded and passed the exact check.
double median_usable_ms(const std::string& planner, const std::vector<Run>& runs) {
  std::vector<double> t;
  for (const Run& r : runs)
    if (r.exact && r.checked_ok) t.push_back(usable_ms(planner, r));
  return t.empty() ? std::nan("") : median(t);
}

// OMPL's harness times planner->solve(condition, 0.1): that starts a thread that
// evaluates the condition (reading the process's memory use) and sleeps in 1 ms steps,
// and solve() returns only after joining it, so a planner that takes more than the
// thread's start-up pays up to 1 ms more than it planned. A program that calls
// SimpleSetup::solve(seconds) pays none of it. So EHPPM, Bug2 and every OMPL planner
// that stops at its first solution (RRTstar and BITstar run to the limit) are also
// timed as that program would: the planner cleared, then
// planner->solve(timedPlannerTerminationCondition(limit)), then for a sampling planner
// the simplification, each path checked exactly.
void time_direct_calls(MapSummary& summary, const Options& opt, og::SimpleSetup& ss,
                       const homotopath::Problem& problem,
                       const std::map<std::string, ob::PlannerPtr>& planners,
                       const std::shared_ptr<ob::PathLengthOptimizationObjective>& objective,
                       int& check_failures, homotopath::bench::ProgressBar& progress) {
  const ob::ProblemDefinitionPtr& pdef = ss.getProblemDefinition();
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  for (const auto& [name, planner] : planners) {
    if (is_optimising(name)) continue;
    std::vector<Run>& runs = summary.direct_runs[name];
    for (unsigned k = 0; k < opt.runs; ++k) {
      planner->clear();
      pdef->clearSolutionPaths();
      Run run;
      const Clock::time_point t0 = Clock::now();
      planner->solve(ob::timedPlannerTerminationCondition(opt.time_limit_s));
      run.first_s = std::chrono::duration<double>(Clock::now() - t0).count();
      run.run_time_s = run.first_s;
      run.exact = pdef->hasExactSolution();
      if (run.exact) {
        auto& path = static_cast<og::PathGeometric&>(*pdef->getSolutionPath());
        const bool raw_ok = homotopath::check_path(problem, homotopath::ompl::to_polyline(path)).ok;
        bool simple_ok = true;
        if (!is_ours(name)) {
          const Clock::time_point t1 = Clock::now();
          ss.simplifySolution(opt.time_limit_s);
          run.simplify_s = std::chrono::duration<double>(Clock::now() - t1).count();
          simple_ok =
              homotopath::check_path(problem, homotopath::ompl::to_polyline(ss.getSolutionPath()))
                  .ok;
        }
        run.checked_ok = raw_ok && simple_ok;
        if (!run.checked_ok) {
          ++check_failures;
          progress.clear();
          std::cerr << "EXACT CHECK FAILED: " << summary.name << " " << name << " (direct call)\n";
        }
      }
      runs.push_back(run);
      progress.advance();
    }
  }
}

// A map file, or "suite:NAME-NNN" for map NNN of a generated suite (suites.hpp).
homotopath::io::MapFile load_map(const std::string& map, std::string& name) {
  const std::string prefix = "suite:";
  if (map.compare(0, prefix.size(), prefix) != 0) {
    name = std::filesystem::path(map).stem().string();
    return homotopath::io::read_map_file(map);
  }
  const std::string id = map.substr(prefix.size());
  const std::size_t dash = id.rfind('-');
  if (dash == std::string::npos || dash + 1 == id.size() ||
      id.find_first_not_of("0123456789", dash + 1) != std::string::npos)
    throw homotopath::InvalidInput("--maps", "'" + map + "' is not suite:NAME-NNN");
  const homotopath::SuiteMap m =
      homotopath::suite_map(id.substr(0, dash), std::stoul(id.substr(dash + 1)));
  name = m.name;
  return {m.problem, {}};  // default planner settings
}

MapSummary run_map(const std::string& map_path, const Options& opt, int& check_failures,
                   homotopath::bench::ProgressBar& progress) {
  MapSummary summary;
  const homotopath::io::MapFile map = load_map(map_path, summary.name);
  const homotopath::Problem& problem = map.problem;
  const homotopath::ShortestPath reference = homotopath::shortest_path(problem);
  summary.optimum = reference.exists ? reference.length : std::nan("");

  std::shared_ptr<og::SimpleSetup> ss = homotopath::ompl::make_simple_setup(problem);
  const ob::SpaceInformationPtr si = ss->getSpaceInformation();
  // One objective for all: its threshold is set per planner at the switch (every planner
  // keeps this pointer). Infinite: the first exact solution satisfies it (PRM stops there);
  // zero: never satisfied, so RRTstar and BITstar optimise to the time limit.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  ss->setOptimizationObjective(objective);
  auto first_clock = std::make_shared<FirstSolutionClock>();
  ss->getProblemDefinition()->setIntermediateSolutionCallback(
      [first_clock](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        std::lock_guard<std::mutex> lock(first_clock->mutex);
        if (first_clock->first_s < 0)
          first_clock->first_s =
              std::chrono::duration<double>(Clock::now() - first_clock->begin).count();
      });

  ot::Benchmark benchmark(*ss, summary.name);
  std::map<std::string, ob::PlannerPtr> planners;
  // Our names, by planner: OMPL may rename a planner (BIT* with k-nearest is "kBITstar").
  auto labels = std::make_shared<std::map<const ob::Planner*, std::string>>();
  auto label_of = [labels](const ob::PlannerPtr& planner) { return labels->at(planner.get()); };
  homotopath::PlannerParameters ehppm_parameters;  // auto mode
  if (opt.ehppm_map_settings) ehppm_parameters = map.parameters;
  for (const std::string& name : opt.planners) {
    ob::PlannerPtr p;
    if (name == "EHPPM") {
      auto e = std::make_shared<homotopath::ompl::EHPPM>(si, problem, ehppm_parameters);
      e->setTimeLimit(opt.time_limit_s);
      p = e;
    } else if (name == "Bug2") {
      auto b = std::make_shared<homotopath::ompl::Bug2Planner>(si, problem);
      b->setTimeLimit(opt.time_limit_s);
      p = b;
    } else if (name == "RRT") {
      p = std::make_shared<og::RRT>(si);
    } else if (name == "RRTConnect") {
      p = std::make_shared<og::RRTConnect>(si);
    } else if (name == "RRTstar") {
      p = std::make_shared<og::RRTstar>(si);
    } else if (name == "PRM") {
      p = std::make_shared<og::PRM>(si);
    } else if (name == "KPIECE1") {
      auto k = std::make_shared<og::KPIECE1>(si);
      k->setProjectionEvaluator(homotopath::ompl::plane_projection(si->getStateSpace()));
      p = k;
    } else if (name == "EST") {
      auto e = std::make_shared<og::EST>(si);
      p = e;
    } else if (name == "BITstar") {
      p = std::make_shared<BITstarWithoutProgress>(si);
    } else {
      throw std::invalid_argument("unknown planner " + name);
    }
    (*labels)[p.get()] = name;
    planners[name] = p;
    benchmark.addPlanner(p);
  }
  benchmark.setPlannerSwitchEvent([objective, label_of](const ob::PlannerPtr& planner) {
    objective->setCostThreshold(is_optimising(label_of(planner))
                                    ? ob::Cost(0)
                                    : ob::Cost(std::numeric_limits<double>::infinity()));
  });
  benchmark.setPreRunEvent([first_clock](const ob::PlannerPtr&) {
    std::lock_guard<std::mutex> lock(first_clock->mutex);
    first_clock->first_s = -1;
    first_clock->begin = Clock::now();
  });
  // Our post-run step: check the raw path exactly, simplify it as OMPL's harness would
  // (SimpleSetup::simplifySolution, here with the time limit as its budget) and check
  // that too; record under OMPL's names.
  benchmark.setPostRunEvent([&](const ob::PlannerPtr& planner,
                                ot::Benchmark::RunProperties& props) {
    const std::string name = label_of(planner);
    Run run;
    run.run_time_s = std::stod(props["time REAL"]);
    const ob::ProblemDefinitionPtr& pdef = ss->getProblemDefinition();
    run.exact = pdef->hasExactSolution();
    if (run.exact) {
      {
        std::lock_guard<std::mutex> lock(first_clock->mutex);
        // Non-optimising planners stop at their first solution; the optimising ones
        // report it through the intermediate-solution callback.
        run.first_s = is_optimising(name) && first_clock->first_s >= 0 ? first_clock->first_s
                                                                       : run.run_time_s;
      }
      auto& path = static_cast<og::PathGeometric&>(*pdef->getSolutionPath());
      const homotopath::PathCheck raw =
          homotopath::check_path(problem, homotopath::ompl::to_polyline(path));
      run.length = homotopath::path_length(homotopath::ompl::to_polyline(path));
      const Clock::time_point t0 = Clock::now();
      // Bounded by the run's time limit: OMPL's unbounded simplifyMax can take minutes on
      // a path of thousands of vertices (collapseCloseVertices).
      ss->simplifySolution(opt.time_limit_s);
      run.simplify_s = std::chrono::duration<double>(Clock::now() - t0).count();
      const og::PathGeometric& simplified = ss->getSolutionPath();
      const homotopath::PathCheck simple =
          homotopath::check_path(problem, homotopath::ompl::to_polyline(simplified));
      run.simplified_length = homotopath::path_length(homotopath::ompl::to_polyline(simplified));
      run.checked_ok = raw.ok && simple.ok;
      if (!run.checked_ok) {
        run.check_message = raw.ok ? "simplified: " + simple.message : "raw: " + raw.message;
        ++check_failures;
        progress.clear();
        std::cerr << "EXACT CHECK FAILED: " << summary.name << " " << name << ": "
                  << run.check_message << "\n";
      }
      props["solution length REAL"] = std::to_string(run.length);
      props["simplification time REAL"] = std::to_string(run.simplify_s);
      props["simplified solution length REAL"] = std::to_string(run.simplified_length);
      props["simplified solution segments INTEGER"] =
          std::to_string(simplified.getStateCount() - 1);
      props["simplified correct solution BOOLEAN"] = simplified.check() ? "1" : "0";
      props["exact check BOOLEAN"] = raw.ok ? "1" : "0";
      props["exact clearance REAL"] = std::to_string(raw.min_clearance);
      props["simplified exact check BOOLEAN"] = simple.ok ? "1" : "0";
      props["time to first solution REAL"] = std::to_string(run.first_s);
      props["time to usable path REAL"] =
          std::to_string(run.first_s + (is_ours(name) ? 0 : run.simplify_s));
    }
    summary.runs[name].push_back(run);
    progress.advance();
  });

  ot::Benchmark::Request request(opt.time_limit_s, 4096.0, opt.runs);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = false;  // done (and checked) in the post-run event above
  benchmark.addExperimentParameter("optimum length", "REAL", std::to_string(summary.optimum));
  benchmark.benchmark(request);
  benchmark.saveResultsToFile((opt.output + "/" + summary.name + ".log").c_str());
  time_direct_calls(summary, opt, *ss, problem, planners, objective, check_failures, progress);
  return summary;
}

struct Row {
  std::string planner;
  int successes = 0, runs = 0;
  std::vector<double> first, simplify, usable, length, simplified, usable_length;
};

Row make_row(const std::string& planner, const std::vector<Run>& runs) {
  Row row;
  row.planner = planner;
  row.runs = static_cast<int>(runs.size());
  for (const Run& r : runs) {
    if (!(r.exact && r.checked_ok)) continue;
    ++row.successes;
    row.first.push_back(r.first_s * 1e3);
    row.simplify.push_back(r.simplify_s * 1e3);
    row.usable.push_back(usable_ms(planner, r));
    row.length.push_back(r.length);
    row.simplified.push_back(r.simplified_length);
    row.usable_length.push_back(is_ours(planner) ? r.length : r.simplified_length);
  }
  return row;
}

std::string write_summary(const MapSummary& m, const Options& opt) {
  std::vector<Row> rows;
  for (const std::string& p : opt.planners) rows.push_back(make_row(p, m.runs.at(p)));
  std::ostringstream md;
  md << "### " << m.name << "\n\n"
     << opt.runs << " runs per planner, time limit " << opt.time_limit_s
     << " s; optimum (exact shortest path) " << fmt(m.optimum, 5) << ".\n\n"
     << "| planner | success | first solution median / worst (ms) | simplification median (ms) "
        "| usable path median (ms) | length median (raw) | raw / optimum | simplified length "
        "median | simplified / optimum |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    md << "| " << r.planner << (is_optimising(r.planner) ? " †" : "") << " | " << r.successes << "/"
       << r.runs << " | " << fmt(median(r.first)) << " / " << fmt(worst(r.first)) << " | "
       << fmt(median(r.simplify)) << " | " << fmt(median(r.usable)) << " | "
       << fmt(median(r.length), 5) << " | " << fmt(median(r.length) / m.optimum, 4) << " | "
       << fmt(median(r.simplified), 5) << " | " << fmt(median(r.simplified) / m.optimum, 4)
       << " |\n";
  }
  md << "\n† runs to the time limit, optimising path length; its lengths are those at the "
        "limit, its first-solution time from OMPL's intermediate-solution callback. Every "
        "other planner stops at its first exact solution. Usable path = first solution "
        "(EHPPM, Bug2: the path as returned) or first solution + simplification (sampling "
        "planners, whose usable length is the simplified one).\n\n";

  // The comparison's targets (docs/ompl-comparison.md), measured.
  const Row* ehppm = nullptr;
  const Row* fastest = nullptr;
  const Row* shortest = nullptr;
  const Row* fastest_any = nullptr;
  for (const Row& r : rows) {
    if (r.planner == "EHPPM") ehppm = &r;
    if (r.usable.empty()) continue;
    if (!is_ours(r.planner) && (!fastest || median(r.usable) < median(fastest->usable)))
      fastest = &r;
    if (!fastest_any || median(r.usable) < median(fastest_any->usable)) fastest_any = &r;
    if (!shortest || median(r.usable_length) < median(shortest->usable_length)) shortest = &r;
  }
  if (fastest_any)
    md << "Fastest by median usable time: **" << fastest_any->planner << "** ("
       << fmt(median(fastest_any->usable)) << " ms). ";
  if (shortest)
    md << "Shortest by median usable length: **" << shortest->planner << "** ("
       << fmt(median(shortest->usable_length), 5) << ", "
       << fmt(median(shortest->usable_length) / m.optimum, 4) << " × optimum).\n\n";
  if (ehppm && fastest) {
    const double speedup = median(fastest->usable) / median(ehppm->usable);
    const double ratio = median(ehppm->usable_length) / m.optimum;
    const bool all = ehppm->successes == ehppm->runs && ehppm->runs > 0;
    md << "Targets: EHPPM vs fastest OMPL planner (" << fastest->planner << ", "
       << fmt(median(fastest->usable)) << " ms): " << fmt(speedup) << "× "
       << (speedup > 1 ? "faster" : "slower or equal")
       << " (target > 1, aim 3): " << (speedup > 1 ? "met" : "NOT met") << "; success "
       << ehppm->successes << "/" << ehppm->runs << " (target 100 %): " << (all ? "met" : "NOT met")
       << "; median length " << fmt(ratio, 4)
       << " × optimum (target ≤ 1.10): " << (ratio <= 1.10 ? "met" : "NOT met") << ".\n\n";
  }
  if (!m.direct_runs.empty()) {
    md << "Direct calls (each planner cleared, then `solve()` with a plain time-limit "
          "condition as `SimpleSetup::solve(seconds)` calls it, without the harness's "
          "condition thread; "
       << opt.runs << " runs):\n\n"
       << "| planner | success | solve median / worst (ms) | usable path median (ms) |\n"
       << "|---|---|---|---|\n";
    for (const auto& [name, runs] : m.direct_runs) {
      const Row r = make_row(name, runs);
      md << "| " << name << " | " << r.successes << "/" << r.runs << " | " << fmt(median(r.first))
         << " / " << fmt(worst(r.first)) << " | " << fmt(median(r.usable)) << " |\n";
    }
    // The fastest OMPL planner by direct calls (median over its exactly checked paths,
    // as in the harness's table).
    std::string fastest_direct;
    double fastest_direct_ms = std::numeric_limits<double>::infinity();
    for (const auto& [name, runs] : m.direct_runs) {
      const double t = median_usable_ms(name, runs);
      if (!is_ours(name) && t < fastest_direct_ms) {
        fastest_direct_ms = t;
        fastest_direct = name;
      }
    }
    const auto e = m.direct_runs.find("EHPPM");
    if (e != m.direct_runs.end() && !fastest_direct.empty()) {
      const double speedup = fastest_direct_ms / median_usable_ms("EHPPM", e->second);
      md << "\nDirect calls: EHPPM vs fastest OMPL planner (" << fastest_direct << ", "
         << fmt(fastest_direct_ms) << " ms): " << fmt(speedup) << "× "
         << (speedup > 1 ? "faster" : "slower or equal")
         << " (target > 1, aim 3): " << (speedup > 1 ? "met" : "NOT met") << ".\n";
    }
    md << "\n";
  }
  md << "![time](" << m.name << "-time.png) ![length](" << m.name << "-length.png)\n\n";

  // Box plots like Figs. 32 and 33.
  hb::BoxPlot time_plot, length_plot;
  time_plot.title = m.name + ": time to a usable path (" + std::to_string(opt.runs) + " runs)";
  time_plot.y_label = "milliseconds (log scale)";
  time_plot.log_scale = true;
  length_plot.title = m.name + ": usable path length";
  length_plot.y_label = "length (world units)";
  length_plot.reference = m.optimum;
  length_plot.reference_label = "optimum " + fmt(m.optimum, 5);
  for (const Row& r : rows) {
    time_plot.series.push_back({r.planner, r.usable});
    length_plot.series.push_back({r.planner, r.usable_length});
  }
  hb::write_box_plot(time_plot, opt.output + "/" + m.name + "-time.png");
  hb::write_box_plot(length_plot, opt.output + "/" + m.name + "-length.png");
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--runs") {
        opt.runs = static_cast<unsigned>(std::stoul(value()));
      } else if (a == "--time-limit") {
        opt.time_limit_s = std::stod(value());
      } else if (a == "--planners") {
        opt.planners = split(value());
      } else if (a == "--maps") {
        opt.maps = split(value());
      } else if (a == "--output") {
        opt.output = value();
      } else if (a == "--check") {
        opt.check = true;
      } else if (a == "--ehppm-map-settings") {
        opt.ehppm_map_settings = true;
      } else if (a == "--help" || a == "-h") {
        usage();
        return 0;
      } else {
        throw std::invalid_argument("unknown option " + a);
      }
    } catch (const std::exception& e) {
      std::cerr << "homotopath-bench: " << e.what() << "\n";
      usage();
      return 2;
    }
  }
  for (const std::string& p : opt.planners)
    if (std::find(kAllPlanners.begin(), kAllPlanners.end(), p) == kAllPlanners.end()) {
      std::cerr << "homotopath-bench: unknown planner " << p << "\n";
      return 2;
    }
  if (opt.maps.empty()) {
    for (const char* m :
         {"paper-indoor-1", "paper-indoor-2", "random-circles-200", "indoor-room", "corridor"})
      opt.maps.push_back(std::string(HOMOTOPATH_MAPS_DIR) + "/" + m + ".json");
    for (const char* m : kSuiteSamples) opt.maps.push_back(m);
  }
  std::filesystem::create_directories(opt.output);
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);

  int check_failures = 0;
  std::ostringstream all;
  all << "## homotopath-bench\n\n";
  {
    // Before any map: the machine as the runs below see it.
    constexpr double kBusyMs = 0.1;
    constexpr int kTrials = 200;
    const std::vector<double> extra = condition_thread_overhead_ms(kBusyMs, kTrials);
    all << "CPUs this process may run on: " << allowed_cpus()
        << ". The harness's condition thread (`PlannerTerminationCondition(condition, 0.1)`, "
           "as `Benchmark` has `Planner::solve` make it) adds to a "
        << fmt(kBusyMs) << " ms solve: median " << fmt(median(extra)) << " ms, p90 "
        << fmt(hb::quantile(extra, 0.9)) << " ms, worst " << fmt(worst(extra)) << " ms (" << kTrials
        << " trials).";
    // The allocator's settings shape what a planner pays for the memory the previous
    // planner freed (docs/ompl-comparison.md, "The harness's own costs").
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    all << " GLIBC_TUNABLES: " << (tunables ? std::string("`") + tunables + "`" : "not set")
        << ".\n\n";
  }
  std::size_t direct_planners = 0;
  for (const std::string& name : opt.planners) direct_planners += !is_optimising(name);
  homotopath::bench::ProgressBar progress(
      opt.maps.size() * (opt.planners.size() + direct_planners) * opt.runs, "runs");
  for (const std::string& map_path : opt.maps) {
    try {
      progress.clear();
      std::cerr << "homotopath-bench: " << map_path << "\n";
      const MapSummary m = run_map(map_path, opt, check_failures, progress);
      const std::string md = write_summary(m, opt);
      std::ofstream(opt.output + "/" + m.name + ".md") << md;
      all << md;
    } catch (const std::exception& e) {
      std::cerr << "homotopath-bench: " << map_path << ": " << e.what() << "\n";
      return 2;
    }
  }
  std::ofstream(opt.output + "/summary.md") << all.str();
  std::cout << all.str();
  if (check_failures > 0) {
    std::cerr << "homotopath-bench: " << check_failures << " path(s) failed the exact check\n";
    if (opt.check) return 1;
  }
  return 0;
}
