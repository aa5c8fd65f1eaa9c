// The obstacle models of the field W (eq. 4): each circle inflated by the robot radius
// (eq. 5) and each rectangle as a rotated super-ellipse (eq. 6), either with the
// rectangle's inflated half-sizes as semi-axes or as the smallest super-ellipse that
// contains the inflated rectangle.
#include "planner/obstacle_models.hpp"

#include <algorithm>
#include <cmath>

namespace homotopath {

namespace {

// p_i of eq. 4 when the map gives none (Section VII-C).
double default_repulsion(const Obstacle& obstacle) {
  return obstacle.shape == ObstacleShape::circle ? 1e-4 : 1.0;
}

// s^n by squaring.
double power(double s, int n) {
  double r = 1;
  for (; n > 0; n >>= 1, s *= s)
    if (n & 1) r *= s;
  return r;
}

// The margin m >= 0 at which the point (p, q) lies on the super-ellipse of eq. 6 with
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

// The model of one obstacle (eq. 5 or eq. 6), in the problem's units.
ModelObstacle model_of(const Obstacle& obstacle, const Problem& problem,
                       const PlannerParameters& parameters) {
  ModelObstacle model;
  model.shape = obstacle.shape;
  model.center = obstacle.center;
  model.repulsion = obstacle.repulsion.value_or(default_repulsion(obstacle));
  model.eta = parameters.resolved_eta();
  if (obstacle.shape == ObstacleShape::circle) {
    model.radius = obstacle.radius + problem.robot_radius;
    return model;
  }
  model.angle_deg = obstacle.angle_deg;
  const double half_width = obstacle.size.x / 2, half_height = obstacle.size.y / 2;
  if (parameters.rectangle_model == RectangleModel::contain) {
    const Vec2d semi_axes = containing_super_ellipse(half_width, half_height, problem.robot_radius,
                                                     parameters.resolved_eta());
    model.alpha = semi_axes.x;
    model.beta = semi_axes.y;
  } else {
    model.alpha = half_width + problem.robot_radius;
    model.beta = half_height + problem.robot_radius;
  }
  return model;
}

}  // namespace

// The inflated rectangle's corner is a quarter arc of radius r about (a, b). The polygon
// of kTangents + 1 tangent lines to that arc contains it, and the super-ellipse of eq. 6
// is convex: containing the polygon's vertices (and the arc's ends) is enough. They lie
// r / cos(pi / (4 kTangents)) from the corner, which overstates r by 0.12%.
Vec2d containing_super_ellipse(double a, double b, double r, int eta) {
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

std::vector<ModelObstacle> obstacle_models(const Problem& problem,
                                           const PlannerParameters& parameters) {
  return detail::obstacle_models_within(problem, parameters, detail::Deadline()).models;
}

namespace detail {

ObstacleModels obstacle_models_within(const Problem& problem, const PlannerParameters& parameters,
                                      const Deadline& deadline) {
  ObstacleModels out;
  out.models.reserve(problem.obstacles.size());
  DeadlinePoll poll(deadline, 256);
  for (const Obstacle& obstacle : problem.obstacles) {
    if (poll.passed()) {
      out.complete = false;
      return out;
    }
    out.models.push_back(model_of(obstacle, problem, parameters));
  }
  return out;
}

}  // namespace detail

}  // namespace homotopath
