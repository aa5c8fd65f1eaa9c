#include "homotopath/problem.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/map_frame.hpp"
#include "homotopath/path_check.hpp"
#include "planner/validation.hpp"

namespace homotopath {

const char* to_string(ObstacleShape shape) {
  return shape == ObstacleShape::circle ? "circle" : "rectangle";
}
const char* to_string(RectangleModel model) {
  return model == RectangleModel::contain ? "contain" : "paper";
}
const char* to_string(PlannerMode mode) {
  return mode == PlannerMode::automatic ? "auto" : "paper";
}

namespace {

// A number for a message, in few digits.
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// The checks take the field's name as text or as a function that makes it: a valid
// map of many obstacles then builds no strings (it did 800 per plan of 200 circles).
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
  if (!(v > 0)) throw InvalidInput(name_of(field), "must be > 0 (got " + short_number(v) + ")");
}

// The name of a field of obstacle i: obstacles[i].part.
auto obstacle_field(std::size_t i, const char* part) {
  return [i, part] { return "obstacles[" + std::to_string(i) + "]." + part; };
}

// `obstacles`: the problem's, prepared (a rotated rectangle's sine and cosine), or
// nullptr to prepare each one here.
void check_point_free(const Problem& p, Vec2d q, const std::string& field,
                      const std::vector<PreparedObstacle>* obstacles, double length_to_world) {
  if (p.bounds) {
    const Bounds& b = *p.bounds;
    if (q.x < b.min.x || q.x > b.max.x || q.y < b.min.y || q.y > b.max.y)
      throw InvalidInput(field, "lies outside the bounds");
  }
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const double d =
        (obstacles ? point_distance(q, (*obstacles)[i]) : point_distance(q, p.obstacles[i])) -
        p.robot_radius;
    if (d < 0)
      throw InvalidInput(field, "lies inside obstacle " + std::to_string(i) +
                                    " inflated by the robot radius (clearance " +
                                    short_number(d * length_to_world) + ")");
  }
}

}  // namespace

void validate(const Problem& p, const PlannerParameters& k) {
  const detail::MapExtent extent = detail::validate_map(p, k);
  const detail::MapFrame frame = detail::frame_for(detail::validate_query_values(p, extent));
  detail::validate_query(detail::to_frame(p, frame), k, nullptr, 1 / frame.scale);
}

namespace detail {

MapExtent validate_map(const Problem& p, const PlannerParameters& k) {
  require_finite(p.robot_radius, "robot_radius");
  if (p.robot_radius < 0) throw InvalidInput("robot_radius", "must be >= 0");
  if (p.bounds) {
    require_finite(p.bounds->min, "bounds.min");
    require_finite(p.bounds->max, "bounds.max");
    if (!(p.bounds->min.x < p.bounds->max.x) || !(p.bounds->min.y < p.bounds->max.y))
      throw InvalidInput("bounds", "min must be smaller than max in both coordinates");
  }
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    require_finite(o.center, obstacle_field(i, "center"));
    if (o.shape == ObstacleShape::circle) {
      require_positive(o.radius, obstacle_field(i, "radius"));
    } else {
      require_positive(o.size.x, obstacle_field(i, "size[0]"));
      require_positive(o.size.y, obstacle_field(i, "size[1]"));
      require_finite(o.angle_deg, obstacle_field(i, "angle_deg"));
    }
    if (o.repulsion) require_finite(*o.repulsion, obstacle_field(i, "repulsion"));
  }
  const MapExtent extent = require_supported_range(p);
  require_finite(k.m1, "planner.m1");
  require_finite(k.m2, "planner.m2");
  if (k.m1 == k.m2)
    throw InvalidInput("planner.m2", "must differ from m1 (the lines must cross only at the goal)");
  // Auto mode's legs run from (0, 0) to (1, 1), where the line L1 of slope -m1
  // through the goal meets the diagonal at lambda = (y + m1 x) / (1 + m1).
  if (k.mode == PlannerMode::automatic && k.m1 == -1)
    throw InvalidInput("planner.m1", "must not be -1 in auto mode (each leg divides by 1 + m1)");
  require_positive(k.r0, "planner.r0");
  require_finite(k.delta, "planner.delta");
  if (k.delta < 1)
    throw InvalidInput("planner.delta", "must be >= 1 (eq. 37 keeps r in [r0, delta r0])");
  require_positive(k.tolerance, "planner.tolerance");
  if (k.max_newton < 1) throw InvalidInput("planner.max_newton", "must be >= 1");
  require_finite(k.rotation_deg, "planner.rotation_deg");
  if (!(k.rotation_deg > 0 && k.rotation_deg < 180))
    throw InvalidInput("planner.rotation_deg", "must be in (0, 180)");
  if (k.eta < 0 || k.eta > 32)
    throw InvalidInput("planner.eta", "must be an integer in [1, 32], or 0 for the mode's default");
  if (k.max_steps < 1) throw InvalidInput("planner.max_steps", "must be >= 1");
  require_finite(k.reversal_angle_deg, "planner.reversal_angle_deg");
  if (!(k.reversal_angle_deg > 0 && k.reversal_angle_deg < 180))
    throw InvalidInput("planner.reversal_angle_deg", "must be in (0, 180)");
  require_finite(k.clearance, "planner.clearance");
  if (!(k.clearance > 0)) throw InvalidInput("planner.clearance", "must be > 0");
  require_finite(k.workspace_margin, "planner.workspace_margin");
  if (k.workspace_margin < 0) throw InvalidInput("planner.workspace_margin", "must be >= 0");
  return extent;
}

FrameBox validate_query_values(const Problem& p, const MapExtent& extent) {
  require_finite(p.start, "start");
  require_finite(p.goal, "goal");
  if (p.start.x == p.goal.x && p.start.y == p.goal.y)
    throw InvalidInput("goal", "equals the start");
  return require_supported_query(p, extent);
}

void validate_query(const Problem& p, const PlannerParameters& k,
                    const std::vector<PreparedObstacle>* obstacles, double length_to_world) {
  check_point_free(p, p.start, "start", obstacles, length_to_world);
  check_point_free(p, p.goal, "goal", obstacles, length_to_world);
  // Paper mode only: eq. 30 divides by b + m1 (a - x0) - y0, so the start must not lie
  // on L1. Auto mode traces every leg in its own frame, from (0, 0) to (1, 1), where the
  // denominator is 1 + m1 whatever the query's direction (validate_map refuses -1).
  if (k.mode != PlannerMode::paper) return;
  const double den = p.goal.y + k.m1 * (p.goal.x - p.start.x) - p.start.y;
  if (!(std::fabs(den) > 1e-12 * (1 + std::fabs(k.m1)) *
                             (std::fabs(p.goal.x - p.start.x) + std::fabs(p.goal.y - p.start.y))))
    throw InvalidInput("planner.m1",
                       "puts the start on the line L1 through the goal (eq. 30 undefined)");
}

}  // namespace detail

}  // namespace homotopath
