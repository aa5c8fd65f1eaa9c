// Paper mode: one homotopy curve from start to goal in normalised coordinates, with the
// user's parameters (Sections III-V), traced by the spherical algorithm.
#include <algorithm>
#include <string>
#include <vector>

#include "homotopath/homotopy_system.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/sphere_tracker.hpp"
#include "homotopath/trace.hpp"
#include "planner/strategy.hpp"

namespace homotopath {

TrackerOptions<double> paper_tracker_options(const PlannerParameters& parameters) {
  TrackerOptions<double> tracker;
  tracker.r0 = parameters.r0;
  tracker.delta = parameters.delta;
  tracker.variable_radius = parameters.variable_radius;
  tracker.tolerance = parameters.tolerance;
  tracker.max_newton = parameters.max_newton;
  tracker.rotation_deg = parameters.rotation_deg;
  tracker.reversal_angle_deg = parameters.reversal_angle_deg;
  tracker.max_steps = parameters.max_steps;
  return tracker;
}

namespace detail {

namespace {

std::size_t circle_count(const Problem& problem) {
  std::size_t circles = 0;
  for (const Obstacle& obstacle : problem.obstacles)
    circles += obstacle.shape == ObstacleShape::circle;
  return circles;
}

// The field W (eqs. 4-6) of the context's models in normalised coordinates, in `store`.
ObstacleField<double> normalised_field(ObstacleStore<double>& store, const PlanContext& context) {
  const Normalisation& normalisation = context.normalisation;
  ObstacleField<double> field = store.field(context.parameters.resolved_eta());
  for (const ModelObstacle& model : context.model) {
    const Vec2d c = normalisation.to_normalised(model.center);
    if (model.shape == ObstacleShape::circle)
      field.add_circle(c.x, c.y, model.radius * normalisation.scale, model.repulsion);
    else
      field.add_super_ellipse(c.x, c.y, model.alpha * normalisation.scale,
                              model.beta * normalisation.scale, model.angle_deg * kPi / 180,
                              model.repulsion);
  }
  return field;
}

// The box the curve must stay in, normalised: the bounds, or without them the box of the
// start, the goal and the models' centres (all normalised), grown by the workspace margin.
Workspace<double> normalised_workspace(const PlanContext& context, Vec2d start, Vec2d goal) {
  const Normalisation& normalisation = context.normalisation;
  if (const std::optional<Bounds>& bounds = context.problem.bounds) {
    const Vec2d lo = normalisation.to_normalised(bounds->min),
                hi = normalisation.to_normalised(bounds->max);
    return {lo.x, lo.y, hi.x, hi.y};
  }
  // The box of start, goal and obstacles is [0, 1] x [0, h] or [0, w] x [0, 1].
  Vec2d hi = {std::max({start.x, goal.x}), std::max({start.y, goal.y})};
  for (const ModelObstacle& model : context.model) {
    const Vec2d c = normalisation.to_normalised(model.center);
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  hi = {std::max(hi.x, 1.0), std::max(hi.y, 1.0)};
  const double margin = context.parameters.workspace_margin;
  return {-margin, -margin, hi.x + margin, hi.y + margin};
}

// Traces the curve of `system` inside `workspace` into `curve` (its accepted points),
// writing the result's stats, reason and detail; returns how the trace ended.
TrackStatus trace_curve(const PlanContext& context, const HomotopySystem<double>& system,
                        const Workspace<double>& workspace, std::vector<Point3<double>>& curve,
                        PlanResult& result) {
  SphereTracker<double> tracker(system, paper_tracker_options(context.parameters), workspace);
  curve.reserve(256);  // a typical map's curve has 100-400 points
  curve.push_back(tracker.state().point);
  // A step costs at most 3 (max_newton + 1) evaluations of W per radius tried, each over
  // every obstacle. On a map of up to 64 obstacles a clock read is a sizeable share of a
  // step, so the clock is read every 8 steps; on larger maps at every step.
  const long clock_stride = context.problem.obstacles.size() > 64 ? 1 : 8;
  const TrackStatus status = trace(
      tracker, clock_stride, [&] { return context.deadline.passed(); },
      [&](const StepRecord<double>& record, TrackStatus after) {
        if (record.accepted) curve.push_back(tracker.state().point);
        if (context.options.on_step) context.options.on_step(record);
        return after;
      });
  const TrackerState<double>& state = tracker.state();
  result.stats.steps = state.steps;
  result.stats.newton_iterations = state.newton_iterations;
  result.stats.reversals = state.reversals;
  result.stats.rotations = state.rotations;
  result.reason = reason_for(status);
  if (status == TrackStatus::time_limit)
    result.detail = out_of_time("tracking", "stopped at step " + std::to_string(state.steps));
  else if (status != TrackStatus::success)
    result.detail = std::string("tracking stopped at step ") + std::to_string(state.steps) + ": " +
                    to_string(status);
  return status;
}

// The curve's points as the result's path, from the start exactly (to the goal exactly
// when the trace reached it), and their lambdas.
void write_path(const std::vector<Point3<double>>& curve, TrackStatus status,
                const PlanContext& context, PlanResult& result) {
  result.path.reserve(curve.size());
  result.lambda.reserve(curve.size());
  for (const Point3<double>& point : curve) {
    result.path.push_back(context.normalisation.to_world({point.x, point.y}));
    result.lambda.push_back(point.lambda);
  }
  if (!result.path.empty()) result.path.front() = context.problem.start;
  if (status == TrackStatus::success) result.path.back() = context.problem.goal;
}

}  // namespace

void plan_paper_mode(const PlanContext& context, PlanResult& result) {
  const Problem& problem = context.problem;
  auto t_phase = std::chrono::steady_clock::now();
  const std::size_t circles = circle_count(problem);
  ObstacleStore<double> store(circles, problem.obstacles.size() - circles);
  const ObstacleField<double> field = normalised_field(store, context);
  // The start and the goal in normalised coordinates: the paper's A and B.
  const Vec2d start = context.normalisation.to_normalised(problem.start),
              goal = context.normalisation.to_normalised(problem.goal);
  const HomotopySystem<double> system(field, start, goal, context.parameters.m1,
                                      context.parameters.m2);
  t_phase = add_phase_time(result.stats.phases, "model", t_phase);
  if (context.deadline.passed()) {
    result.reason = PlanReason::time_limit;
    result.detail = out_of_time("model");
    return;
  }
  const Workspace<double> workspace = normalised_workspace(context, start, goal);
  std::vector<Point3<double>> curve;
  TrackStatus status = TrackStatus::tracking;
  if (field.first_containing(start.x, start.y).inside) {
    result.reason = PlanReason::start_inside_model;
    result.detail = "the start lies inside the planning model of an obstacle";
  } else if (field.first_containing(goal.x, goal.y).inside) {
    result.reason = PlanReason::goal_inside_model;
    result.detail = "the goal lies inside the planning model of an obstacle";
  } else {
    status = trace_curve(context, system, workspace, curve, result);
    add_phase_time(result.stats.phases, "tracking", t_phase);
  }
  write_path(curve, status, context, result);
}

}  // namespace detail

}  // namespace homotopath
