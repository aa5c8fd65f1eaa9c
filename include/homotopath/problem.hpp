// A planning problem in world units (e.g. metres) and the planner's parameters.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopath/point.hpp"

namespace homotopath {

using Vec2d = Vec2<double>;

enum class ObstacleShape { circle, rectangle };

/// A true obstacle shape. The robot is a disc of Problem::robot_radius.
struct Obstacle {
  ObstacleShape shape = ObstacleShape::circle;
  Vec2d center{};
  double radius = 0;     ///< circle radius
  Vec2d size{};          ///< rectangle full width and height
  double angle_deg = 0;  ///< rectangle rotation about its centre, counter-clockwise
  /// p_i of eq. 4 in normalised units; empty means the default for the shape
  /// (1e-4 for circles, 1 for rectangles, Section VII-C).
  std::optional<double> repulsion;

  static Obstacle circle(Vec2d center, double radius, std::optional<double> repulsion = {}) {
    Obstacle obstacle;
    obstacle.center = center;
    obstacle.radius = radius;
    obstacle.repulsion = repulsion;
    return obstacle;
  }
  static Obstacle rectangle(Vec2d center, Vec2d size, double angle_deg = 0,
                            std::optional<double> repulsion = {}) {
    Obstacle obstacle;
    obstacle.shape = ObstacleShape::rectangle;
    obstacle.center = center;
    obstacle.size = size;
    obstacle.angle_deg = angle_deg;
    obstacle.repulsion = repulsion;
    return obstacle;
  }
};

struct Bounds {
  Vec2d min{};
  Vec2d max{};
};

struct Problem {
  std::string name;
  Vec2d start{};
  Vec2d goal{};
  double robot_radius = 0;
  std::optional<Bounds> bounds;  ///< the robot's centre must stay inside
  std::vector<Obstacle> obstacles;
};

/// How the planner traces its path. Files name them "auto" and "paper".
enum class PlannerMode {
  automatic,  ///< no hand-set parameters (route, automatic repulsions, adaptive steps)
  paper,      ///< the paper's method with the map's repulsions and slopes
};

/// How a rectangle becomes a super-ellipse (eq. 6). Files name them "contain" and "paper".
enum class RectangleModel {
  /// The smallest equal-margin super-ellipse containing the inflated rectangle
  /// (containing_super_ellipse()).
  contain,
  /// The paper's semi-axes, alpha = w/2 + robot radius and beta = h/2 + robot radius: the
  /// super-ellipse inscribed in the box of the inflated rectangle. The rectangle's
  /// corners stick out of it; the exact check refuses a path through them.
  inscribed,
};

/// Planner parameters with the paper's values as defaults. Lengths (r0,
/// workspace_margin) are in normalised units, where the workspace is the unit square.
/// Maps of more than this many obstacles are large: auto mode's route search there uses
/// PlannerParameters::large_map_route_weight.
inline constexpr std::size_t kLargeMapObstacles = 2000;

struct PlannerParameters {
  PlannerMode mode = PlannerMode::automatic;
  double m1 = 1;                ///< slope of L1 (eq. 9); Section VII-B prefers m1 = 1, m2 = 4
  double m2 = 4;                ///< slope of L2 (eq. 10)
  double r0 = 0.01;             ///< initial sphere radius
  double delta = 2;             ///< maximum growth factor of eq. 37
  double tolerance = 1e-6;      ///< err of eq. 26
  int max_newton = 40;          ///< jmax
  double rotation_deg = 45;     ///< theta of the reversal correction
  bool variable_radius = true;  ///< eq. 37 (true) or fixed radius r0
  /// Super-ellipse sharpness of eq. 6; 0 picks the mode's default: 2 in paper
  /// mode (the paper's value), 8 in auto mode (a tighter model, see README).
  int eta = 0;
  long max_steps = 100000;
  RectangleModel rectangle_model = RectangleModel::contain;
  double reversal_angle_deg = 60;  ///< eq. 28 tolerance, see TrackerOptions
  double workspace_margin = 0.5;   ///< without bounds: how far the curve may leave the map's box
  /// Auto mode: the room the route gets from the inflated obstacles and the bounds
  /// where the free space has it (normalised units); the second route keeps it, or a
  /// quarter or a twentieth of it, everywhere. On a map of more than kLargeMapObstacles
  /// obstacles the room is at most what lengthens the route by about 0.5 % (a dense
  /// field's shortest route turns by hundreds of radians, and room on every turn adds up).
  double clearance = 0.01;
  /// Auto mode, on maps of more than kLargeMapObstacles obstacles: the weight of the
  /// route search's A* heuristic. The route is then at most this many times as long as
  /// the shortest, and found with far fewer graph nodes; 1 searches the shortest route
  /// on every map. Smaller maps always search the shortest.
  double large_map_route_weight = 1.05;

  /// eta with 0 resolved to the mode's default.
  int resolved_eta() const { return eta > 0 ? eta : mode == PlannerMode::automatic ? 8 : 2; }

  /// The paper's method with the paper's defaults.
  static PlannerParameters paper_mode() {
    PlannerParameters parameters;
    parameters.mode = PlannerMode::paper;
    return parameters;
  }
};

/// Invalid input: names the field ("obstacles[3].radius") and what is wrong.
class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(std::string field, const std::string& message)
      : std::invalid_argument(field.empty() ? message : field + ": " + message),
        field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Throws InvalidInput for a problem or parameters the planner cannot accept:
/// non-finite numbers, radius or size <= 0, start == goal, start or goal inside an
/// inflated obstacle or outside the bounds, bounds with min >= max, m1 == m2,
/// r0 <= 0, max_newton < 1, the other parameter ranges, and in paper mode a start on
/// the line L1 through the goal (eq. 30).
void validate(const Problem& problem, const PlannerParameters& parameters);

const char* to_string(ObstacleShape shape);
const char* to_string(RectangleModel model);
const char* to_string(PlannerMode mode);

}  // namespace homotopath
