// The planner's entry point: plan() and PreparedWorld::plan() validate a problem, move it
// into the frame it is planned in (map_frame.hpp), build the normalisation and the
// obstacle models, hand them to a strategy (strategy.hpp), map the result back to the
// world and run the exact check on its path.
#include "homotopath/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>

#include "geometry/map_frame.hpp"
#include "geometry/path_check_near.hpp"
#include "homotopath/path_check.hpp"
#include "planner/auto_mode/model_protrusion.hpp"
#include "planner/deadline.hpp"
#include "planner/obstacle_models.hpp"
#include "planner/strategy.hpp"
#include "planner/validation.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath {

Normalisation normalisation_for(const Problem& problem) {
  Vec2d lo, hi;
  if (problem.bounds) {
    lo = problem.bounds->min;
    hi = problem.bounds->max;
  } else {
    lo = {std::min(problem.start.x, problem.goal.x), std::min(problem.start.y, problem.goal.y)};
    hi = {std::max(problem.start.x, problem.goal.x), std::max(problem.start.y, problem.goal.y)};
    for (const Obstacle& obstacle : problem.obstacles) {
      const double reach = (obstacle.shape == ObstacleShape::circle
                                ? obstacle.radius
                                : std::hypot(obstacle.size.x, obstacle.size.y) / 2) +
                           problem.robot_radius;
      lo = {std::min(lo.x, obstacle.center.x - reach), std::min(lo.y, obstacle.center.y - reach)};
      hi = {std::max(hi.x, obstacle.center.x + reach), std::max(hi.y, obstacle.center.y + reach)};
    }
  }
  Normalisation normalisation;
  normalisation.offset = lo;
  normalisation.scale = 1.0 / std::max(hi.x - lo.x, hi.y - lo.y);
  return normalisation;
}

namespace detail {

ValidatedQuery::ValidatedQuery(const Problem& world, const PlannerParameters& parameters,
                               const MapFrame& frame, Problem moved,
                               const std::vector<PreparedObstacle>* obstacles)
    : world_(world), parameters_(parameters), frame_(frame), moved_(std::move(moved)) {
  validate_query(framed(), parameters_, obstacles, 1 / frame_.scale);
}

}  // namespace detail

namespace {

using Clock = detail::Deadline::Clock;
using detail::ValidatedQuery;

// When a plan began, its budget and the phases it has run so far.
struct PlanStart {
  Clock::time_point begin;
  detail::Deadline deadline;
  std::vector<PhaseTime> phases;

  explicit PlanStart(const PlanOptions& options)
      : begin(Clock::now()), deadline(begin, options.time_limit_s, &options.should_stop) {}
};

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// A result traced in the query's frame in world units: the path, whose ends are the
// world's start and goal exactly, the models, the barrier and the normalisation.
void to_world(PlanResult& result, const ValidatedQuery& query) {
  const detail::MapFrame& frame = query.frame();
  if (frame.identity) return;
  for (Vec2d& point : result.path) point = frame.to_world(point);
  if (!result.path.empty()) result.path.front() = query.world().start;
  if (result.reason == PlanReason::goal_reached) result.path.back() = query.world().goal;
  for (ModelObstacle& model : result.model) {
    model.center = frame.to_world(model.center);
    model.radius /= frame.scale;
    model.alpha /= frame.scale;
    model.beta /= frame.scale;
  }
  for (BarrierLink& link : result.barrier) link.witness = frame.to_world(link.witness);
  // normalised = ((world - frame.offset) frame.scale - offset) scale
  //            = (world - (frame.offset + offset / frame.scale)) (scale frame.scale)
  Normalisation& normalisation = result.normalisation;
  normalisation.offset = {frame.offset.x + normalisation.offset.x / frame.scale,
                          frame.offset.y + normalisation.offset.y / frame.scale};
  normalisation.scale *= frame.scale;
}

// The exact check of the world's path, its length and clearance: the plan succeeds only
// when the strategy reached the goal and the path passes.
void verify(const ValidatedQuery& query, const detail::Deadline& deadline, PlanResult& result) {
  if (result.path.empty()) return;
  const bool reached_goal = result.reason == PlanReason::goal_reached;
  const detail::MapFrame& frame = query.frame();
  // In the frame the squares of a long path's segments cannot overflow.
  result.length = frame.identity ? path_length(result.path)
                                 : path_length(detail::to_frame(result.path, frame)) / frame.scale;
  if (deadline.passed()) {
    if (!reached_goal) return;
    result.reason = PlanReason::time_limit;
    result.detail = detail::out_of_time("exact check", "the traced path is not checked");
    return;
  }
  const auto t_check = Clock::now();
  // A map near the origin: the obstacles near the path (check_path()'s answer). A map
  // the frame moves: check_path() itself, which computes in the frame, exactly.
  // The check stops at the deadline: a path not fully checked is no success.
  const std::function<bool()> out_of_time = [&deadline] { return deadline.passed(); };
  detail::CheckStop stop;
  stop.asked = &out_of_time;
  const PathCheck check = frame.identity ? detail::check_path_near(query.world(), result.path, stop)
                                         : detail::check_path(query.world(), result.path,
                                                              kDefaultEndpointTolerance, stop);
  detail::add_phase_time(result.stats.phases, "exact check", t_check);
  if (stop.stopped) {
    if (!reached_goal) return;
    result.reason = PlanReason::time_limit;
    result.detail = detail::out_of_time("exact check", "the path's check was cut off");
    return;
  }
  result.min_clearance = check.min_clearance;
  if (!reached_goal) return;
  if (check.ok) {
    result.detail = "reached the goal; the path passed the exact check";
  } else {
    result.reason = PlanReason::collision;
    result.detail = "the traced curve failed the exact check: " + check.message;
  }
}

// A result with the parameters the plan uses and the phases it has run.
PlanResult begun_result(const ValidatedQuery& query, PlanStart& start) {
  PlanResult result;
  result.parameters = query.parameters();
  result.parameters.eta = query.parameters().resolved_eta();
  result.stats.phases = std::move(start.phases);
  return result;
}

// `result` ended by the budget, which ran out in `phase` before a curve was traced, in
// world units.
PlanResult out_of_time_in(const char* phase, PlanResult result, const ValidatedQuery& query,
                          Clock::time_point begin) {
  result.reason = PlanReason::time_limit;
  result.detail = detail::out_of_time(phase);
  to_world(result, query);
  result.stats.time_ms = elapsed_ms(begin);
  return result;
}

// The plan of a validated query with all its obstacle models. `known_protrusion`: auto
// mode's model_protrusion() of the models if known, else computed here.
PlanResult plan_validated(const ValidatedQuery& query, const PlanOptions& options, PlanStart start,
                          std::vector<ModelObstacle> model,
                          std::optional<double> known_protrusion) {
  const Problem& problem = query.framed();
  const PlannerParameters& parameters = query.parameters();
  const detail::Deadline& deadline = start.deadline;
  // The plan's working memory (scratch_memory.hpp); what it returns is std::vector.
  const detail::ScratchScope scratch;
  PlanResult result = begun_result(query, start);
  const auto t_model = Clock::now();
  result.normalisation = normalisation_for(problem);
  result.model = std::move(model);
  double protrusion = 0;
  if (parameters.mode == PlannerMode::automatic) {
    // Auto mode shrinks a model for the legs whose route it blocks, so a start or
    // goal inside a model (but free of the obstacle) is no obstacle there.
    protrusion =
        known_protrusion ? *known_protrusion : model_protrusion(problem, result.model, &deadline);
    detail::add_phase_time(result.stats.phases, "model", t_model);
    if (deadline.passed()) return out_of_time_in("model", std::move(result), query, start.begin);
  }
  const detail::PlanContext context(query, options, deadline, result.model, result.normalisation,
                                    protrusion);
  if (parameters.mode == PlannerMode::automatic)
    detail::plan_auto_mode(context, result);
  else
    detail::plan_paper_mode(context, result);
  to_world(result, query);
  verify(query, deadline, result);
  result.stats.time_ms = elapsed_ms(start.begin);
  return result;
}

}  // namespace

PlanResult plan(const Problem& problem, const PlannerParameters& parameters,
                const PlanOptions& options) {
  PlanStart start(options);
  const detail::MapExtent extent = detail::validate_map(problem, parameters);
  const detail::MapFrame frame = detail::frame_for(detail::validate_query_values(problem, extent));
  // The map in its frame (map_frame.hpp): a copy only where the frame moves it.
  const ValidatedQuery query(problem, parameters, frame,
                             frame.identity ? Problem{} : detail::to_frame(problem, frame),
                             nullptr);
  const auto t_model = detail::add_phase_time(start.phases, "validation", start.begin);
  if (start.deadline.passed())
    return out_of_time_in("validation", begun_result(query, start), query, start.begin);
  detail::ObstacleModels models =
      detail::obstacle_models_within(query.framed(), parameters, start.deadline);
  detail::add_phase_time(start.phases, "model", t_model);
  if (!models.complete)
    return out_of_time_in("model", begun_result(query, start), query, start.begin);
  return plan_validated(query, options, std::move(start), std::move(models.models), {});
}

PreparedWorld::PreparedWorld(Problem world, const PlannerParameters& parameters)
    : world_(std::move(world)), parameters_(parameters) {
  extent_ = detail::validate_map(world_, parameters_);
  frame_ = detail::frame_for(extent_.box);
  framed_world_ = detail::to_frame(world_, frame_);
  model_ = obstacle_models(framed_world_, parameters_);
  world_model_ = frame_.identity ? model_ : obstacle_models(world_, parameters_);
  obstacles_ = prepare_obstacles(framed_world_.obstacles);
  if (parameters_.mode == PlannerMode::automatic)
    model_protrusion_ = model_protrusion(framed_world_, model_);
}

PlanResult PreparedWorld::plan(Vec2d start, Vec2d goal, const PlanOptions& options) const {
  PlanStart plan_start(options);
  Problem world_query = world_;
  world_query.start = start;
  world_query.goal = goal;
  const detail::MapFrame frame =
      detail::frame_for(detail::validate_query_values(world_query, extent_));
  // A query that reaches beyond the map's frame is planned as plan() plans it.
  if (!(frame == frame_)) return homotopath::plan(world_query, parameters_, options);
  Problem moved;
  if (!frame.identity) {
    moved = framed_world_;
    moved.start = frame.to_frame(start);
    moved.goal = frame.to_frame(goal);
  }
  const ValidatedQuery query(world_query, parameters_, frame, std::move(moved), &obstacles_);
  detail::add_phase_time(plan_start.phases, "validation", plan_start.begin);
  if (plan_start.deadline.passed())
    return out_of_time_in("validation", begun_result(query, plan_start), query, plan_start.begin);
  return plan_validated(query, options, std::move(plan_start), model_, model_protrusion_);
}

}  // namespace homotopath
