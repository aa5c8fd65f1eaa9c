// The per-suite benchmark. For every map of the seeded suites
// (homotopath/suites.hpp): the exact reference decides solvability and gives the optimum,
// plan() runs with the default parameters (auto mode) under a time limit, and every
// reported path is verified with check_path(). Prints the per-suite table, a histogram
// of failure reasons, the worst maps, and, with --compare-paper, the paper's step control
// (eq. 37 variable radius against a fixed radius) next to auto mode on paper-random.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "homotopath/io/map_file.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"
#include "progress.hpp"

namespace hp = homotopath;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

/// A path this much shorter than the reference's optimum means one of the two is wrong.
constexpr double kShorterThanOptimumTolerance = 1e-6;

/// How one plan on one map went.
struct Outcome {
  std::string suite, name, description;
  std::size_t obstacles = 0;
  bool solvable = false;
  double optimum = std::numeric_limits<double>::infinity();
  double reference_ms = 0;
  bool success = false;   ///< plan() reported success
  bool verified = false;  ///< ...and the path passed check_path()
  std::string reason;     ///< PlanReason, or "exception"
  std::string detail;
  double length = 0;  ///< path_length() of the reported path
  /// The largest turn between consecutive segments of the reported path, degrees, and
  /// the largest at a join of two legs (a path point with lambda = 1 before the goal).
  double max_turn_deg = 0;
  double max_join_turn_deg = 0;
  double ratio = std::numeric_limits<double>::quiet_NaN();
  double time_ms = 0;  ///< PlanResult::stats.time_ms
  double wall_ms = 0;  ///< steady clock around plan()
  long legs = 0;
  std::size_t attempts = 0;
  /// PlanStats::phases of the repeat with the median plan time, and that time.
  std::vector<hp::PhaseTime> phases;
  double phase_total_ms = 0;
  std::vector<std::string> defects;  ///< wrong answers: never expected, always printed
  /// FNV-1a digests of the bits of the reported path (failures too) and of the reference
  /// polyline: two builds planned the same paths when these agree.
  std::uint64_t path_digest = 0, reference_digest = 0;

  bool solved() const { return solvable && verified; }
  /// Correct, but not what the targets ask: a solvable map not solved, or an
  /// unsolvable map not reported as no_path_exists.
  bool failed() const {
    return solvable ? !verified : reason != hp::to_string(hp::PlanReason::no_path_exists);
  }
};

/// A planner configuration to run on a map.
struct Configuration {
  std::string label;
  hp::PlannerParameters parameters;
  /// The paper's own protocol as bench_common.hpp uses it: no bounds, p = 1e-3 on every
  /// circle (the reference then runs on that problem too).
  bool paper_protocol = false;
};

hp::Problem paper_protocol_problem(hp::Problem p) {
  p.bounds.reset();
  for (hp::Obstacle& o : p.obstacles) o.repulsion = 1e-3;
  return p;
}

double median(std::vector<double> v);

// The largest angle between consecutive segments of a polyline (segments of no length
// skipped), in degrees: 0 for a straight line, 180 for a reversal. With `only`, only
// at the points it marks.
double largest_turn_deg(const std::vector<hp::Vec2d>& path,
                        const std::vector<char>* only = nullptr) {
  double most = 0;
  hp::Vec2d last{};
  bool have_last = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const hp::Vec2d d = path[i + 1] - path[i];
    const double l = hp::norm(d);
    if (!(l > 0)) continue;
    const hp::Vec2d u = d * (1 / l);
    if (have_last && (!only || (*only)[i])) {
      const double c = std::clamp(u.x * last.x + u.y * last.y, -1.0, 1.0);
      most = std::max(most, std::acos(c) * 180 / 3.14159265358979323846);
    }
    last = u;
    have_last = true;
  }
  return most;
}

// Plans the map `repeat` times (the answer is the same each time: plan() is
// deterministic) and keeps the median times, which the machine's noise moves less.
// FNV-1a over the bit patterns of the points' coordinates.
std::uint64_t digest(const std::vector<hp::Vec2d>& points) {
  std::uint64_t h = 1469598103934665603ull;
  for (const hp::Vec2d& p : points)
    for (const double v : {p.x, p.y}) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      for (int byte = 0; byte < 8; ++byte, bits >>= 8) h = (h ^ (bits & 0xff)) * 1099511628211ull;
    }
  return h;
}

Outcome run_one(const hp::SuiteMap& map, const Configuration& configuration, double time_limit_s,
                int repeat) {
  Outcome out;
  out.suite = map.suite;
  out.name = map.name;
  out.description = map.description;
  out.obstacles = map.problem.obstacles.size();
  const hp::Problem problem =
      configuration.paper_protocol ? paper_protocol_problem(map.problem) : map.problem;

  hp::ShortestPath reference;
  std::vector<double> reference_ms, time_ms, wall_ms;
  for (int r = 0; r < repeat; ++r) {
    const auto reference_begin = Clock::now();
    reference = hp::shortest_path(problem);
    reference_ms.push_back(ms_since(reference_begin));
  }
  out.reference_ms = median(reference_ms);
  out.solvable = reference.exists;
  out.optimum = reference.length;
  out.reference_digest = digest(reference.polyline);

  hp::PlanOptions options;
  options.time_limit_s = time_limit_s;
  hp::PlanResult result;
  std::vector<std::vector<hp::PhaseTime>> phases_of_repeat;
  for (int r = 0; r < repeat; ++r) {
    const auto plan_begin = Clock::now();
    try {
      result = hp::plan(problem, configuration.parameters, options);
    } catch (const std::exception& e) {
      out.wall_ms = ms_since(plan_begin);
      out.reason = "exception";
      out.detail = e.what();
      out.defects.push_back(std::string("plan() threw on a generated map: ") + e.what());
      return out;
    }
    wall_ms.push_back(ms_since(plan_begin));
    time_ms.push_back(result.stats.time_ms);
    phases_of_repeat.push_back(result.stats.phases);
  }
  // The phases of the repeat whose plan time is the median: they add up to its time.
  std::vector<std::size_t> order(time_ms.size());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return time_ms[a] < time_ms[b]; });
  if (!order.empty()) out.phases = phases_of_repeat[order[order.size() / 2]];
  out.phase_total_ms = order.empty() ? 0 : time_ms[order[order.size() / 2]];
  out.wall_ms = median(wall_ms);
  out.time_ms = median(time_ms);
  out.success = result.success();
  out.reason = hp::to_string(result.reason);
  out.detail = result.detail;
  out.legs = result.legs;
  out.attempts = result.attempts.size();
  out.path_digest = digest(result.path);
  if (!result.success()) return out;

  const hp::PathCheck check = hp::check_path(problem, result.path);
  out.verified = check.ok;
  out.length = hp::path_length(result.path);
  out.max_turn_deg = largest_turn_deg(result.path);
  std::vector<char> joins(result.path.size(), 0);
  for (std::size_t i = 1; i + 1 < result.path.size() && i < result.lambda.size(); ++i)
    joins[i] = result.lambda[i] == 1.0;
  out.max_join_turn_deg = largest_turn_deg(result.path, &joins);
  if (!check.ok) out.defects.push_back("reported success fails check_path(): " + check.message);
  if (!out.solvable) {
    out.defects.push_back("success on a map the reference calls unsolvable");
  } else {
    out.ratio = out.length / out.optimum;
    if (out.ratio < 1 - kShorterThanOptimumTolerance) {
      std::ostringstream s;
      s.precision(9);
      s << "path shorter than the reference's optimum (" << out.length << " < " << out.optimum
        << ")";
      out.defects.push_back(s.str());
    }
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Nearest-rank percentile.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100 * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

double maximum(const std::vector<double>& v) {
  return v.empty() ? std::numeric_limits<double>::quiet_NaN()
                   : *std::max_element(v.begin(), v.end());
}

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

struct Summary {
  std::string label;
  std::size_t maps = 0, solvable = 0, solved = 0, unsolvable = 0, unsolvable_reported = 0,
              defects = 0;
  std::vector<double> ratios, times;
};

Summary summarise(const std::string& label, const std::vector<const Outcome*>& outcomes) {
  Summary s;
  s.label = label;
  for (const Outcome* o : outcomes) {
    ++s.maps;
    s.times.push_back(o->time_ms);
    if (!o->defects.empty()) ++s.defects;
    if (o->solvable) {
      ++s.solvable;
      if (o->solved()) {
        ++s.solved;
        s.ratios.push_back(o->ratio);
      }
    } else {
      ++s.unsolvable;
      if (!o->failed()) ++s.unsolvable_reported;
    }
  }
  return s;
}

void print_table_header(std::ostream& out, const char* first_column) {
  char line[400];
  std::snprintf(line, sizeof line,
                "| %-32s | %5s | %8s | %6s | %8s | %13s | %9s | %9s | %9s | %9s | %9s | %7s |\n",
                first_column, "maps", "solvable", "solved", "success", "no_path_exists",
                "ratio med", "ratio p95", "t med ms", "t p95 ms", "t max ms", "defects");
  out << line;
  out << "|" << std::string(34, '-') << "|------:|---------:|-------:|---------:|---------------:|"
      << "----------:|----------:|----------:|----------:|----------:|--------:|\n";
}

void print_table_row(std::ostream& out, const Summary& s) {
  const std::string success =
      s.solvable
          ? fixed(100.0 * static_cast<double>(s.solved) / static_cast<double>(s.solvable), 1) + "%"
          : "-";
  const std::string no_path =
      std::to_string(s.unsolvable_reported) + " of " + std::to_string(s.unsolvable);
  char line[400];
  std::snprintf(
      line, sizeof line,
      "| %-32s | %5zu | %8zu | %6zu | %8s | %14s | %9s | %9s | %9s | %9s | %9s | %7zu |\n",
      s.label.c_str(), s.maps, s.solvable, s.solved, success.c_str(), no_path.c_str(),
      fixed(median(s.ratios), 3).c_str(), fixed(percentile(s.ratios, 95), 3).c_str(),
      fixed(median(s.times), 3).c_str(), fixed(percentile(s.times, 95), 3).c_str(),
      fixed(maximum(s.times), 3).c_str(), s.defects);
  out << line;
}

/// Failure reasons per suite: solvable maps not solved (by PlanReason) and unsolvable
/// maps given another answer than no_path_exists.
// Where the time goes: each phase's share of the summed plan times (PlanStats::phases),
// per suite, over every map planned (failures too); "rest" is what no phase covers.
void print_phase_table(std::ostream& out, const std::vector<std::string>& labels,
                       std::map<std::string, std::vector<const Outcome*>>& by_label) {
  const std::vector<std::string> columns = {
      "validation",  "model",  "route search", "widening",    "legs",
      "failed legs", "blends", "tracking",     "exact check", "barrier"};
  out << "\nwhere the time goes (% of the summed plan time; \"tracking\" is paper mode's)\n";
  out << std::left << std::setw(24) << "suite" << std::right << std::setw(10) << "ms/map";
  for (const std::string& c : columns) out << std::setw(13) << c;
  out << std::setw(8) << "rest"
      << "\n";
  for (const std::string& label : labels) {
    double total = 0;
    std::map<std::string, double> sums;
    const std::vector<const Outcome*>& these = by_label[label];
    for (const Outcome* o : these) {
      total += o->phase_total_ms;
      for (const hp::PhaseTime& p : o->phases) sums[p.phase] += p.ms;
    }
    if (these.empty() || !(total > 0)) continue;
    out << std::left << std::setw(24) << label << std::right << std::setw(10)
        << fixed(total / static_cast<double>(these.size()), 4);
    double covered = 0;
    for (const std::string& c : columns) {
      covered += sums[c];
      out << std::setw(13) << fixed(100 * sums[c] / total, 1);
    }
    out << std::setw(8) << fixed(100 * (total - covered) / total, 1) << "\n";
  }
}

void print_failure_histogram(std::ostream& out, const std::vector<std::string>& labels,
                             const std::map<std::string, std::vector<const Outcome*>>& by_label) {
  out << "\nFailure reasons (solvable maps not solved; unsolvable maps not reported as "
         "no_path_exists):\n\n";
  bool any = false;
  for (const std::string& label : labels) {
    std::map<std::string, int> histogram;
    for (const Outcome* o : by_label.at(label)) {
      if (!o->failed() && o->defects.empty()) continue;
      std::string key = o->solvable ? o->reason : "unsolvable, reported " + o->reason;
      if (o->success && !o->verified) key = "success failing check_path (DEFECT)";
      ++histogram[key];
    }
    for (const auto& [reason, count] : histogram) {
      out << "  " << label << ": " << reason << " x" << count << "\n";
      any = true;
    }
  }
  if (!any) out << "  none\n";
}

void print_defects(std::ostream& out, const std::vector<Outcome>& outcomes) {
  std::size_t count = 0;
  for (const Outcome& o : outcomes) count += o.defects.empty() ? 0 : 1;
  if (count == 0) {
    out << "\nDefects (wrong answers): none. Every reported path passed check_path().\n";
    return;
  }
  out << "\n!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!\n"
      << "!!! DEFECTS: " << count << " map(s) got a wrong answer\n";
  for (const Outcome& o : outcomes)
    for (const std::string& d : o.defects) out << "!!! " << o.name << ": " << d << "\n";
  out << "!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!\n";
}

/// Defects first, then failures, then the largest length ratios.
void print_worst(std::ostream& out, const std::vector<Outcome>& outcomes, std::size_t count) {
  std::vector<const Outcome*> order;
  for (const Outcome& o : outcomes) order.push_back(&o);
  const auto badness = [](const Outcome* o) {
    if (!o->defects.empty()) return 3e300;
    if (o->failed()) return 2e300;
    return std::isnan(o->ratio) ? 0.0 : o->ratio;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](const Outcome* a, const Outcome* b) { return badness(a) > badness(b); });
  out << "\nWorst " << std::min(count, order.size())
      << " maps (defects, then failures, then the largest length / optimum):\n\n";
  for (std::size_t i = 0; i < order.size() && i < count; ++i) {
    const Outcome& o = *order[i];
    out << "  " << o.name << "  [" << o.description << ", " << o.obstacles << " obstacles]  ";
    if (!o.defects.empty())
      out << "DEFECT: " << o.defects.front();
    else if (o.failed())
      out << (o.solvable ? "not solved: " : "unsolvable, reported ") << o.reason
          << (o.detail.empty() ? "" : " (" + o.detail + ")");
    else if (!o.solvable)
      out << "unsolvable, reported no_path_exists";
    else
      out << "ratio " << fixed(o.ratio, 4) << " (" << fixed(o.length, 4) << " / "
          << fixed(o.optimum, 4) << ")";
    out << ", " << fixed(o.time_ms, 3) << " ms\n";
  }
}

/// Every failure by name (the worst-10 list shows only the first ones), then the largest
/// length ratios among the solved maps (which the failures push out of the worst 10).
void print_failures_and_ratios(std::ostream& out, const std::vector<Outcome>& outcomes,
                               std::size_t ratio_count) {
  std::map<std::string, std::vector<std::string>> failures_by_reason;
  std::size_t failures = 0;
  for (const Outcome& o : outcomes) {
    if (!o.failed() && o.defects.empty()) continue;
    const std::string reason = o.solvable ? o.reason : "unsolvable, reported " + o.reason;
    failures_by_reason[reason].push_back(o.name);
    ++failures;
  }
  out << "\nAll " << failures << " failures, by reason:\n";
  for (const auto& [reason, names] : failures_by_reason) {
    out << "  " << reason << " (" << names.size() << "):";
    for (std::size_t i = 0; i < names.size(); ++i) out << (i % 8 ? " " : "\n    ") << names[i];
    out << "\n";
  }
  std::vector<const Outcome*> solved;
  for (const Outcome& o : outcomes)
    if (o.solved()) solved.push_back(&o);
  std::stable_sort(solved.begin(), solved.end(),
                   [](const Outcome* a, const Outcome* b) { return a->ratio > b->ratio; });
  out << "\nLargest length / optimum among the solved maps:\n";
  for (std::size_t i = 0; i < solved.size() && i < ratio_count; ++i)
    out << "  " << solved[i]->name << "  [" << solved[i]->description << "]  ratio "
        << fixed(solved[i]->ratio, 4) << ", " << solved[i]->legs << " legs, "
        << fixed(solved[i]->time_ms, 3) << " ms\n";
}

std::string csv_field(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_csv(const std::string& path, const std::vector<Outcome>& outcomes,
               const std::vector<std::string>& configuration_of) {
  std::ofstream f(path);
  if (!f) {
    std::cerr << "homotopath_suite_bench: cannot write " << path << "\n";
    return;
  }
  f.precision(10);
  f << "configuration,suite,name,description,obstacles,solvable,optimum,reference_ms,success,"
       "verified,reason,length,ratio,time_ms,wall_ms,legs,attempts,max_turn_deg,"
       "max_join_turn_deg,defects,detail,path_digest,reference_digest\n";
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const Outcome& o = outcomes[i];
    std::string defects;
    for (const std::string& d : o.defects) defects += (defects.empty() ? "" : "; ") + d;
    f << csv_field(configuration_of[i]) << "," << o.suite << "," << o.name << ","
      << csv_field(o.description) << "," << o.obstacles << "," << o.solvable << ","
      << (o.solvable ? o.optimum : -1) << "," << o.reference_ms << "," << o.success << ","
      << o.verified << "," << o.reason << "," << o.length << ","
      << (std::isnan(o.ratio) ? -1 : o.ratio) << "," << o.time_ms << "," << o.wall_ms << ","
      << o.legs << "," << o.attempts << "," << o.max_turn_deg << "," << o.max_join_turn_deg << ","
      << csv_field(defects) << "," << csv_field(o.detail) << "," << o.path_digest << ","
      << o.reference_digest << "\n";
  }
}

struct Arguments {
  std::vector<std::string> suites;
  std::size_t limit = 0;  ///< 0: every map
  double time_limit_s = 1;
  int repeat = 5;  ///< plans per map; its times are the median
  hp::PlannerMode mode = hp::PlannerMode::automatic;
  std::string csv;
  bool compare_paper = false;
  bool verbose = false;
  std::string export_directory;            ///< write the maps as map files here instead of planning
  std::vector<std::uint64_t> variants{0};  ///< suite_map() variants: 0 is the suite itself
};

void usage(std::ostream& out) {
  out << "usage: homotopath_suite_bench [--suite NAME]... [--limit N] [--time-limit S] [--repeat "
         "N]\n"
         "                              [--mode auto|paper] [--csv FILE] [--compare-paper]\n"
         "                              [--variants A-B] [--verbose] [--list]\n"
         "  --suite NAME     only this suite (repeatable); default: every suite\n"
         "  --limit N        only the first N maps of each suite\n"
         "  --time-limit S   plan() budget per map in seconds (default 1)\n"
         "  --repeat N       plan each map N times, keep the median times (default 5)\n"
         "  --mode M         auto (default parameters) or paper (PlannerParameters::paper_mode())\n"
         "  --csv FILE       one row per map and configuration\n"
         "  --compare-paper  on paper-random: auto mode against the paper's step control,\n"
         "                   eq. 37 variable radius and fixed r0, on the maps as generated and\n"
         "                   with the paper's protocol (no bounds, p = 1e-3 on every circle)\n"
         "  --variants A-B   held-out maps: variants A to B of every map (the same generators,\n"
         "                   other seeds; 0 is the suite itself, the default)\n"
         "  --verbose        one line per map\n"
         "  --export-json D  write the selected maps as map files D/NAME.json (for\n"
         "                   `homotopath plan D/NAME.json`) and plan nothing\n"
         "  --list           print the suites and their sizes\n";
}

bool parse(int argc, char** argv, Arguments& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--suite")
      a.suites.push_back(value());
    else if (arg == "--limit")
      a.limit = std::stoul(value());
    else if (arg == "--time-limit")
      a.time_limit_s = std::stod(value());
    else if (arg == "--repeat") {
      a.repeat = std::stoi(value());
      if (a.repeat < 1) throw std::invalid_argument("--repeat needs N >= 1");
    } else if (arg == "--csv")
      a.csv = value();
    else if (arg == "--compare-paper")
      a.compare_paper = true;
    else if (arg == "--export-json")
      a.export_directory = value();
    else if (arg == "--verbose")
      a.verbose = true;
    else if (arg == "--variants") {
      const std::string v = value();
      const std::size_t dash = v.find('-');
      const std::uint64_t first = std::stoull(v.substr(0, dash));
      const std::uint64_t last =
          dash == std::string::npos ? first : std::stoull(v.substr(dash + 1));
      if (last < first) throw std::invalid_argument("--variants A-B needs A <= B");
      a.variants.clear();
      for (std::uint64_t k = first; k <= last; ++k) a.variants.push_back(k);
    } else if (arg == "--mode") {
      const std::string m = value();
      if (m == "auto")
        a.mode = hp::PlannerMode::automatic;
      else if (m == "paper")
        a.mode = hp::PlannerMode::paper;
      else
        throw std::invalid_argument("--mode must be auto or paper");
    } else if (arg == "--list") {
      for (const std::string& s : hp::suite_names())
        std::cout << s << " " << hp::suite_size(s) << "\n";
      std::exit(0);
    } else if (arg == "--help" || arg == "-h") {
      usage(std::cout);
      std::exit(0);
    } else {
      throw std::invalid_argument("unknown argument " + arg);
    }
  }
  if (a.suites.empty())
    a.suites = a.compare_paper ? std::vector<std::string>{"paper-random"} : hp::suite_names();
  for (const std::string& s : a.suites) hp::suite_size(s);  // throws for an unknown suite
  return true;
}

/// Bitwise equality of the geometry (name and repulsions aside).
bool same_problem(const hp::Problem& a, const hp::Problem& b) {
  const auto same = [](hp::Vec2d p, hp::Vec2d q) { return p.x == q.x && p.y == q.y; };
  if (!same(a.start, b.start) || !same(a.goal, b.goal) || a.robot_radius != b.robot_radius ||
      a.bounds.has_value() != b.bounds.has_value() || a.obstacles.size() != b.obstacles.size())
    return false;
  if (a.bounds && (!same(a.bounds->min, b.bounds->min) || !same(a.bounds->max, b.bounds->max)))
    return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const hp::Obstacle &o = a.obstacles[i], &q = b.obstacles[i];
    if (o.shape != q.shape || !same(o.center, q.center) ||
        (o.shape == hp::ObstacleShape::circle
             ? o.radius != q.radius
             : !same(o.size, q.size) || o.angle_deg != q.angle_deg))
      return false;
  }
  return true;
}

/// Writes each map as a map file (no planner settings: auto mode) and reads it back, so
/// that an exported map is known to be the generated one.
int export_maps(const std::vector<hp::SuiteMap>& maps, const std::string& directory) {
  std::filesystem::create_directories(directory);
  for (const hp::SuiteMap& m : maps) {
    const std::string path = (std::filesystem::path(directory) / (m.name + ".json")).string();
    const std::string json = hp::io::map_to_json(m.problem);
    std::ofstream(path) << json;
    if (!same_problem(hp::io::read_map_file(path).problem, m.problem)) {
      std::cerr << "homotopath_suite_bench: " << path << " does not read back as generated\n";
      return 1;
    }
  }
  std::cout << "wrote " << maps.size() << " map files to " << directory << "\n";
  return 0;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    parse(argc, argv, args);
  } catch (const std::exception& e) {
    std::cerr << "homotopath_suite_bench: " << e.what() << "\n";
    usage(std::cerr);
    return 64;
  }

  std::vector<Configuration> configurations;
  if (args.compare_paper) {
    hp::PlannerParameters variable = hp::PlannerParameters::paper_mode();
    hp::PlannerParameters fixed_radius = hp::PlannerParameters::paper_mode();
    fixed_radius.variable_radius = false;
    configurations = {{"auto", hp::PlannerParameters{}, false},
                      {"paper, eq. 37 variable radius", variable, false},
                      {"paper, fixed radius r0", fixed_radius, false},
                      {"paper, eq. 37, paper protocol", variable, true},
                      {"paper, fixed r0, paper protocol", fixed_radius, true}};
  } else {
    hp::PlannerParameters k = args.mode == hp::PlannerMode::paper
                                  ? hp::PlannerParameters::paper_mode()
                                  : hp::PlannerParameters{};
    configurations = {{hp::to_string(k.mode), k, false}};
  }

  std::vector<hp::SuiteMap> maps;
  for (const std::string& s : args.suites) {
    const std::size_t n = args.limit ? std::min(args.limit, hp::suite_size(s)) : hp::suite_size(s);
    for (const std::uint64_t variant : args.variants)
      for (std::size_t i = 0; i < n; ++i) maps.push_back(hp::suite_map(s, i, variant));
  }

  if (!args.export_directory.empty()) return export_maps(maps, args.export_directory);

  std::ostream& out = std::cout;
  out << "# homotopath_suite_bench\n\ncommand:";
  for (int i = 0; i < argc; ++i) out << " " << argv[i];
  out << "\ndate: " << utc_now() << "\ntime limit per plan: " << args.time_limit_s
      << " s; times are PlanResult::stats.time_ms (steady clock), each map's median of "
      << args.repeat << " plans, over every map of a row\n"
      << "configurations:";
  for (const Configuration& c : configurations) out << " [" << c.label << "]";
  out << "\n\n";
  out.flush();

  std::vector<Outcome> outcomes;
  std::vector<std::string> configuration_of;
  const auto run_begin = Clock::now();
  hp::bench::ProgressBar progress(configurations.size() * maps.size(), "maps");
  for (const Configuration& c : configurations) {
    for (const hp::SuiteMap& m : maps) {
      outcomes.push_back(run_one(m, c, args.time_limit_s, args.repeat));
      progress.advance();
      configuration_of.push_back(c.label);
      const Outcome& o = outcomes.back();
      if (args.verbose || !o.defects.empty()) progress.clear();
      if (args.verbose)
        std::cerr << c.label << " " << o.name << ": " << (o.solvable ? "solvable" : "unsolvable")
                  << ", " << o.reason << (o.verified ? " verified" : "") << ", ratio "
                  << fixed(o.ratio, 4) << ", " << fixed(o.time_ms, 3) << " ms (reference "
                  << fixed(o.reference_ms, 3) << " ms)\n";
      for (const std::string& d : o.defects)
        std::cerr << "!!! DEFECT " << c.label << " " << o.name << ": " << d << "\n";
    }
  }
  progress.clear();
  const double total_s = ms_since(run_begin) / 1000;

  // Rows: per suite for a single configuration, per configuration when comparing.
  std::vector<std::string> labels;
  std::map<std::string, std::vector<const Outcome*>> by_label;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const std::string label = args.compare_paper ? configuration_of[i] : outcomes[i].suite;
    if (!by_label.count(label)) labels.push_back(label);
    by_label[label].push_back(&outcomes[i]);
  }
  print_table_header(out, args.compare_paper ? "paper-random: configuration" : "suite");
  for (const std::string& label : labels) print_table_row(out, summarise(label, by_label[label]));
  if (!args.compare_paper && labels.size() > 1) {
    std::vector<const Outcome*> all;
    for (const Outcome& o : outcomes) all.push_back(&o);
    print_table_row(out, summarise("all", all));
  }
  if (!args.compare_paper) {
    // The time target is for 200 circles: the largest maps of the paper's protocol.
    std::vector<const Outcome*> largest;
    for (const Outcome& o : outcomes)
      if (o.suite == "paper-random" && o.obstacles >= 181) largest.push_back(&o);
    if (!largest.empty()) print_table_row(out, summarise("paper-random, 181-200 circles", largest));
    // Auto mode starts with the same exact shortest path the reference computes: the
    // reference's time is the route's share of the plan.
    std::vector<double> route_ms;
    for (const Outcome* o : largest) route_ms.push_back(o->reference_ms);
    if (!largest.empty())
      out << "\npaper-random, 181-200 circles: shortest_path() median "
          << fixed(median(route_ms), 3) << " ms, max " << fixed(maximum(route_ms), 3)
          << " ms (auto mode's first step)\n";
  }
  out << "\nsuccess = solved / solvable (solved: success and check_path() ok); no_path_exists ="
         " unsolvable maps so reported; ratio = path length / reference optimum over solved"
         " maps; p95 is nearest-rank.\n";

  print_phase_table(out, labels, by_label);
  print_failure_histogram(out, labels, by_label);
  print_defects(out, outcomes);
  if (args.compare_paper) {
    for (const Configuration& c : configurations) {
      std::vector<Outcome> these;
      for (std::size_t i = 0; i < outcomes.size(); ++i)
        if (configuration_of[i] == c.label) these.push_back(outcomes[i]);
      out << "\n[" << c.label << "]";
      print_worst(out, these, 10);
      print_failures_and_ratios(out, these, 5);
    }
  } else {
    print_worst(out, outcomes, 10);
    print_failures_and_ratios(out, outcomes, 10);
  }

  for (const Configuration& c : configurations) {
    std::vector<double> turns, join_turns;
    const Outcome* sharpest = nullptr;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      const Outcome& o = outcomes[i];
      if (configuration_of[i] != c.label || !o.verified) continue;
      turns.push_back(o.max_turn_deg);
      if (o.legs > 1) join_turns.push_back(o.max_join_turn_deg);
      if (!sharpest || o.max_turn_deg > sharpest->max_turn_deg) sharpest = &o;
    }
    if (!sharpest) continue;
    out << "\n[" << c.label << "] largest turn between consecutive path segments, per solved "
        << "map: median " << fixed(median(turns), 1) << " deg, p95 "
        << fixed(percentile(turns, 95), 1) << " deg, max " << fixed(maximum(turns), 1) << " deg ("
        << sharpest->name << ")";
    if (!join_turns.empty())
      out << "\n[" << c.label << "] largest turn at a join of two legs, per map of several legs ("
          << join_turns.size() << "): median " << fixed(median(join_turns), 1) << " deg, p95 "
          << fixed(percentile(join_turns, 95), 1) << " deg, max " << fixed(maximum(join_turns), 1)
          << " deg";
  }
  out << "\n";

  std::vector<double> reference_ms;
  for (const Outcome& o : outcomes) reference_ms.push_back(o.reference_ms);
  out << "\nreference shortest_path(): median " << fixed(median(reference_ms), 3) << " ms, p95 "
      << fixed(percentile(reference_ms, 95), 3) << " ms, max " << fixed(maximum(reference_ms), 3)
      << " ms; whole run " << fixed(total_s, 1) << " s\n";

  if (!args.csv.empty()) write_csv(args.csv, outcomes, configuration_of);
  for (const Outcome& o : outcomes)
    if (!o.defects.empty()) return 2;  // a wrong answer fails the run
  return 0;
}
