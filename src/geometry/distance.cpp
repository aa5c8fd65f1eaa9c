// The exact distances of distance.hpp: point and segment to circle (by the centre) and to
// rotated rectangle (in the rectangle's frame: the signed distance to a box and a
// Liang-Barsky clip of the segment).
#include "homotopath/distance.hpp"

#include <algorithm>
#include <cmath>

namespace homotopath {

namespace {

// A point in the rectangle's frame: u along the rotated width, v along the height.
Vec2d to_local(const PreparedObstacle& obstacle, Vec2d p) {
  const Vec2d d = p - obstacle.center;
  return {d.x * obstacle.cos_angle + d.y * obstacle.sin_angle,
          -d.x * obstacle.sin_angle + d.y * obstacle.cos_angle};
}

// Signed distance to the axis-aligned box [-hw, hw] x [-hh, hh].
double box_signed_distance(Vec2d p, double hw, double hh) {
  const double qx = std::fabs(p.x) - hw, qy = std::fabs(p.y) - hh;
  const double outside = norm(Vec2d{std::max(qx, 0.0), std::max(qy, 0.0)});
  return outside + std::min(std::max(qx, qy), 0.0);
}

// Liang-Barsky: the parameter interval of segment a + t (b - a) inside the box.
bool clip_to_box(Vec2d a, Vec2d b, double hw, double hh, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double s[2] = {a.x, a.y};
  const double h[2] = {hw, hh};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (std::fabs(s[axis]) > h[axis]) return false;
      continue;
    }
    double ta = (-h[axis] - s[axis]) / d[axis], tb = (h[axis] - s[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Whether the segment lies wholly beyond one side of the box (then it misses it: a
// test without the clipping's divisions).
bool beside_box(Vec2d a, Vec2d b, double hw, double hh) {
  return (a.x > hw && b.x > hw) || (a.x < -hw && b.x < -hw) || (a.y > hh && b.y > hh) ||
         (a.y < -hh && b.y < -hh);
}

double segment_box_distance(Vec2d a, Vec2d b, double hw, double hh) {
  double t0, t1;
  if (!beside_box(a, b, hw, hh) && clip_to_box(a, b, hw, hh, t0, t1)) {
    // Inside, the signed distance max(|u| - hw, |v| - hh) is piecewise linear in t:
    // its minimum is at the clip ends or where a piece changes.
    const Vec2d d = b - a;
    double candidates[8] = {t0, t1};
    int n = 2;
    if (d.x != 0) candidates[n++] = -a.x / d.x;
    if (d.y != 0) candidates[n++] = -a.y / d.y;
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2) {
        // su u - hw = sv v - hh
        const double den = su * d.x - sv * d.y;
        if (den != 0) candidates[n++] = (sv * a.y - su * a.x + hw - hh) / den;
      }
    double best = 0;
    for (int i = 0; i < n; ++i) {
      const double t = candidates[i];
      if (t < t0 || t > t1) continue;
      best = std::min(best, box_signed_distance({a.x + t * d.x, a.y + t * d.y}, hw, hh));
    }
    return best;
  }
  double best = std::min(box_signed_distance(a, hw, hh), box_signed_distance(b, hw, hh));
  const Vec2d corners[4] = {{hw, hh}, {-hw, hh}, {-hw, -hh}, {hw, -hh}};
  for (const Vec2d& c : corners) best = std::min(best, point_segment_distance(c, a, b));
  return best;
}

}  // namespace

PreparedObstacle::PreparedObstacle(const Obstacle& obstacle)
    : circle(obstacle.shape == ObstacleShape::circle),
      center(obstacle.center),
      radius(obstacle.radius) {
  if (circle) {
    extent = {radius, radius};
    return;
  }
  half_width = obstacle.size.x / 2;
  half_height = obstacle.size.y / 2;
  // Axis-aligned walls are common: no trigonometry for them (cos 0 and sin 0 are exact).
  if (obstacle.angle_deg == 0) {
    extent = {half_width, half_height};
    return;
  }
  const double psi = obstacle.angle_deg * kPi / 180;
  cos_angle = std::cos(psi);
  sin_angle = std::sin(psi);
  const double c = std::fabs(cos_angle), s = std::fabs(sin_angle);
  // A rounding margin: the box must hold the rectangle, not cut its corners.
  extent = Vec2d{c * half_width + s * half_height, s * half_width + c * half_height} * (1 + 1e-12);
}

std::vector<PreparedObstacle> prepare_obstacles(const std::vector<Obstacle>& obstacles) {
  return {obstacles.begin(), obstacles.end()};
}

double point_distance(Vec2d p, const PreparedObstacle& obstacle) {
  if (obstacle.circle) return norm(p - obstacle.center) - obstacle.radius;
  return box_signed_distance(to_local(obstacle, p), obstacle.half_width, obstacle.half_height);
}

double segment_distance(Vec2d a, Vec2d b, const PreparedObstacle& obstacle) {
  if (obstacle.circle) return point_segment_distance(obstacle.center, a, b) - obstacle.radius;
  return segment_box_distance(to_local(obstacle, a), to_local(obstacle, b), obstacle.half_width,
                              obstacle.half_height);
}

bool segment_within(Vec2d a, Vec2d b, const PreparedObstacle& obstacle, double distance) {
  // A coordinate gap beyond `distance` between the segment's box and the shape's is a
  // lower bound of the distance (most calls, from chords and routes, end here).
  const double reach_x = obstacle.extent.x + distance, reach_y = obstacle.extent.y + distance;
  if (std::min(a.x, b.x) - obstacle.center.x > reach_x ||
      obstacle.center.x - std::max(a.x, b.x) > reach_x ||
      std::min(a.y, b.y) - obstacle.center.y > reach_y ||
      obstacle.center.y - std::max(a.y, b.y) > reach_y)
    return false;
  if (obstacle.circle || !(distance > 0)) return segment_distance(a, b, obstacle) < distance;
  // Chebyshev distance <= Euclidean: a segment that misses the box grown by `distance`
  // on every side is no nearer than that; one that meets the box itself is at 0.
  const Vec2d la = to_local(obstacle, a), lb = to_local(obstacle, b);
  // The same gap test in the rectangle's frame (a rotated one's box above is loose).
  const double grown_x = obstacle.half_width + distance, grown_y = obstacle.half_height + distance;
  double t0, t1;
  if (beside_box(la, lb, grown_x, grown_y) || !clip_to_box(la, lb, grown_x, grown_y, t0, t1))
    return false;
  // A segment that meets the box has a distance <= 0 < distance.
  return segment_box_distance(la, lb, obstacle.half_width, obstacle.half_height) < distance;
}

double point_distance(Vec2d p, const Obstacle& obstacle) {
  return point_distance(p, PreparedObstacle(obstacle));
}

double segment_distance(Vec2d a, Vec2d b, const Obstacle& obstacle) {
  return segment_distance(a, b, PreparedObstacle(obstacle));
}

}  // namespace homotopath
