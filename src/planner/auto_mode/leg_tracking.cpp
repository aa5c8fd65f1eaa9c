// Tracking a leg's homotopy curve (eqs. 9-13 in the leg frame, A = (0, 0), B = (1, 1))
// with the spherical tracker's adaptive step control: the chord rule, the turn limit
// and a corrector that gives up early (docs/auto-mode.md, § 4). The curve is cut off
// when it is sure to exceed the leg's length budget, and its chords are checked against
// the rectangles whose models the leg shrank.
#include <algorithm>

#include "homotopath/obstacle_store.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/trace.hpp"
#include "planner/auto_mode/auto_planner.hpp"

namespace homotopath::auto_mode {

namespace {

// A traced point whose chord turns more than this (degrees) from the last chord is
// tried again at half the radius (TrackerOptions::max_turn_deg). With the largest radius
// below, the turn limit shortens chords only where the curve bends: paths turn little
// and straight stretches still take few steps (a 30-degree limit with a radius of 0.05
// takes up to twice the steps and turns nearly twice as much: docs/auto-mode.md, § 4,
// "Why 0.2 and 15°").
constexpr double kMaxTurnDeg = 15;

// The largest sphere radius in the leg frame (the leg is sqrt 2 long): the turn
// limit and the clearance bound shorten the chords where the curve bends or nears
// an obstacle, so straight stretches take a few long chords.
constexpr double kMaxRadius = 0.2;

// Adds the leg's obstacles to its field, each with its repulsion.
void add_to_field(ObstacleField<double>& field, const ScratchVector<LegObstacle>& obstacles,
                  const ScratchVector<double>& repulsions) {
  for (std::size_t j = 0; j < obstacles.size(); ++j) {
    const LegObstacle& o = obstacles[j];
    if (o.circle)
      field.add_circle(o.center.x, o.center.y, o.radius, repulsions[j]);
    else
      field.add_super_ellipse(o.center.x, o.center.y, o.alpha, o.beta, o.cos_psi, o.sin_psi,
                              repulsions[j]);
  }
}

// The obstacles whose models do not hold them: each chord is checked against their
// true shapes as it is accepted, so that a curve that cuts one stops there rather
// than at B (paper-indoor-2: at chord 9 of 55). The others cannot be cut: the
// chord rule keeps the chords off their models (the whole leg is checked anyway).
ScratchVector<PreparedObstacle> unheld_obstacles(const Problem& problem, const Leg& leg) {
  ScratchVector<PreparedObstacle> unheld;
  for (const LegObstacle& o : leg.obstacles)
    if (!o.holds_obstacle) unheld.emplace_back(problem.obstacles[o.index]);
  return unheld;
}

}  // namespace

// Adaptive steps with the chord rule, the turn limit and a corrector that gives up
// early, at auto mode's own values; of the parameters only r0, theta (eq. 34), the
// reversal angle (eq. 28) and the step budget.
TrackerOptions<double> AutoPlanner::leg_tracker_options(const PlannerParameters& parameters) {
  TrackerOptions<double> tracker;
  tracker.step_control = StepControl::adaptive;
  tracker.r0 = parameters.r0;
  tracker.r_max = kMaxRadius;
  // A curve that needs steps below 1e-4 of the leg hugs an obstacle: splitting
  // the leg is cheaper than following it.
  tracker.r_min = 1e-4;
  // The chord rule: the radius is at most 1.4 times the clearance at the last point,
  // and a point is accepted when its chord is shorter than 0.9 times the clearances at
  // both ends together, so along walls chords reach nearly twice the clearance. A
  // smaller reach gains nothing, a larger one no more (docs/auto-mode.md, § 4).
  tracker.clearance_fraction = 0.9;
  tracker.chord_reach = 1.4;
  tracker.max_turn_deg = kMaxTurnDeg;
  // Newton stops within 1e-4 leg lengths of the curve, far closer than a path needs,
  // and within 1 % of the sphere's radius, so that the chords of small spheres point
  // true for the turn limit (with 1e-4 alone a path turned 61 degrees: docs/auto-mode.md,
  // § 4).
  tracker.tolerance = 1e-4;
  tracker.relative_tolerance = 1e-2;
  tracker.max_newton = 8;
  // A corrector run that stops contracting, or an iterate whose chord already turns
  // half as much again as the limit allows, is given up and retried at half the radius:
  // such runs seldom end in an accepted point, and giving up early saves their Newton
  // updates (docs/auto-mode.md, § 4).
  tracker.newton_contraction = 0.5;
  tracker.early_turn_factor = 1.5;
  tracker.rotation_deg = parameters.rotation_deg;
  tracker.reversal_angle_deg = parameters.reversal_angle_deg;
  tracker.max_steps = parameters.max_steps;
  return tracker;
}

LegOutcome AutoPlanner::choose_repulsions_and_track(const Leg& leg, bool weak) const {
  return track_leg(leg, choose_repulsions(leg, weak));
}

// Traces the leg's homotopy curve with the given repulsions.
LegOutcome AutoPlanner::track_leg(const Leg& leg, const ScratchVector<double>& repulsions) const {
  const ScratchVector<LegObstacle>& obstacles = leg.obstacles;
  std::size_t circles = 0;
  for (const LegObstacle& o : obstacles) circles += o.circle;
  // The leg's field W (eqs. 4-6, super-ellipses in the rational form) and homotopy H.
  ObstacleStore<double> store(circles, obstacles.size() - circles);
  ObstacleField<double> field = store.field(parameters_.resolved_eta());
  field.set_rational_super_ellipses(true);
  add_to_field(field, obstacles, repulsions);
  const HomotopySystem<double> system(field, kLegStart, kLegGoal, parameters_.m1, parameters_.m2);
  const Workspace<double> workspace = leg_workspace(leg);
  const ScratchVector<PreparedObstacle> unheld = unheld_obstacles(problem_, leg);
  LegOutcome outcome;
  // Most legs take 15-40 points: room for that many, and more as needed.
  outcome.path.reserve(64);
  outcome.lambda.reserve(64);
  SphereTracker<double> tracker(system, leg_tracker_options_, workspace);
  outcome.path.push_back(leg.a);
  outcome.lambda.push_back(0);
  outcome.status = follow_leg_curve(tracker, leg, unheld, outcome);
  const TrackerState<double>& state = tracker.state();
  outcome.stats.steps = state.steps;
  outcome.stats.newton_iterations = state.newton_iterations;
  outcome.stats.reversals = state.reversals;
  outcome.stats.rotations = state.rotations;
  return outcome;
}

Workspace<double> AutoPlanner::leg_workspace(const Leg& leg) const {
  Workspace<double> workspace;
  if (!problem_.bounds) return workspace;
  const Bounds& bounds = *problem_.bounds;
  const Vec2d corners[4] = {
      bounds.min, {bounds.max.x, bounds.min.y}, bounds.max, {bounds.min.x, bounds.max.y}};
  workspace = {1e300, 1e300, -1e300, -1e300};
  for (const Vec2d& corner : corners) {
    const Vec2d q = leg.frame.to_leg(corner);
    workspace = {std::min(workspace.x_min, q.x), std::min(workspace.y_min, q.y),
                 std::max(workspace.x_max, q.x), std::max(workspace.y_max, q.y)};
  }
  return workspace;
}

// Steps the tracker until the curve ends, appending each accepted point (in world
// units; the last one is b itself) to the outcome's path and lambda, and returns how
// it ended.
TrackStatus AutoPlanner::follow_leg_curve(SphereTracker<double>& tracker, const Leg& leg,
                                          const ScratchVector<PreparedObstacle>& unheld,
                                          LegOutcome& outcome) const {
  // A curve that wanders off the route is not wanted: stop it once its polyline is
  // certain to end longer than the leg's length budget (or after leg.max_steps): the
  // rest is at least as long as the straight line to B. Counting the last chord too
  // gives shorter paths and stops such curves earlier (docs/auto-mode.md, § 5,
  // "Length budget").
  double traced = 0;
  Vec2d last{0, 0};
  const auto over_budget = [&] {
    return traced + norm(kLegGoal - last) > leg.length_budget ||
           tracker.state().steps >= leg.max_steps;
  };
  if (tracker.state().status == TrackStatus::tracking && over_budget())
    return TrackStatus::max_steps;
  return trace(
      tracker, 32, [&] { return out_of_time(); },
      [&](const StepRecord<double>& record, TrackStatus after) {
        if (options_.on_step) options_.on_step(record);
        if (record.accepted) {
          const Point3<double>& q = tracker.state().point;
          traced += norm(Vec2d{q.x, q.y} - last);
          last = {q.x, q.y};
          const Vec2d from = outcome.path.back(),
                      point = after == TrackStatus::success ? leg.b : leg.frame.to_world(last);
          outcome.path.push_back(point);
          outcome.lambda.push_back(q.lambda);
          for (const PreparedObstacle& obstacle : unheld)
            if (segment_within(from, point, obstacle, problem_.robot_radius))
              after = TrackStatus::collision;
        }
        if (after == TrackStatus::tracking && over_budget()) after = TrackStatus::max_steps;
        return after;
      });
}

}  // namespace homotopath::auto_mode
