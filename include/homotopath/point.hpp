// Small value types of the numerical core: points of the plane and of the
// homotopy space (x, y, lambda). Header-only, no allocation, no I/O.
#pragma once

#include <cmath>

namespace homotopath {

/// pi to the precision of a double (the angles of the core's inputs are in degrees).
inline constexpr double kPi = 3.14159265358979323846;

/// A point or vector of the plane.
template <class T>
struct Vec2 {
  T x{};
  T y{};

  constexpr Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(T s) const { return {x * s, y * s}; }
};

template <class T>
constexpr T dot(const Vec2<T>& a, const Vec2<T>& b) {
  return a.x * b.x + a.y * b.y;
}

/// The z component of the 3-D cross product: > 0 when b is counter-clockwise of a.
template <class T>
constexpr T cross(const Vec2<T>& a, const Vec2<T>& b) {
  return a.x * b.y - a.y * b.x;
}

template <class T>
inline T norm(const Vec2<T>& a) {
  return std::sqrt(dot(a, a));
}

/// A point or vector of the homotopy space (x, y, lambda) of eq. 13.
template <class T>
struct Point3 {
  T x{};
  T y{};
  T lambda{};

  constexpr Point3 operator+(const Point3& o) const {
    return {x + o.x, y + o.y, lambda + o.lambda};
  }
  constexpr Point3 operator-(const Point3& o) const {
    return {x - o.x, y - o.y, lambda - o.lambda};
  }
  constexpr Point3 operator*(T s) const { return {x * s, y * s, lambda * s}; }
};

template <class T>
constexpr T dot(const Point3<T>& a, const Point3<T>& b) {
  return a.x * b.x + a.y * b.y + a.lambda * b.lambda;
}

template <class T>
constexpr Point3<T> cross(const Point3<T>& a, const Point3<T>& b) {
  return {a.y * b.lambda - a.lambda * b.y, a.lambda * b.x - a.x * b.lambda, a.x * b.y - a.y * b.x};
}

template <class T>
inline T norm(const Point3<T>& a) {
  return std::sqrt(dot(a, a));
}

template <class T>
inline bool is_finite(const Point3<T>& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.lambda);
}

}  // namespace homotopath
