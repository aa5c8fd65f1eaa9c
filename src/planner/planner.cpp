#include "homotopath/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "geometry/map_frame.hpp"
#include "geometry/path_check_near.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/trace.hpp"
#include "planner/auto_mode/auto_planner.hpp"
#include "planner/deadline.hpp"
#include "planner/strategy.hpp"
#include "planner/validation.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath {

namespace {

double default_repulsion(const Obstacle& o) {
  return o.shape == ObstacleShape::circle ? 1e-4 : 1.0;
}

// s^n by squaring.
double power(double s, int n) {
  double r = 1;
  for (; n > 0; n >>= 1, s *= s)
    if (n & 1) r *= s;
  return r;
}

// The margin m >= 0 at which the point (p, q) lies on the super-ellipse with
// semi-axes (A + m, B + m): g(m) = (p/(A+m))^(2 eta) + (q/(B+m))^(2 eta) - 1 = 0.
// g is convex and decreasing in m, so Newton from m = 0 climbs to the root from
// below without overshooting.
double margin_through(double p, double q, double A, double B, int eta) {
  double m = 0;
  for (int it = 0; it < 100; ++it) {
    const double u = p / (A + m), v = q / (B + m);
    const double pu = power(u, 2 * eta), pv = power(v, 2 * eta);
    const double g = pu + pv - 1;
    if (g <= 0) break;
    const double dg = -2 * eta * (pu / (A + m) + pv / (B + m));
    const double next = m - g / dg;
    if (!(next > m * (1 + 1e-15))) break;
    m = next;
  }
  return m;
}

}  // namespace

const char* to_string(PlanReason reason) {
  switch (reason) {
    case PlanReason::goal_reached: return "goal_reached";
    case PlanReason::corrector_failed: return "corrector_failed";
    case PlanReason::max_steps: return "max_steps";
    case PlanReason::left_workspace: return "left_workspace";
    case PlanReason::closed_curve: return "closed_curve";
    case PlanReason::collision: return "collision";
    case PlanReason::singular_point: return "singular_point";
    case PlanReason::time_limit: return "time_limit";
    case PlanReason::start_inside_model: return "start_inside_model";
    case PlanReason::goal_inside_model: return "goal_inside_model";
    case PlanReason::step_size_too_small: return "step_size_too_small";
    case PlanReason::no_path_exists: return "no_path_exists";
  }
  return "unknown";
}

PlanReason reason_for(TrackStatus status) {
  switch (status) {
    case TrackStatus::success: return PlanReason::goal_reached;
    case TrackStatus::corrector_failed: return PlanReason::corrector_failed;
    case TrackStatus::max_steps: return PlanReason::max_steps;
    case TrackStatus::left_workspace: return PlanReason::left_workspace;
    case TrackStatus::closed_curve: return PlanReason::closed_curve;
    case TrackStatus::collision: return PlanReason::collision;
    case TrackStatus::singular_point: return PlanReason::singular_point;
    case TrackStatus::step_size_too_small: return PlanReason::step_size_too_small;
    case TrackStatus::time_limit:
    case TrackStatus::tracking: break;
  }
  return PlanReason::time_limit;
}

TrackerOptions<double> paper_tracker_options(const PlannerParameters& k) {
  TrackerOptions<double> to;
  to.r0 = k.r0;
  to.delta = k.delta;
  to.variable_radius = k.variable_radius;
  to.tolerance = k.tolerance;
  to.max_newton = k.max_newton;
  to.rotation_deg = k.rotation_deg;
  to.reversal_angle_deg = k.reversal_angle_deg;
  to.max_steps = k.max_steps;
  return to;
}

Vec2d containing_super_ellipse(double a, double b, double r, int eta) {
  // The inflated rectangle's corner is a quarter arc of radius r about (a, b).
  // The polygon of kTangents + 1 tangent lines to that arc contains it, and the
  // super-ellipse is convex: containing the polygon's vertices (and the arc's ends) is
  // enough. They lie r / cos(pi / (4 kTangents)) from the corner, which overstates r
  // by 0.12%.
  constexpr int kTangents = 16, kPoints = kTangents + 2;
  const double A = a + r, B = b + r;
  // The vertices' directions from the corner, at (j + 1/2) pi / (2 kTangents), and
  // the cosine of half the angle between them.
  static const struct Fan {
    double cos_t[kTangents], sin_t[kTangents], cos_half;
    Fan() {
      const double step = kPi / 2 / kTangents;
      for (int j = 0; j < kTangents; ++j) {
        cos_t[j] = std::cos((j + 0.5) * step);
        sin_t[j] = std::sin((j + 0.5) * step);
      }
      cos_half = std::cos(step / 2);
    }
  } fan;
  const double reach = r / fan.cos_half;
  double p[kPoints] = {A, a}, q[kPoints] = {b, B};
  for (int j = 0; j < kTangents; ++j) {
    p[j + 2] = a + reach * fan.cos_t[j];
    q[j + 2] = b + reach * fan.sin_t[j];
  }
  // g(m) of a point is positive while the super-ellipse of margin m leaves it out.
  const auto outside = [&](int j, double m) {
    return power(p[j] / (A + m), 2 * eta) + power(q[j] / (B + m), 2 * eta) - 1;
  };
  // The margin is the largest point's root. The point farthest outside at m = 0 is
  // nearly always that one: its root first, and a point already inside the margin's
  // super-ellipse has its root below it (g decreases) and needs no Newton solve.
  int first = 0;
  double farthest = outside(0, 0);
  for (int j = 1; j < kPoints; ++j) {
    const double g = outside(j, 0);
    if (g > farthest) {
      farthest = g;
      first = j;
    }
  }
  double m = margin_through(p[first], q[first], A, B, eta);
  for (int j = 0; j < kPoints; ++j)
    if (j != first && outside(j, m) > 0) m = std::max(m, margin_through(p[j], q[j], A, B, eta));
  // Newton stops just below each root: a relative nudge puts every vertex inside.
  m = m * (1 + 1e-9) + 1e-12 * (A + B);
  return {A + m, B + m};
}

Normalisation normalisation_for(const Problem& p) {
  Vec2d lo, hi;
  if (p.bounds) {
    lo = p.bounds->min;
    hi = p.bounds->max;
  } else {
    lo = {std::min(p.start.x, p.goal.x), std::min(p.start.y, p.goal.y)};
    hi = {std::max(p.start.x, p.goal.x), std::max(p.start.y, p.goal.y)};
    for (const Obstacle& o : p.obstacles) {
      const double reach =
          (o.shape == ObstacleShape::circle ? o.radius : std::hypot(o.size.x, o.size.y) / 2) +
          p.robot_radius;
      lo = {std::min(lo.x, o.center.x - reach), std::min(lo.y, o.center.y - reach)};
      hi = {std::max(hi.x, o.center.x + reach), std::max(hi.y, o.center.y + reach)};
    }
  }
  Normalisation n;
  n.offset = lo;
  n.scale = 1.0 / std::max(hi.x - lo.x, hi.y - lo.y);
  return n;
}

namespace {

// The models, or as many as the budget allowed (complete = false).
std::vector<ModelObstacle> models_within(const Problem& p, const PlannerParameters& k,
                                         const detail::Deadline& deadline, bool& complete) {
  std::vector<ModelObstacle> out;
  out.reserve(p.obstacles.size());
  complete = true;
  detail::DeadlinePoll poll(deadline, 256);
  for (const Obstacle& o : p.obstacles) {
    if (poll.passed()) {
      complete = false;
      return out;
    }
    ModelObstacle m;
    m.shape = o.shape;
    m.center = o.center;
    m.repulsion = o.repulsion.value_or(default_repulsion(o));
    m.eta = k.resolved_eta();
    if (o.shape == ObstacleShape::circle) {
      m.radius = o.radius + p.robot_radius;
    } else {
      m.angle_deg = o.angle_deg;
      if (k.rectangle_model == RectangleModel::contain) {
        const Vec2d ab =
            containing_super_ellipse(o.size.x / 2, o.size.y / 2, p.robot_radius, k.resolved_eta());
        m.alpha = ab.x;
        m.beta = ab.y;
      } else {
        m.alpha = o.size.x / 2 + p.robot_radius;
        m.beta = o.size.y / 2 + p.robot_radius;
      }
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

std::vector<ModelObstacle> obstacle_models(const Problem& p, const PlannerParameters& k) {
  bool complete = true;
  return models_within(p, k, detail::Deadline(), complete);
}

namespace {

// A result traced in `frame` (map_frame.hpp) in world units: the path, whose ends are
// the world's start and goal exactly, the models and the normalisation.
void to_world(PlanResult& result, const Problem& world, const detail::MapFrame& frame) {
  if (frame.identity) return;
  for (Vec2d& v : result.path) v = frame.to_world(v);
  if (!result.path.empty()) result.path.front() = world.start;
  if (result.reason == PlanReason::goal_reached) result.path.back() = world.goal;
  for (ModelObstacle& m : result.model) {
    m.center = frame.to_world(m.center);
    m.radius /= frame.scale;
    m.alpha /= frame.scale;
    m.beta /= frame.scale;
  }
  for (BarrierLink& l : result.barrier) l.witness = frame.to_world(l.witness);
  // normalised = ((world - offset) scale - n.offset) n.scale
  Normalisation& n = result.normalisation;
  n.offset = {frame.offset.x + n.offset.x / frame.scale, frame.offset.y + n.offset.y / frame.scale};
  n.scale *= frame.scale;
}

// The exact check of the traced path, its length and clearance: success only
// when the curve reached the goal and the path passes.
void verify(const Problem& problem, bool reached_goal, PlanResult& result,
            const detail::Deadline& deadline, const detail::MapFrame& frame) {
  if (result.path.empty()) return;
  // In the frame the squares of a long path's segments cannot overflow.
  result.length = frame.identity ? path_length(result.path)
                                 : path_length(detail::to_frame(result.path, frame)) / frame.scale;
  if (deadline.passed()) {
    if (!reached_goal) return;
    result.reason = PlanReason::time_limit;
    result.detail = detail::out_of_time("exact check", "the traced path is not checked");
    return;
  }
  const auto t_check = std::chrono::steady_clock::now();
  // A map near the origin: the obstacles near the path (check_path()'s answer). A map
  // the frame moves: check_path() itself, which computes in the frame, exactly.
  const PathCheck check = frame.identity ? detail::check_path_near(problem, result.path)
                                         : check_path(problem, result.path);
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

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

}  // namespace

namespace {

// Where a plan stands when its validated problem reaches plan_validated(): when it began,
// its budget, the phases run so far and the one the budget ran out in (or null).
struct PlanStart {
  std::chrono::steady_clock::time_point begin;
  detail::Deadline deadline;
  std::vector<PhaseTime> phases;
  const char* ran_out_in = nullptr;
};

// A plan of a validated problem with its obstacle models (`protrusion`: auto mode's
// model_protrusion(); negative to compute it here).
PlanResult plan_validated(const Problem& problem, const PlannerParameters& k,
                          const PlanOptions& options, std::vector<ModelObstacle> model,
                          double protrusion, PlanStart start, const Problem& world,
                          const detail::MapFrame& frame) {
  const auto t_begin = start.begin;
  const detail::Deadline& deadline = start.deadline;
  // The plan's working memory (scratch_memory.hpp); what it returns is std::vector.
  const detail::ScratchScope scratch;

  PlanResult result;
  result.parameters = k;
  result.parameters.eta = k.resolved_eta();
  result.stats.phases = std::move(start.phases);
  const auto out_of_time = [&](const char* phase) {
    result.reason = PlanReason::time_limit;
    result.detail = detail::out_of_time(phase);
    to_world(result, world, frame);
    result.stats.time_ms = elapsed_ms(t_begin);
    return result;
  };
  if (start.ran_out_in) return out_of_time(start.ran_out_in);
  auto t_phase = std::chrono::steady_clock::now();
  result.normalisation = normalisation_for(problem);
  result.model = std::move(model);
  if (k.mode == PlannerMode::automatic) {
    // Auto mode shrinks a model for the legs whose route it blocks, so a start or
    // goal inside a model (but free of the obstacle) is no obstacle there.
    if (protrusion < 0) protrusion = model_protrusion(problem, result.model, &deadline);
    detail::add_phase_time(result.stats.phases, "model", t_phase);
    if (deadline.passed()) return out_of_time("model");
  }
  const detail::PlanContext context{
      problem, k, options, deadline, result.model, result.normalisation, protrusion};
  if (k.mode == PlannerMode::automatic)
    detail::plan_auto_mode(context, result);
  else
    detail::plan_paper_mode(context, result);
  to_world(result, world, frame);
  verify(world, result.reason == PlanReason::goal_reached, result, deadline, frame);
  result.stats.time_ms = elapsed_ms(t_begin);
  return result;
}

}  // namespace

PlanResult plan(const Problem& problem, const PlannerParameters& k, const PlanOptions& options) {
  PlanStart start;
  start.begin = std::chrono::steady_clock::now();
  start.deadline = detail::Deadline(start.begin, options.time_limit_s, &options.should_stop);
  const detail::MapExtent extent = detail::validate_map(problem, k);
  const detail::MapFrame frame = detail::frame_for(detail::validate_query_values(problem, extent));
  // The map in its frame (map_frame.hpp): a copy only where the frame moves it.
  const Problem moved = frame.identity ? Problem{} : detail::to_frame(problem, frame);
  const Problem& framed = frame.identity ? problem : moved;
  detail::validate_query(framed, k, nullptr, 1 / frame.scale);
  auto t = detail::add_phase_time(start.phases, "validation", start.begin);
  std::vector<ModelObstacle> model;
  if (start.deadline.passed()) {
    start.ran_out_in = "validation";
  } else {
    bool complete = true;
    model = models_within(framed, k, start.deadline, complete);
    detail::add_phase_time(start.phases, "model", t);
    if (!complete) start.ran_out_in = "model";
  }
  return plan_validated(framed, k, options, std::move(model), -1, std::move(start), problem, frame);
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
  PlanStart plan_start;
  plan_start.begin = std::chrono::steady_clock::now();
  plan_start.deadline =
      detail::Deadline(plan_start.begin, options.time_limit_s, &options.should_stop);
  Problem query = world_;
  query.start = start;
  query.goal = goal;
  const detail::MapFrame frame = detail::frame_for(detail::validate_query_values(query, extent_));
  // A query that reaches beyond the map's frame is planned as plan() plans it.
  if (!(frame == frame_)) return homotopath::plan(query, parameters_, options);
  Problem moved;
  if (!frame.identity) {
    moved = framed_world_;
    moved.start = frame.to_frame(start);
    moved.goal = frame.to_frame(goal);
  }
  const Problem& framed = frame.identity ? query : moved;
  detail::validate_query(framed, parameters_, &obstacles_, 1 / frame.scale);
  detail::add_phase_time(plan_start.phases, "validation", plan_start.begin);
  if (plan_start.deadline.passed()) plan_start.ran_out_in = "validation";
  return plan_validated(framed, parameters_, options, model_, model_protrusion_,
                        std::move(plan_start), query, frame);
}

}  // namespace homotopath
