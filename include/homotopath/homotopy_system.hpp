// The Newton homotopy of EHPPM (eqs. 9-13):
//   L_k(x, y) = -y - m_k x + (b + m_k a)                 (eqs. 9, 10)
//   f1 = L1,  f2 = L2 + W - Q,  Q = W(a, b)               (eqs. 11, 12)
//   H_k(x, y, lambda) = f_k(x, y) - (1 - lambda) f_k(x0, y0)   (eq. 13)
// with start A = (x0, y0) and goal B = (a, b). The curve H = 0 runs from
// (A, 0) to (B, 1).
#pragma once

#include "homotopath/obstacle_field.hpp"
#include "homotopath/point.hpp"

namespace homotopath {

/// H and its 2x3 Jacobian dH/d(x, y, lambda) at one point; rows as Point3.
template <class T>
struct HomotopyValue {
  T h1{};
  T h2{};
  Point3<T> dh1{};  ///< (dH1/dx, dH1/dy, dH1/dlambda)
  Point3<T> dh2{};  ///< (dH2/dx, dH2/dy, dH2/dlambda)
};

template <class T>
class HomotopySystem {
 public:
  /// The field must outlive the system. Requires m1 != m2 (the lines must cross
  /// only at B) and b + m1 (a - x0) - y0 != 0 (eq. 30 must be defined).
  HomotopySystem(const ObstacleField<T>& field, Vec2<T> start, Vec2<T> goal, T m1, T m2);

  HomotopyValue<T> evaluate(const Point3<T>& p) const;

  /// lambda of the point (x, y) of the plane H1 = 0 (eq. 30).
  T lambda_on_plane(T x, T y) const { return (y + m1_ * x - c1_) / lambda_den_; }

  /// sg of eq. 20: -1 when m1 > m2, +1 when m2 > m1.
  T sg() const { return m1_ > m2_ ? T(-1) : T(1); }

  Point3<T> start_point() const { return {start_.x, start_.y, T(0)}; }
  Point3<T> goal_point() const { return {goal_.x, goal_.y, T(1)}; }
  Vec2<T> start() const { return start_; }
  Vec2<T> goal() const { return goal_; }
  T m1() const { return m1_; }
  T m2() const { return m2_; }
  T q() const { return q_; }           ///< Q = W(a, b)
  T f1_start() const { return f1a_; }  ///< f1(x0, y0)
  T f2_start() const { return f2a_; }  ///< f2(x0, y0)
  const ObstacleField<T>& field() const { return *field_; }

 private:
  const ObstacleField<T>* field_;
  Vec2<T> start_, goal_;
  T m1_, m2_;
  T q_ = 0, f1a_ = 0, f2a_ = 0;
  T c1_ = 0, lambda_den_ = 1;  // eq. 30: y0 + m1 x0 and b + m1 (a - x0) - y0
};

extern template class HomotopySystem<float>;
extern template class HomotopySystem<double>;

}  // namespace homotopath
