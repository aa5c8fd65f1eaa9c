// The checks of a problem and the planner's parameters: validate(), and its two parts
// (validation.hpp) for PreparedWorld, which checks the map once and each query on its own.
// Every check throws InvalidInput naming the field.
#include "planner/validation.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/map_frame.hpp"
#include "geometry/number_text.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/problem.hpp"

namespace homotopath {

namespace {

// The checks take the field's name as text or as a function that makes it: a valid map
// builds no strings, however many obstacles it has.
std::string name_of(const char* name) {
  return name;
}
template <class MakeName>
std::string name_of(const MakeName& make_name) {
  return make_name();
}

template <class Name>
void require_finite(double v, const Name& field) {
  if (!std::isfinite(v)) throw InvalidInput(name_of(field), "must be a finite number");
}
template <class Name>
void require_finite(Vec2d v, const Name& field) {
  if (!std::isfinite(v.x)) throw InvalidInput(name_of(field) + "[0]", "must be a finite number");
  if (!std::isfinite(v.y)) throw InvalidInput(name_of(field) + "[1]", "must be a finite number");
}
template <class Name>
void require_positive(double v, const Name& field) {
  require_finite(v, field);
  if (!(v > 0))
    throw InvalidInput(name_of(field), "must be > 0 (got " + detail::number_text(v) + ")");
}

// The name of a field of obstacle i: obstacles[i].part.
auto obstacle_field(std::size_t i, const char* part) {
  return [i, part] { return "obstacles[" + std::to_string(i) + "]." + part; };
}

// The robot radius, the bounds and every obstacle's numbers.
void check_map_values(const Problem& problem) {
  require_finite(problem.robot_radius, "robot_radius");
  if (problem.robot_radius < 0) throw InvalidInput("robot_radius", "must be >= 0");
  if (problem.bounds) {
    require_finite(problem.bounds->min, "bounds.min");
    require_finite(problem.bounds->max, "bounds.max");
    if (!(problem.bounds->min.x < problem.bounds->max.x) ||
        !(problem.bounds->min.y < problem.bounds->max.y))
      throw InvalidInput("bounds", "min must be smaller than max in both coordinates");
  }
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const Obstacle& obstacle = problem.obstacles[i];
    require_finite(obstacle.center, obstacle_field(i, "center"));
    if (obstacle.shape == ObstacleShape::circle) {
      require_positive(obstacle.radius, obstacle_field(i, "radius"));
    } else {
      require_positive(obstacle.size.x, obstacle_field(i, "size[0]"));
      require_positive(obstacle.size.y, obstacle_field(i, "size[1]"));
      require_finite(obstacle.angle_deg, obstacle_field(i, "angle_deg"));
    }
    if (obstacle.repulsion) require_finite(*obstacle.repulsion, obstacle_field(i, "repulsion"));
  }
}

// The slopes of L1 and L2 (eqs. 9-10) and the tracker's parameters.
void check_parameters(const PlannerParameters& parameters) {
  require_finite(parameters.m1, "planner.m1");
  require_finite(parameters.m2, "planner.m2");
  if (parameters.m1 == parameters.m2)
    throw InvalidInput("planner.m2", "must differ from m1 (the lines must cross only at the goal)");
  // Auto mode's legs run from (0, 0) to (1, 1), where the line L1 of slope -m1
  // through the goal meets the diagonal at lambda = (y + m1 x) / (1 + m1).
  if (parameters.mode == PlannerMode::automatic && parameters.m1 == -1)
    throw InvalidInput("planner.m1", "must not be -1 in auto mode (each leg divides by 1 + m1)");
  require_positive(parameters.r0, "planner.r0");
  require_finite(parameters.delta, "planner.delta");
  if (parameters.delta < 1)
    throw InvalidInput("planner.delta", "must be >= 1 (eq. 37 keeps r in [r0, delta r0])");
  require_positive(parameters.tolerance, "planner.tolerance");
  if (parameters.max_newton < 1) throw InvalidInput("planner.max_newton", "must be >= 1");
  require_finite(parameters.rotation_deg, "planner.rotation_deg");
  if (!(parameters.rotation_deg > 0 && parameters.rotation_deg < 180))
    throw InvalidInput("planner.rotation_deg", "must be in (0, 180)");
  if (parameters.eta < 0 || parameters.eta > 32)
    throw InvalidInput("planner.eta", "must be an integer in [1, 32], or 0 for the mode's default");
  if (parameters.max_steps < 1) throw InvalidInput("planner.max_steps", "must be >= 1");
  require_finite(parameters.reversal_angle_deg, "planner.reversal_angle_deg");
  if (!(parameters.reversal_angle_deg > 0 && parameters.reversal_angle_deg < 180))
    throw InvalidInput("planner.reversal_angle_deg", "must be in (0, 180)");
  require_finite(parameters.clearance, "planner.clearance");
  if (!(parameters.clearance > 0)) throw InvalidInput("planner.clearance", "must be > 0");
  require_finite(parameters.large_map_route_weight, "planner.large_map_route_weight");
  if (!(parameters.large_map_route_weight >= 1))
    throw InvalidInput("planner.large_map_route_weight", "must be >= 1");
  require_finite(parameters.workspace_margin, "planner.workspace_margin");
  if (parameters.workspace_margin < 0)
    throw InvalidInput("planner.workspace_margin", "must be >= 0");
}

// `obstacles`: the problem's, prepared (a rotated rectangle's sine and cosine), or
// nullptr to prepare each one here.
void check_point_free(const Problem& problem, Vec2d point, const std::string& field,
                      const std::vector<PreparedObstacle>* obstacles, double length_to_world) {
  if (problem.bounds) {
    const Bounds& b = *problem.bounds;
    if (point.x < b.min.x || point.x > b.max.x || point.y < b.min.y || point.y > b.max.y)
      throw InvalidInput(field, "lies outside the bounds");
  }
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const double clearance = (obstacles ? point_distance(point, (*obstacles)[i])
                                        : point_distance(point, problem.obstacles[i])) -
                             problem.robot_radius;
    if (clearance < 0)
      throw InvalidInput(field, "lies inside obstacle " + std::to_string(i) +
                                    " inflated by the robot radius (clearance " +
                                    detail::number_text(clearance * length_to_world) + ")");
  }
}

}  // namespace

void validate(const Problem& problem, const PlannerParameters& parameters) {
  const detail::MapExtent extent = detail::validate_map(problem, parameters);
  const detail::MapFrame frame = detail::frame_for(detail::validate_query_values(problem, extent));
  // In the map's own frame no copy is needed (a large map's copy is megabytes).
  if (frame.identity)
    detail::validate_query(problem, parameters, nullptr, 1 / frame.scale);
  else
    detail::validate_query(detail::to_frame(problem, frame), parameters, nullptr, 1 / frame.scale);
}

namespace detail {

MapExtent validate_map(const Problem& problem, const PlannerParameters& parameters) {
  check_map_values(problem);
  const MapExtent extent = require_supported_range(problem);
  check_parameters(parameters);
  return extent;
}

FrameBox validate_query_values(const Problem& problem, const MapExtent& extent) {
  require_finite(problem.start, "start");
  require_finite(problem.goal, "goal");
  if (problem.start.x == problem.goal.x && problem.start.y == problem.goal.y)
    throw InvalidInput("goal", "equals the start");
  return require_supported_query(problem, extent);
}

void validate_query(const Problem& problem, const PlannerParameters& parameters,
                    const std::vector<PreparedObstacle>* obstacles, double length_to_world) {
  check_point_free(problem, problem.start, "start", obstacles, length_to_world);
  check_point_free(problem, problem.goal, "goal", obstacles, length_to_world);
  // Paper mode only: eq. 30 divides by b + m1 (a - x0) - y0, so the start must not lie
  // on L1. Auto mode traces every leg in its own frame, from (0, 0) to (1, 1), where the
  // denominator is 1 + m1 whatever the query's direction (validate_map refuses -1).
  if (parameters.mode != PlannerMode::paper) return;
  const Vec2d start = problem.start, goal = problem.goal;
  const double m1 = parameters.m1;
  const double denominator = goal.y + m1 * (goal.x - start.x) - start.y;
  if (!(std::fabs(denominator) >
        1e-12 * (1 + std::fabs(m1)) * (std::fabs(goal.x - start.x) + std::fabs(goal.y - start.y))))
    throw InvalidInput("planner.m1",
                       "puts the start on the line L1 through the goal (eq. 30 undefined)");
}

}  // namespace detail

}  // namespace homotopath
