// Internal to auto mode: a leg of the route in its own frame, where the leg runs from
// A = (0, 0) to B = (1, 1) (eqs. 12, 13 and 30 in the paper's normalised setting), its
// obstacle models there (Ob_i: eq. 4's circles, eq. 6's super-ellipses in the rational
// form) and what tracing it gave. The functions that build a leg are in leg.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/super_ellipse_math.hpp"
#include "homotopath/planner.hpp"
#include "planner/auto_mode/polyline.hpp"

namespace homotopath::auto_mode {

// The leg frame's start and goal.
constexpr Vec2d kLegStart{0, 0}, kLegGoal{1, 1};

// The leg frame: a -> (0, 0), b -> (1, 1), a rotation and a uniform scale.
struct LegFrame {
  Vec2d origin{};
  double cos_phi = 1, sin_phi = 0, scale = 1, phi = 0;

  LegFrame(Vec2d a, Vec2d b) : origin(a) {
    const Vec2d d = b - a;
    phi = kPi / 4 - std::atan2(d.y, d.x);
    cos_phi = std::cos(phi);
    sin_phi = std::sin(phi);
    scale = std::sqrt(2.0) / norm(d);
  }
  Vec2d to_leg(Vec2d p) const {
    const Vec2d d = p - origin;
    return {(cos_phi * d.x - sin_phi * d.y) * scale, (sin_phi * d.x + cos_phi * d.y) * scale};
  }
  Vec2d to_world(Vec2d q) const {
    const double x = q.x / scale, y = q.y / scale;
    return {origin.x + cos_phi * x + sin_phi * y, origin.y - sin_phi * x + cos_phi * y};
  }
};

// An obstacle model in a leg frame: the value of Ob_i and the data to build the field.
struct LegObstacle {
  bool circle = true;
  // The model holds the inflated obstacle (a circle, or a containing super-ellipse
  // not shrunk for the leg): a curve that keeps out of it keeps out of the obstacle.
  bool holds_obstacle = true;
  std::size_t index = 0;  // in Problem::obstacles
  Vec2d center{};
  double radius = 0, alpha = 0, beta = 0;
  // The super-ellipse's rotation in the leg frame (its angle plus the frame's), as a
  // cosine and sine: these run for every route sample.
  double cos_psi = 1, sin_psi = 0;
  int eta = 2;

  // Ob_i(p): eq. 4's circle, or the rational super-ellipse R = (S - 1) / B that the
  // leg's field uses for eq. 6.
  double ob(Vec2d p) const {
    if (circle) {
      const double dx = p.x - center.x, dy = p.y - center.y;
      return dx * dx + dy * dy - radius * radius;
    }
    const Vec2d s = scaled(p);
    return RationalSuperEllipse<double>(s.x, s.y, eta).value();
  }
  // N^2 for a super-ellipse, N = S^(1/(2 eta)) its norm of p (1 on the boundary).
  double norm_squared(Vec2d p) const {
    const Vec2d s = scaled(p);
    double u_odd, u_even, v_odd, v_even;
    odd_even_powers(s.x, eta, u_odd, u_even);
    odd_even_powers(s.y, eta, v_odd, v_even);
    return nth_root(u_even + v_even, eta);
  }
  // p in the super-ellipse's frame over its semi-axes: eq. 6's (u/alpha, v/beta).
  Vec2d scaled(Vec2d p) const {
    const double dx = p.x - center.x, dy = p.y - center.y;
    return {(dx * cos_psi + dy * sin_psi) / alpha, (-dx * sin_psi + dy * cos_psi) / beta};
  }
  // The point of the bounding box (super-ellipse) or circle nearest to p.
  Vec2d nearest_point(Vec2d p) const {
    const double dx = p.x - center.x, dy = p.y - center.y;
    if (circle) {
      const double d = std::max(std::hypot(dx, dy), 1e-300);
      return {center.x + dx * radius / d, center.y + dy * radius / d};
    }
    const double u = std::clamp(dx * cos_psi + dy * sin_psi, -alpha, alpha);
    const double v = std::clamp(-dx * sin_psi + dy * cos_psi, -beta, beta);
    return {center.x + u * cos_psi - v * sin_psi, center.y + u * sin_psi + v * cos_psi};
  }
  // The distance from p to the super-ellipse's bounding box (0 inside).
  double box_distance(Vec2d p) const {
    const double dx = p.x - center.x, dy = p.y - center.y;
    const double u = std::max(std::fabs(dx * cos_psi + dy * sin_psi) - alpha, 0.0);
    const double v = std::max(std::fabs(-dx * sin_psi + dy * cos_psi) - beta, 0.0);
    return std::hypot(u, v);
  }
  // f(|u|, |v|) at each point, u and v its coordinates in the obstacle's frame: a loop
  // without branches over all the points, which vectorises.
  template <class F>
  void at_points(const Polyline& points, ScratchVector<double>& out, F f) const {
    const Vec2d* __restrict q = points.data();
    double* __restrict o = out.data();
    const double center_x = center.x, center_y = center.y, cos_angle = cos_psi, sin_angle = sin_psi;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double dx = q[k].x - center_x, dy = q[k].y - center_y;
      o[k] = f(std::fabs(dx * cos_angle + dy * sin_angle),
               std::fabs(-dx * sin_angle + dy * cos_angle));
    }
  }
  // A lower bound of gap() for super-ellipses at each point, cheap: the larger of the
  // distances beyond the box's two slabs (negative inside them).
  void slab_gaps(const Polyline& points, ScratchVector<double>& out) const {
    at_points(points, out, [a = alpha, b = beta](double u, double v) {
      const double gu = u - a, gv = v - b;
      return gu < gv ? gv : gu;  // std::max(gu, gv)
    });
  }
  // A lower bound of norm_squared() at each point: the squared larger normalised
  // coordinate (the super-ellipse's norm is at least the largest coordinate).
  void norm_squared_bounds(const Polyline& points, ScratchVector<double>& out) const {
    at_points(points, out, [a = alpha, b = beta](double u, double v) {
      const double su = u / a, sv = v / b;
      const double m = su < sv ? sv : su;  // std::max(su, sv)
      return m * m;
    });
  }
  // Distance-like clearance (lower bound for circles, box distance for super-ellipses).
  double gap(Vec2d p) const {
    const double dx = p.x - center.x, dy = p.y - center.y;
    if (circle) return std::hypot(dx, dy) - radius;
    const double u = std::fabs(dx * cos_psi + dy * sin_psi) - alpha;
    const double v = std::fabs(-dx * sin_psi + dy * cos_psi) - beta;
    // The box distance, or where it is too small (inside the box, near a rounded
    // corner) the distance the norm N implies for a circle of the smaller semi-axis.
    const double n2 = norm_squared(p);
    if (n2 <= 1) return std::max(u, v);
    const double box = std::hypot(std::max(u, 0.0), std::max(v, 0.0));
    return std::max(box, std::min(alpha, beta) * (std::sqrt(n2) - 1));
  }
};

// A leg of the route in its frame.
struct Leg {
  Vec2d a, b;  // world
  LegFrame frame;
  Polyline route;  // leg frame, kLegStart .. kLegGoal
  double route_length = 0;
  double length_budget = 0;  // the longest curve traced
  long max_steps = 20000;    // the most tracking steps
  ScratchVector<LegObstacle> obstacles;
  // Route samples at most 0.02 apart and their segments' directions (with rectangles).
  Polyline dense, dense_direction;

  Leg(Vec2d from, Vec2d to) : a(from), b(to), frame(from, to) {}
};

// What tracing a leg gave.
struct LegOutcome {
  TrackStatus status = TrackStatus::tracking;
  Polyline path;  // world units, a .. b
  ScratchVector<double> lambda;
  PlanStats stats;
};

}  // namespace homotopath::auto_mode
