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

namespace homotopath::detail {

void plan_paper_mode(const PlanContext& context, PlanResult& result) {
  const Problem& problem = context.problem;
  const PlannerParameters& parameters = context.parameters;
  const PlanOptions& options = context.options;
  const Deadline& deadline = context.deadline;
  const Normalisation& nz = context.normalisation;
  auto t_phase = std::chrono::steady_clock::now();

  std::size_t circles = 0;
  for (const Obstacle& o : problem.obstacles) circles += o.shape == ObstacleShape::circle;
  ObstacleStore<double> store(circles, problem.obstacles.size() - circles);
  ObstacleField<double> field = store.field(parameters.resolved_eta());
  for (const ModelObstacle& m : context.model) {
    const Vec2d c = nz.to_normalised(m.center);
    if (m.shape == ObstacleShape::circle)
      field.add_circle(c.x, c.y, m.radius * nz.scale, m.repulsion);
    else
      field.add_super_ellipse(c.x, c.y, m.alpha * nz.scale, m.beta * nz.scale,
                              m.angle_deg * kPi / 180, m.repulsion);
  }

  const Vec2d a = nz.to_normalised(problem.start), b = nz.to_normalised(problem.goal);
  const HomotopySystem<double> system(field, a, b, parameters.m1, parameters.m2);
  t_phase = detail::add_phase_time(result.stats.phases, "model", t_phase);
  if (deadline.passed()) {
    result.reason = PlanReason::time_limit;
    result.detail = detail::out_of_time("model");
    return;
  }

  Workspace<double> ws;
  if (problem.bounds) {
    const Vec2d lo = nz.to_normalised(problem.bounds->min),
                hi = nz.to_normalised(problem.bounds->max);
    ws = {lo.x, lo.y, hi.x, hi.y};
  } else {
    // The box of start, goal and obstacles is [0, 1] x [0, h] or [0, w] x [0, 1].
    Vec2d hi{0, 0};
    hi = {std::max({a.x, b.x}), std::max({a.y, b.y})};
    for (const ModelObstacle& m : context.model) {
      const Vec2d c = nz.to_normalised(m.center);
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
    }
    hi = {std::max(hi.x, 1.0), std::max(hi.y, 1.0)};
    ws = {-parameters.workspace_margin, -parameters.workspace_margin,
          hi.x + parameters.workspace_margin, hi.y + parameters.workspace_margin};
  }

  std::vector<Point3<double>> curve;
  TrackStatus status = TrackStatus::tracking;
  if (field.first_containing(a.x, a.y).inside) {
    result.reason = PlanReason::start_inside_model;
    result.detail = "the start lies inside the planning model of an obstacle";
  } else if (field.first_containing(b.x, b.y).inside) {
    result.reason = PlanReason::goal_inside_model;
    result.detail = "the goal lies inside the planning model of an obstacle";
  } else {
    SphereTracker<double> tracker(system, paper_tracker_options(parameters), ws);
    curve.reserve(256);  // typical maps need 100-400 steps: few reallocations
    curve.push_back(tracker.state().point);
    // Up to 64 obstacles the clock is read every 8 steps: a read (~25 ns) is ~10 % of a
    // step on a small map, and every step is bounded (3 (max_newton + 1) evaluations per
    // radius tried, each over every obstacle). Above, a step costs far more than a read:
    // every step.
    const long clock_stride = problem.obstacles.size() > 64 ? 1 : 8;
    status = trace(
        tracker, clock_stride, [&] { return deadline.passed(); },
        [&](const StepRecord<double>& rec, TrackStatus after) {
          if (rec.accepted) curve.push_back(tracker.state().point);
          if (options.on_step) options.on_step(rec);
          return after;
        });
    const TrackerState<double>& s = tracker.state();
    result.stats.steps = s.steps;
    result.stats.newton_iterations = s.newton_iterations;
    result.stats.reversals = s.reversals;
    result.stats.rotations = s.rotations;
    result.reason = reason_for(status);
    if (status == TrackStatus::time_limit)
      result.detail = detail::out_of_time("tracking", "stopped at step " + std::to_string(s.steps));
    else if (status != TrackStatus::success)
      result.detail = std::string("tracking stopped at step ") + std::to_string(s.steps) + ": " +
                      to_string(status);
    detail::add_phase_time(result.stats.phases, "tracking", t_phase);
  }

  result.path.reserve(curve.size());
  result.lambda.reserve(curve.size());
  for (const Point3<double>& q : curve) {
    result.path.push_back(nz.to_world({q.x, q.y}));
    result.lambda.push_back(q.lambda);
  }
  if (!result.path.empty()) result.path.front() = problem.start;
  if (status == TrackStatus::success) result.path.back() = problem.goal;
}

}  // namespace homotopath::detail
