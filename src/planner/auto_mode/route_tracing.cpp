// Auto mode's plan as a whole: the routes tried (the exact shortest path, widened; then
// a route with clearance everywhere), each traced leg by leg. A route is split into
// legs where it bends, where a leg detours or is crowded, and where a leg fails (an
// intermediate target); the legs' curves are then joined with blends
// (docs/auto-mode.md, §§ 1, 5 and 7).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "geometry/barrier_search.hpp"
#include "geometry/scratch_paths.hpp"
#include "homotopath/barrier.hpp"
#include "planner/auto_mode/auto_planner.hpp"
#include "planner/auto_mode/route_clearance.hpp"

namespace homotopath::auto_mode {

namespace {

// A second route is tried only when it is at most this much longer than the shortest
// path: a longer one would make a path far from the shortest.
constexpr double kSecondRouteLength = 1.25;
// The last route's clearance, normalised (a map's box is the unit square).
constexpr double kHairline = 1e-6;

// Legs split this many times are not split again (their budget is the widest).
constexpr int kMaxSplitDepth = 8;
// The depth of a chord leg: one segment of the route of a leg that failed at
// kMaxSplitDepth, traced as the homotopy of the empty field (trace_leg_of_route()).
constexpr int kChordDepth = kMaxSplitDepth + 1;

// A leg with more obstacles than this within its length budget is split before it is
// traced: crowded legs often fail (3 of 76 legs with more than 64 obstacles reached
// their target), a failed leg is the costliest part of a plan, and the fit is cubic in
// the obstacles. Larger limits give longer paths with larger turns, and slower plans,
// with the same maps solved (docs/auto-mode.md, § 5).
constexpr std::size_t kMaxLegObstacles = 8;

// A leg's trace stops after this many steps (most take 15-40) when there is a fallback:
// a split, or for a straight stretch the weak field. A curve that creeps along an
// obstacle at a tiny radius costs more than the fallback; a smaller cap changes more
// paths for no gain (docs/auto-mode.md, § 5, "Step cap").
constexpr long kStepsBeforeFallback = 400;

// A leg whose route is this many times as long as its chord is split before it is
// traced, as it would be after failing: such legs seldom reach their target (28 of 757
// attempts over the suite and held-out maps), and their failures take a tenth of all
// tracking steps (docs/auto-mode.md, § 5).
constexpr double kMostRouteDetour = 1.5;

// On a large map the route's room is at most what lengthens it by about this fraction:
// pushing a route that turns by theta round an obstacle out by t adds about theta t, and
// the shortest route through a dense field turns by hundreds of radians. 10^5 random
// circles: the default room made the route 2.5 times as long and the path 1.81 times
// the shortest; with this cap 1.03 (0.05 gave 1.12, 0.02 1.06; docs/benchmarks.md,
// "Scaling and the time budget", has the other sizes and seeds).
constexpr double kLargeMapRouteGrowth = 0.005;

// The route's total turning: the sum of the absolute angles at its inner vertices.
double total_turning(const std::vector<Vec2d>& route) {
  double turning = 0;
  for (std::size_t i = 1; i + 1 < route.size(); ++i) {
    const Vec2d a = route[i] - route[i - 1], b = route[i + 1] - route[i];
    turning += std::fabs(std::atan2(a.x * b.y - a.y * b.x, dot(a, b)));
  }
  return turning;
}

// A stretch of the route still to trace, and how many splits made it.
struct PendingLeg {
  Polyline route;
  int depth = 0;
};
// Legs to trace, the next one at the back.
using LegQueue = ScratchVector<PendingLeg>;

// Puts the leg's two halves first in line: split at route vertex `corner`, or when that
// is 0 at the middle of the route (an intermediate target).
void split_leg(LegQueue& todo, const PendingLeg& leg, std::size_t corner) {
  if (corner > 0) {
    const auto at = leg.route.begin() + static_cast<long>(corner);
    todo.push_back({{at, leg.route.end()}, leg.depth + 1});
    todo.push_back({{leg.route.begin(), at + 1}, leg.depth + 1});
    return;
  }
  std::size_t before = 0;
  const Vec2d mid = point_at_fraction(leg.route, 0.5, before);
  PendingLeg first{{leg.route.begin(), leg.route.begin() + static_cast<long>(before) + 1},
                   leg.depth + 1};
  first.route.push_back(mid);
  PendingLeg second{{mid}, leg.depth + 1};
  second.route.insert(second.route.end(), leg.route.begin() + static_cast<long>(before) + 1,
                      leg.route.end());
  todo.push_back(std::move(second));
  todo.push_back(std::move(first));
}

// Splits a leg that one curve seldom follows before it is traced; false when the leg is
// to be traced. A whole route that strays from its chord (by more than a tenth of it, at
// a vertex in its middle 70 %) is split there: both halves are nearer straight. Only the
// whole route: splitting deeper legs so is faster but loses a suite map
// (docs/auto-mode.md, § 5). A leg whose route detours (kMostRouteDetour) is split at its
// middle.
bool split_before_tracing(LegQueue& todo, const PendingLeg& leg) {
  if (leg.depth == 0) {
    const std::size_t corner = farthest_from_chord(leg.route);
    if (corner > 0) {
      split_leg(todo, leg, corner);
      return true;
    }
  }
  if (path_length(leg.route) > kMostRouteDetour * norm(leg.route.back() - leg.route.front())) {
    split_leg(todo, leg, 0);
    return true;
  }
  return false;
}

}  // namespace

void AutoPlanner::run() {
  std::vector<PhaseTime>& phases = result_.stats.phases;
  // On a large map a missing path costs the route search its whole graph (10^5 random
  // circles walled off: 17 s and 521 MB); a barrier, when there is one, is found in
  // about 1 microsecond per obstacle and is the certificate the answer carries anyway.
  // The barrier phase: stopped at the deadline when `stop` is set.
  const auto search_barrier = [&](const std::function<bool()>& stop, bool& stopped) {
    const auto barrier_start = Clock::now();
    Barrier barrier = detail::find_barrier(problem_, stop, stopped);
    detail::add_phase_time(phases, "barrier", barrier_start);
    return barrier;
  };
  bool stopped = false;
  const bool large_map = problem_.obstacles.size() > kLargeMapObstacles;
  if (large_map) {
    Barrier barrier = search_barrier([this] { return out_of_time(); }, stopped);
    if (stopped) {
      report_time_limit("barrier", "before the search for a wall of obstacles ended");
      return;
    }
    if (!barrier.empty()) {
      report_no_path(std::move(barrier));
      return;
    }
  }
  ShortestPathOptions exact_options;
  // On a large map the shortest route's proof costs most of the plan (10^5 random
  // circles: 587k graph nodes for a route 2 % longer than the straight line); a weighted
  // A* finds one at most w times as long with far fewer (40k at w = 1.05). Whether a
  // route exists is decided all the same.
  if (large_map) exact_options.heuristic_weight = parameters_.large_map_route_weight;
  exact_options.deadline = deadline_.at();
  if (deadline_.stop()) exact_options.should_stop = *deadline_.stop();
  // The route search decides whether a path exists at all.
  auto phase_start = Clock::now();
  const ShortestPath exact = shortest_path(problem_, exact_options);
  phase_start = detail::add_phase_time(phases, "route search", phase_start);
  if (exact.timed_out) {
    report_time_limit("route search", "before a route was known");
    return;
  }
  if (!exact.exists) {
    // A large map's barrier search found none above; a small map's runs to its end.
    report_no_path(large_map ? Barrier{} : search_barrier({}, stopped));
    return;
  }
  // Its polyline hugs the obstacles; the legs want room, `clearance` where the free
  // space has it. The route must also keep out of the rectangles' models, which stick
  // out of the inflated rectangles, most at the corners of thin walls: 1.5 times
  // the largest protrusion.
  const double clearance = parameters_.clearance / normalisation_.scale;  // world units
  const double floor = 1.5 * model_protrusion_;
  double room = std::max(clearance, floor);
  if (large_map) {
    const double turning = total_turning(exact.polyline);
    if (turning > 0)
      room = std::max(floor, std::min(room, kLargeMapRouteGrowth * exact.length / turning));
  }
  const std::vector<Vec2d> widened = widen_route(problem_, exact.polyline, room, deadline_);
  detail::add_phase_time(phases, "widening", phase_start);
  if (out_of_time()) {
    report_time_limit("widening", "the route was found and widened");
    return;
  }
  const bool traced = trace_route(widened, "exact route, widened");
  if (traced || result_.reason == PlanReason::time_limit) return;
  trace_route_with_clearance(exact_options, exact.length, room, floor);
}

void AutoPlanner::report_time_limit(const char* phase, const std::string& what) {
  result_.reason = PlanReason::time_limit;
  result_.detail = detail::out_of_time(phase, what);
}

void AutoPlanner::report_no_path(Barrier barrier) {
  result_.reason = PlanReason::no_path_exists;
  result_.barrier = std::move(barrier);
  result_.detail = result_.barrier.empty()
                       ? "the free space does not connect start and goal (the shortest path "
                         "search found none, but no barrier of overlapping obstacles was found)"
                       : "the free space does not connect start and goal: " +
                             std::to_string(result_.barrier.size()) +
                             " overlapping shapes wall one off from the other (barrier)";
}

// The second try: the shortest route that keeps `room` (or a quarter or a twentieth of
// it, never less than `floor`) everywhere, when one exists and is not much longer: it
// may take another gap, with more room on both sides. The last try keeps only a hair's
// breadth, kHairline of the map, whatever its length: the route search lets a path touch
// an obstacle within its tolerance, and a route through a gap exactly as wide as the
// robot touches both sides, which the exact check refuses (on occupancy grids such gaps
// are common: a robot of radius 0.25 m between cells 0.5 m apart).
void AutoPlanner::trace_route_with_clearance(const ShortestPathOptions& exact_options,
                                             double exact_length, double room, double floor) {
  std::vector<PhaseTime>& phases = result_.stats.phases;
  const double hairline = kHairline / normalisation_.scale;  // world units
  double last = -1;
  for (const double fraction : {1.0, 0.25, 0.05, 0.0}) {
    const double clearance = fraction > 0 ? std::max(room * fraction, floor) : hairline;
    if (out_of_time()) {
      report_time_limit("route search", "the first route failed");
      return;
    }
    if (fraction > 0 ? clearance == last : hairline >= last) continue;
    last = clearance;
    ShortestPathOptions search = exact_options;
    search.extra_clearance = clearance;
    const auto phase_start = Clock::now();
    const ShortestPath wide = shortest_path(problem_, search);
    detail::add_phase_time(phases, "route search", phase_start);
    if (wide.timed_out) {
      report_time_limit("route search", "the first route failed; searching a route with clearance");
      return;
    }
    if (!wide.exists || (fraction > 0 && wide.length > kSecondRouteLength * exact_length)) continue;
    if (fraction > 0) {
      trace_route(wide.polyline, "route with clearance " + std::to_string(clearance));
      return;
    }
    // The hair's-breadth route hugs the obstacles as the first did: widened likewise.
    const auto widen_start = Clock::now();
    const std::vector<Vec2d> widened = widen_route(problem_, wide.polyline, room, deadline_);
    detail::add_phase_time(phases, "widening", widen_start);
    if (out_of_time()) {
      report_time_limit("widening", "the route with a hair's breadth of clearance was widened");
      return;
    }
    trace_route(widened, "route with clearance " + std::to_string(clearance) + ", widened");
    return;
  }
}

// Traces `route` leg by leg; on success fills the result's path. A whole route that
// bends is split first at its corner; legs that fail are split at the middle of their
// route (an intermediate target). The time goes to the phases "legs" (legs that reached
// their target and passed the exact check), "failed legs" and "blends" (the joins); the
// splitting of a route is charged to the leg traced after it.
bool AutoPlanner::trace_route(const std::vector<Vec2d>& route, const std::string& what) {
  std::vector<PhaseTime>& phases = result_.stats.phases;
  auto phase_start = Clock::now();
  LegQueue todo;
  todo.push_back({Polyline(route.begin(), route.end()), 0});
  ScratchVector<LegOutcome> done;
  while (!todo.empty()) {
    if (out_of_time()) {
      report_time_limit("tracking", what + ": after " + std::to_string(done.size()) + " legs");
      return false;
    }
    PendingLeg leg = std::move(todo.back());
    todo.pop_back();
    const bool splittable = leg.depth < kMaxSplitDepth && leg.route.size() > 2;
    if (splittable && split_before_tracing(todo, leg)) continue;
    std::optional<LegOutcome> traced = trace_leg_of_route(leg.route, leg.depth, splittable);
    if (!traced) {  // too crowded to trace
      split_leg(todo, leg, 0);
      continue;
    }
    count_attempt(what, done.size(), leg.depth, *traced);
    // success: the curve reached the target and passed the exact check.
    phase_start = detail::add_phase_time(
        phases, traced->status == TrackStatus::success ? "legs" : "failed legs", phase_start);
    if (traced->status == TrackStatus::success) {
      done.push_back(std::move(*traced));
      continue;
    }
    if (leg.depth == kMaxSplitDepth) {
      // The route's segments, last first on the stack so the first is traced next.
      for (std::size_t i = leg.route.size() - 1; i > 0; --i)
        todo.push_back({Polyline{leg.route[i - 1], leg.route[i]}, kChordDepth});
      continue;
    }
    if (!splittable) {
      report_leg_failure(what, done.size(), leg.depth, *traced);
      return false;
    }
    split_leg(todo, leg, 0);
  }
  join_legs(done);
  detail::add_phase_time(phases, "blends", phase_start);
  return true;
}

std::optional<LegOutcome> AutoPlanner::trace_leg_of_route(const Polyline& route, int depth,
                                                          bool splittable) const {
  const bool straight = route.size() <= 2;
  if (depth == kChordDepth) {
    // No field fitted to the route follows it here (a passage narrower than the models
    // of the obstacles beside it). The homotopy of the empty field (W = 0) is the line
    // L1, which in the leg frame runs through the start: its curve is the segment
    // itself, from lambda 0 to 1, taken exactly rather than traced (a trace would leave
    // it by the corrector's tolerance, and the route may pass that close to an
    // obstacle). The exact check still decides.
    LegOutcome outcome;
    outcome.status = TrackStatus::success;
    outcome.path = route;
    outcome.lambda = ScratchVector<double>{0.0, 1.0};
    passes_exact_check(outcome);
    return outcome;
  }
  // Legs that may still be split must stay close to the route's length; the
  // last ones may wander more.
  const double detour = depth < kMaxSplitDepth ? 1.08 : 3.0;
  Leg leg = make_leg(route, detour,
                     splittable ? kMaxLegObstacles : std::numeric_limits<std::size_t>::max());
  if (splittable && leg.obstacles.size() > kMaxLegObstacles) return std::nullopt;
  if (splittable || straight) leg.max_steps = kStepsBeforeFallback;
  LegOutcome outcome = choose_repulsions_and_track(leg, false);
  if (!passes_exact_check(outcome) && straight) {
    // A straight stretch of the route: a weak field keeps the curve on it.
    outcome = choose_repulsions_and_track(make_leg(route, 3.0), true);
    passes_exact_check(outcome);
  }
  return outcome;
}

bool AutoPlanner::passes_exact_check(LegOutcome& outcome) const {
  if (outcome.status != TrackStatus::success) return false;
  if (near_path().path_is_clear(outcome.path)) return true;
  outcome.status = TrackStatus::collision;
  return false;
}

// Notes the attempt and adds its tracking counts to the plan's.
void AutoPlanner::count_attempt(const std::string& what, std::size_t legs_done, int depth,
                                const LegOutcome& outcome) {
  const bool reached = outcome.status == TrackStatus::success;
  note(what + ": leg " + std::to_string(legs_done) + " depth " + std::to_string(depth),
       reached ? PlanReason::goal_reached : reason_for(outcome.status), outcome.stats);
  result_.stats.steps += outcome.stats.steps;
  result_.stats.newton_iterations += outcome.stats.newton_iterations;
  result_.stats.reversals += outcome.stats.reversals;
  result_.stats.rotations += outcome.stats.rotations;
}

// A leg that cannot be split failed: the plan fails with its reason and its curve.
void AutoPlanner::report_leg_failure(const std::string& what, std::size_t legs_done, int depth,
                                     const LegOutcome& outcome) {
  result_.reason = reason_for(outcome.status);
  result_.detail =
      outcome.status == TrackStatus::time_limit
          ? detail::out_of_time("tracking", what + ": in leg " + std::to_string(legs_done))
          : what + ": a leg failed after " + std::to_string(depth) + " splits";
  result_.path.assign(outcome.path.begin(), outcome.path.end());
  result_.lambda.assign(outcome.lambda.begin(), outcome.lambda.end());
}

// Joins the legs into the result's path, each corner at a shared target rounded off.
void AutoPlanner::join_legs(ScratchVector<LegOutcome>& legs) {
  for (std::size_t i = 1; i < legs.size(); ++i) smooth_join(legs[i - 1], legs[i]);
  result_.path.clear();
  result_.lambda.clear();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::size_t skip = i == 0 ? 0 : 1;  // the shared target
    result_.path.insert(result_.path.end(), legs[i].path.begin() + static_cast<long>(skip),
                        legs[i].path.end());
    result_.lambda.insert(result_.lambda.end(), legs[i].lambda.begin() + static_cast<long>(skip),
                          legs[i].lambda.end());
  }
  result_.path.front() = problem_.start;
  result_.path.back() = problem_.goal;
  result_.legs = static_cast<long>(legs.size());
  result_.reason = PlanReason::goal_reached;
  result_.detail.clear();
}

void AutoPlanner::note(const std::string& what, PlanReason reason, const PlanStats& stats) {
  PlanAttempt attempt;
  attempt.what = what;
  attempt.reason = reason;
  attempt.steps = stats.steps;
  attempt.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - begin_).count();
  result_.attempts.push_back(attempt);
}

}  // namespace homotopath::auto_mode
