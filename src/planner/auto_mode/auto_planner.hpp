// Internal to auto mode: AutoPlanner, the state of one plan in auto mode. Its member
// functions live in the files of their job:
//   route_tracing.cpp  run(): the routes tried; trace_route(): legs, splits and joining;
//   leg.cpp            make_leg(): a leg's frame, its obstacle models and route samples;
//   repulsions.cpp     choose_repulsions(), fit_repulsions(): the p_i of eqs. 12, 13;
//   leg_tracking.cpp   the tracker's options and the tracking of a leg's curve;
//   blends.cpp         smooth_join(): a Bezier blend where two legs meet;
//   auto_planner.cpp   the construction and plan_auto_mode() (strategy.hpp).
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "geometry/box_grid.hpp"
#include "geometry/path_check_near.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/sphere_tracker.hpp"
#include "planner/auto_mode/leg.hpp"
#include "planner/strategy.hpp"

namespace homotopath::auto_mode {

using Clock = std::chrono::steady_clock;

class AutoPlanner {
 public:
  AutoPlanner(const detail::PlanContext& context, PlanResult& result);

  // Plans: writes the result's path, reason, detail, attempts, legs and stats.
  void run();

 private:
  // route_tracing.cpp
  void report_time_limit(const char* phase, const std::string& what);
  // no_path_exists, with the barrier found (or none).
  void report_no_path(Barrier barrier);
  // The shortest route that keeps a clearance everywhere, traced when it is not much
  // longer than the exact shortest path (of `exact_length`).
  void trace_route_with_clearance(const ShortestPathOptions& exact_options, double exact_length,
                                  double room, double floor);
  bool trace_route(const std::vector<Vec2d>& route, const std::string& what);
  // The leg of `route` traced (a straight one that fails: again, in a weak field), or
  // nothing when it holds too many obstacles to be traced unsplit.
  std::optional<LegOutcome> trace_leg_of_route(const Polyline& route, int depth,
                                               bool splittable) const;
  // True when the leg reached its target and its path passes the exact check; a path
  // that fails the check turns the status into collision.
  bool passes_exact_check(LegOutcome& outcome) const;
  void count_attempt(const std::string& what, std::size_t legs_done, int depth,
                     const LegOutcome& outcome);
  void report_leg_failure(const std::string& what, std::size_t legs_done, int depth,
                          const LegOutcome& outcome);
  void join_legs(ScratchVector<LegOutcome>& legs);
  void note(const std::string& what, PlanReason reason, const PlanStats& stats);

  // leg.cpp
  Leg make_leg(const Polyline& route, double detour,
               std::size_t most_obstacles = std::numeric_limits<std::size_t>::max()) const;
  // Adds the models a curve within the leg's length budget may reach; false when it
  // stopped at more than `most_obstacles`.
  bool add_leg_obstacles(Leg& leg, std::size_t most_obstacles) const;
  // The models a leg's ellipse of foci a and b (world) and length sum `reach` may
  // touch, ascending (model_candidates_), when the map has a grid.
  void leg_candidates(Vec2d a, Vec2d b, double reach) const;

  // repulsions.cpp
  ScratchVector<double> choose_repulsions(const Leg& leg, bool weak) const;
  void fit_repulsions(const Leg& leg, const Polyline& near, const ScratchVector<double>& gap,
                      const ScratchVector<double>& sign, ScratchVector<char>& active,
                      ScratchVector<double>& repulsions) const;

  // leg_tracking.cpp
  static TrackerOptions<double> leg_tracker_options(const PlannerParameters& parameters);
  LegOutcome choose_repulsions_and_track(const Leg& leg, bool weak) const;
  LegOutcome track_leg(const Leg& leg, const ScratchVector<double>& repulsions) const;
  // The bounds in the leg frame (the box of their corners), or no bounds.
  Workspace<double> leg_workspace(const Leg& leg) const;
  TrackStatus follow_leg_curve(SphereTracker<double>& tracker, const Leg& leg,
                               const ScratchVector<PreparedObstacle>& unheld,
                               LegOutcome& outcome) const;

  // blends.cpp
  void smooth_join(LegOutcome& before, LegOutcome& after) const;

  bool out_of_time() const { return deadline_.passed(); }
  // The legs' and joins' collision tests among the obstacles near them (a large map).
  detail::NearPathChecks& near_path() const;

  const Problem& problem_;
  const PlannerParameters& parameters_;
  const PlanOptions& options_;
  const double model_protrusion_;
  const std::vector<ModelObstacle>& model_;
  const Normalisation& normalisation_;
  PlanResult& result_;
  Clock::time_point begin_;
  const detail::Deadline& deadline_;
  const TrackerOptions<double> leg_tracker_options_;
  mutable std::optional<detail::NearPathChecks> near_path_;
  mutable BoxGrid model_grid_;
  mutable ScratchVector<AxisBox> model_boxes_;
  mutable ScratchVector<std::uint32_t> model_candidates_;
};

}  // namespace homotopath::auto_mode
