// The planner's entry point: plan() and PreparedWorld::plan() validate a problem, move it
// into the frame it is planned in (map_frame.hpp), build the normalisation and the
// obstacle models, hand them to a strategy (strategy.hpp), map the result back to the
// world and run the exact check on its path.
#include "homotopath/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "geometry/map_frame.hpp"
#include "geometry/path_check_near.hpp"
#include "homotopath/path_check.hpp"
#include "planner/auto_mode/auto_planner.hpp"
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

namespace {

using Clock = detail::Deadline::Clock;

// A problem in the frame it is planned in (map_frame.hpp), with the world it came from
// and the parameters, all validated. Its map and parameters have passed validate_map()
// and its start and goal validate_query_values() before it is made; the constructor runs
// the last check, validate_query(), so a ValidatedQuery is a problem validate() accepts.
class ValidatedQuery {
 public:
  // `moved`: the problem in `frame`, or anything for the identity frame (then `world`
  // is the problem in the frame). `obstacles`: as validate_query() takes them.
  ValidatedQuery(const Problem& world, const PlannerParameters& parameters,
                 const detail::MapFrame& frame, Problem moved,
                 const std::vector<PreparedObstacle>* obstacles)
      : world_(world), parameters_(parameters), frame_(frame), moved_(std::move(moved)) {
    detail::validate_query(framed(), parameters_, obstacles, 1 / frame_.scale);
  }

  const Problem& world() const { return world_; }
  const Problem& framed() const { return frame_.identity ? world_ : moved_; }
  const PlannerParameters& parameters() const { return parameters_; }
  const detail::MapFrame& frame() const { return frame_; }

 private:
  const Problem& world_;
  const PlannerParameters& parameters_;
  detail::MapFrame frame_;
  Problem moved_;
};

// Where a plan stands when its validated query reaches plan_validated(): when it began,
// its budget, the phases run so far and the one the budget ran out in (or null).
struct PlanStart {
  Clock::time_point begin;
  detail::Deadline deadline;
  std::vector<PhaseTime> phases;
  const char* ran_out_in = nullptr;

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
  for (Vec2d& v : result.path) v = frame.to_world(v);
  if (!result.path.empty()) result.path.front() = query.world().start;
  if (result.reason == PlanReason::goal_reached) result.path.back() = query.world().goal;
  for (ModelObstacle& model : result.model) {
    model.center = frame.to_world(model.center);
    model.radius /= frame.scale;
    model.alpha /= frame.scale;
    model.beta /= frame.scale;
  }
  for (BarrierLink& link : result.barrier) link.witness = frame.to_world(link.witness);
  // normalised = ((world - frame.offset) frame.scale - n.offset) n.scale
  Normalisation& n = result.normalisation;
  n.offset = {frame.offset.x + n.offset.x / frame.scale, frame.offset.y + n.offset.y / frame.scale};
  n.scale *= frame.scale;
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
  const PathCheck check = frame.identity ? detail::check_path_near(query.world(), result.path)
                                         : check_path(query.world(), result.path);
  detail::add_phase_time(result.stats.phases, "exact check", t_check);
  result.min_clearance = check.min_clearance;
  if (!reached_goal) return;
  if (check.ok) {
    result.detail = "reached the goal; the path passed the exact check";
  } else {
    result.reason = PlanReason::collision;
    result.detail = "the traced curve failed the exact check: " + check.message;
  }
}

// The result of a plan whose budget ran out in `phase`, in world units.
PlanResult ended_out_of_time(PlanResult& result, const char* phase, const ValidatedQuery& query,
                             Clock::time_point begin) {
  result.reason = PlanReason::time_limit;
  result.detail = detail::out_of_time(phase);
  to_world(result, query);
  result.stats.time_ms = elapsed_ms(begin);
  return std::move(result);
}

// The plan of a validated query with its obstacle models (as many as the budget allowed
// when start.ran_out_in is set). `known_protrusion`: auto mode's model_protrusion() of
// the models if known, else computed here.
PlanResult plan_validated(const ValidatedQuery& query, const PlanOptions& options, PlanStart start,
                          std::vector<ModelObstacle> model,
                          std::optional<double> known_protrusion) {
  const Problem& problem = query.framed();
  const PlannerParameters& parameters = query.parameters();
  const detail::Deadline& deadline = start.deadline;
  // The plan's working memory (scratch_memory.hpp); what it returns is std::vector.
  const detail::ScratchScope scratch;
  PlanResult result;
  result.parameters = parameters;
  result.parameters.eta = parameters.resolved_eta();
  result.stats.phases = std::move(start.phases);
  if (start.ran_out_in) return ended_out_of_time(result, start.ran_out_in, query, start.begin);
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
    if (deadline.passed()) return ended_out_of_time(result, "model", query, start.begin);
  }
  const detail::PlanContext context{problem,      parameters,           options,   deadline,
                                    result.model, result.normalisation, protrusion};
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
  detail::ObstacleModels models;
  if (start.deadline.passed()) {
    start.ran_out_in = "validation";
  } else {
    models = detail::obstacle_models_within(query.framed(), parameters, start.deadline);
    detail::add_phase_time(start.phases, "model", t_model);
    if (!models.complete) start.ran_out_in = "model";
  }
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
  if (plan_start.deadline.passed()) plan_start.ran_out_in = "validation";
  return plan_validated(query, options, std::move(plan_start), model_, model_protrusion_);
}

}  // namespace homotopath
