// The EHPPM planner on a world-unit Problem: normalisation, obstacle models, homotopy,
// spherical tracking, and the exact check of the result. plan() is the entry point;
// PreparedWorld plans many queries on one map.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "homotopath/barrier.hpp"
#include "homotopath/map_frame.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/problem.hpp"
#include "homotopath/sphere_tracker.hpp"

namespace homotopath {

/// Why a plan ended. `goal_reached` is the only success.
enum class PlanReason {
  goal_reached,
  corrector_failed,
  max_steps,
  left_workspace,
  closed_curve,
  collision,  ///< a step entered an obstacle model, or the path failed the exact check
  singular_point,
  time_limit,
  start_inside_model,  ///< the start is free but inside an obstacle's planning model
  goal_inside_model,
  step_size_too_small,  ///< adaptive step control: the radius fell below its minimum
  no_path_exists,       ///< auto mode: the free space does not connect start and goal
};
const char* to_string(PlanReason reason);
/// The reason a trace that ended with `status` gives (tracking counts as time_limit).
PlanReason reason_for(TrackStatus status);

/// The tracker's options in paper mode: the parameters' r0, Delta and variable radius
/// (eq. 37), err (eq. 26), jmax, theta (eq. 34), the reversal angle (eq. 28) and the
/// step budget; the rest at TrackerOptions' defaults. (Auto mode's legs use adaptive
/// step control with values of their own.)
TrackerOptions<double> paper_tracker_options(const PlannerParameters& parameters);

/// The uniform scale and shift between world and normalised coordinates:
/// normalised = (world - offset) * scale.
struct Normalisation {
  Vec2d offset{};
  double scale = 1;
  Vec2d to_normalised(Vec2d p) const {
    return {(p.x - offset.x) * scale, (p.y - offset.y) * scale};
  }
  Vec2d to_world(Vec2d p) const { return {p.x / scale + offset.x, p.y / scale + offset.y}; }
};

/// One obstacle as the planner models it, in world units (for pictures and reports).
struct ModelObstacle {
  ObstacleShape shape = ObstacleShape::circle;
  Vec2d center{};
  double radius = 0;           ///< circle: true radius + robot radius
  double alpha = 0, beta = 0;  ///< super-ellipse semi-axes
  double angle_deg = 0;
  int eta = 2;
  double repulsion = 0;  ///< p_i actually used (normalised units)
};

/// The wall time of one phase of a plan (PlanStats::phases).
struct PhaseTime {
  /// "validation", "model" (the obstacle models), "route search" (auto mode's shortest
  /// paths), "widening" (auto mode's route clearance), "tracking" (paper mode's curve),
  /// "legs" and "failed legs" (auto mode's curves: the legs that reached their target
  /// and passed the exact check, and the others), "blends" (auto mode's joins of the
  /// legs), "barrier" (auto mode's search for what walls the start off, on
  /// no_path_exists), "exact check".
  std::string phase;
  double ms = 0;  ///< summed over the phase's runs (auto mode may search several routes)
};

struct PlanStats {
  long steps = 0;
  long newton_iterations = 0;
  long reversals = 0;
  long rotations = 0;
  double time_ms = 0;
  /// The phases that ran, in the order each first ran, with their times: together they
  /// make up nearly all of time_ms (PreparedWorld: without the map's validation and
  /// models, made once). A plan whose budget ran out names the phase in its detail.
  std::vector<PhaseTime> phases;
};

/// One attempt of auto mode (a leg traced, or a retry) and how it ended.
struct PlanAttempt {
  std::string what;
  PlanReason reason = PlanReason::goal_reached;
  long steps = 0;
  double time_ms = 0;  ///< since the plan began
};

struct PlanResult {
  PlanReason reason = PlanReason::corrector_failed;
  std::string detail;          ///< human-readable explanation
  std::vector<Vec2d> path;     ///< world units; on success from start exactly to goal exactly
  std::vector<double> lambda;  ///< homotopy parameter of each path point
  double length = 0;
  double min_clearance = 0;  ///< see PathCheck::min_clearance
  PlanStats stats;
  PlannerParameters parameters;  ///< the values actually used
  Normalisation normalisation;
  std::vector<ModelObstacle> model;
  std::vector<PlanAttempt> attempts;  ///< auto mode: every leg traced and why each ended
  /// With no_path_exists: the obstacles and sides of the bounds that wall the start off
  /// from the goal (barrier.hpp), in world units.
  Barrier barrier;
  long legs = 1;  ///< homotopy curves joined into the path

  /// The goal was reached and the path passed check_path().
  bool success() const { return reason == PlanReason::goal_reached; }
};

struct PlanOptions {
  /// Wall-clock budget for the whole plan, every phase included (PhaseTime); <= 0, or
  /// 1e6 s and more, means none (max_steps still applies). A plan that runs out of it
  /// ends with PlanReason::time_limit.
  double time_limit_s = 1;
  /// Called after every tracking step (the trace): in paper mode in normalised
  /// coordinates; in auto mode in the frame of the leg being traced, where the leg
  /// runs from (0, 0) to (1, 1), with the step count restarting at each leg.
  std::function<void(const StepRecord<double>&)> on_step;
  /// Asked wherever the plan reads its clock, in every phase (e.g. OMPL's termination
  /// condition, or a robot's cancel button): returning true ends the plan as the time
  /// budget does, with PlanReason::time_limit and the phase in the detail.
  std::function<bool()> should_stop;
};

/// The semi-axes (alpha, beta) of the smallest super-ellipse of eq. 6 of sharpness eta
/// with equal margins, alpha = a + r + m and beta = b + r + m, that contains the
/// rectangle of half-sizes (a, b) inflated by r = `inflation` (a rounded rectangle):
/// RectangleModel::contain.
Vec2d containing_super_ellipse(double half_width, double half_height, double inflation, int eta);

/// The normalisation the planner uses for this problem: its bounds, or without them the
/// box of its start, its goal and the circles around its inflated obstacles, become a box
/// whose longer side is 1.
Normalisation normalisation_for(const Problem& problem);

/// The obstacle models the planner builds for this problem (world units): each circle
/// inflated by the robot radius (eq. 5), each rectangle a super-ellipse (eq. 6) as
/// parameters.rectangle_model says, with the repulsion p_i of eq. 4.
std::vector<ModelObstacle> obstacle_models(const Problem& problem,
                                           const PlannerParameters& parameters);

/// Plans a path. Throws InvalidInput (and only that) for invalid input; every
/// other outcome is a PlanResult. A success has passed check_path().
PlanResult plan(const Problem& problem, const PlannerParameters& parameters = {},
                const PlanOptions& options = {});

/// A map prepared for many plans: a robot that replans on a fixed map, or OMPL's
/// repeated solve() calls. The map and the parameters are checked, and the obstacle
/// models built, once; each plan() then takes a start and a goal and returns what
/// homotopath::plan() returns for the map with them (the same path, bit for bit).
class PreparedWorld {
 public:
  /// Throws InvalidInput for an invalid map or parameters. The world's start and goal
  /// are not used.
  explicit PreparedWorld(Problem world, const PlannerParameters& parameters = {});

  /// Throws InvalidInput for an invalid start or goal, as plan() does. Const: several
  /// threads may plan on one PreparedWorld at once.
  PlanResult plan(Vec2d start, Vec2d goal, const PlanOptions& options = {}) const;

  const Problem& world() const { return world_; }
  const PlannerParameters& parameters() const { return parameters_; }
  /// The obstacle models every plan uses (PlanResult::model).
  const std::vector<ModelObstacle>& model() const { return world_model_; }

 private:
  Problem world_;
  PlannerParameters parameters_;
  // The map in the frame every plan computes in (src/geometry/map_frame.hpp), and its
  // models.
  detail::MapExtent extent_;
  detail::MapFrame frame_;
  Problem framed_world_;
  std::vector<ModelObstacle> model_;
  std::vector<ModelObstacle> world_model_;
  std::vector<PreparedObstacle> obstacles_;
  double model_protrusion_ = 0;  // auto mode's route floor (auto_mode/model_protrusion.hpp)
};

}  // namespace homotopath
