// The obstacle term W of EHPPM (eq. 4 with the quotient of eq. 42):
//   W(x, y) = sum_i p_i / Ob_i(x, y),
// with circles Ob_i = C_i (eq. 5) and rotated super-ellipses Ob_i = R_i (eq. 6).
//
// The field does not own memory: obstacles live in structure-of-arrays buffers
// that the caller provides (std::vector on a PC, static arrays on a
// microcontroller), so the hot loop runs over contiguous arrays that the
// compiler vectorises and nothing is allocated while tracking.
#pragma once

#include <cstddef>

namespace homotopath {

/// Caller-owned storage for circles, one array per coefficient.
template <class T>
struct CircleBuffer {
  T* cx = nullptr;
  T* cy = nullptr;
  T* radius_sq = nullptr;  ///< rc_i^2 of eq. 5 (already inflated by the robot radius)
  T* repulsion = nullptr;  ///< p_i of eq. 4
  std::size_t capacity = 0;
};

/// Caller-owned storage for rotated super-ellipses (eq. 6).
template <class T>
struct SuperEllipseBuffer {
  T* cx = nullptr;
  T* cy = nullptr;
  T* cos_psi = nullptr;
  T* sin_psi = nullptr;
  T* inv_alpha = nullptr;  ///< 1/alpha: alpha is the semi-axis along the rotated u axis
  T* inv_beta = nullptr;   ///< 1/beta: beta is the semi-axis along the rotated v axis
  T* repulsion = nullptr;
  std::size_t capacity = 0;
};

/// W and its gradient at one point.
template <class T>
struct FieldValue {
  T w{};
  T dw_dx{};
  T dw_dy{};
};

/// Which obstacle a point lies in, if any (smallest index first).
struct ObstacleHit {
  bool inside = false;
  bool is_circle = false;
  std::size_t index = 0;  ///< index among the circles or among the super-ellipses
};

template <class T>
class ObstacleField {
 public:
  /// eta is the sharpness of eq. 6 (the paper uses 2); an integer >= 1 so that
  /// the powers are products, with no pow() in the hot loop.
  ObstacleField(CircleBuffer<T> circles, SuperEllipseBuffer<T> ellipses, int eta = 2);

  /// Appends a circle; false when the buffer is full.
  bool add_circle(T cx, T cy, T radius, T repulsion);
  /// Appends a super-ellipse with semi-axes alpha, beta rotated by psi (radians).
  bool add_super_ellipse(T cx, T cy, T alpha, T beta, T psi, T repulsion);
  /// The same with psi given by its cosine and sine (a caller that has them saves the
  /// trigonometry).
  bool add_super_ellipse(T cx, T cy, T alpha, T beta, T cos_psi, T sin_psi, T repulsion);
  void clear() { circle_count_ = ellipse_count_ = 0; }

  std::size_t circle_count() const { return circle_count_; }
  std::size_t super_ellipse_count() const { return ellipse_count_; }
  std::size_t size() const { return circle_count_ + ellipse_count_; }
  int eta() const { return eta_; }

  /// Use R = (S - 1) / ((u/alpha)^(2 eta - 2) + (v/beta)^(2 eta - 2) + eta - 1) for
  /// the super-ellipses instead of eq. 6's R = S - 1 (S = (u/alpha)^(2 eta) +
  /// (v/beta)^(2 eta)): the same shape, but a field that falls off like a circle's, not
  /// like distance^(-2 eta), for one division per obstacle. Auto mode uses it.
  void set_rational_super_ellipses(bool on) { rational_ = on; }
  bool rational_super_ellipses() const { return rational_; }

  /// W(x, y) and its gradient (eqs. 4-6). Cost is linear in the number of obstacles.
  FieldValue<T> evaluate(T x, T y) const;

  /// Ob_i(x, y) of circle i (eq. 5) and super-ellipse i (eq. 6).
  T circle_function(std::size_t i, T x, T y) const;
  T super_ellipse_function(std::size_t i, T x, T y) const;

  /// The first obstacle whose model function is <= 0 at (x, y).
  ObstacleHit first_containing(T x, T y) const;

  /// A lower bound of the distance from (x, y) to the nearest obstacle model:
  /// exact for circles; for super-ellipses the larger of the distance to the
  /// bounding box and (N - 1) min(alpha, beta), N = S^(1/(2 eta)) (a Lipschitz
  /// bound). <= 0 inside; +inf without obstacles.
  T clearance(T x, T y) const;

  const CircleBuffer<T>& circles() const { return circles_; }
  const SuperEllipseBuffer<T>& super_ellipses() const { return ellipses_; }

 private:
  // clearance() for the super-ellipses, below `best`; Eta > 0 fixes eta at compile time.
  template <int Eta>
  T super_ellipse_clearance(T x, T y, T best) const;

  CircleBuffer<T> circles_;
  SuperEllipseBuffer<T> ellipses_;
  std::size_t circle_count_ = 0;
  std::size_t ellipse_count_ = 0;
  int eta_ = 2;
  bool rational_ = false;
};

extern template class ObstacleField<float>;
extern template class ObstacleField<double>;

}  // namespace homotopath
