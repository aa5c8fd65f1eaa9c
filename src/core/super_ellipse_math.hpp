// Internal: the powers and roots of the super-ellipse (eq. 6), shared by the field
// (obstacle_field.cpp) and auto mode's leg models (planner/auto_mode/leg.hpp). No I/O, no heap.
#pragma once

#include <cmath>

namespace homotopath {

/// s^(2 eta - 1) and s^(2 eta) for an integer eta >= 1, by products.
template <class T>
inline void odd_even_powers(T s, int eta, T& odd, T& even) {
  const T s2 = s * s;
  T q = T(1);
  for (int k = 1; k < eta; ++k) q *= s2;
  odd = s * q;
  even = s2 * q;
}

/// The rational model function of a super-ellipse (auto mode), R = (S - 1) / B, with
/// a = u/alpha, b = v/beta (the scaled rotated coordinates of eq. 6),
/// S = a^(2 eta) + b^(2 eta) and B = a^(2 eta - 2) + b^(2 eta - 2) + eta - 1: zero on
/// the super-ellipse S = 1, negative inside, and growing like a squared distance far
/// away, as a circle's C (eq. 5) does, where eq. 6's S - 1 grows like distance^(2 eta).
/// On the boundary B is about eta, so R's slope there is that of S^(1/eta) - 1, the
/// form of S^(1/eta) - 1; R and its gradient take one division (p / R = p B / A) where
/// that form takes log2(eta) square roots and two (docs/auto-mode.md, § 3). `numerator` and
/// `denominator` are A = S - 1 and B; `ga` and `gb` are A_a B - A B_a and A_b B - A B_b
/// (subscripts: partial derivatives), so that d(p / R)/da = -p ga / A^2.
template <class T>
struct RationalSuperEllipse {
  T numerator, denominator, ga, gb;
  RationalSuperEllipse(T a, T b, int eta) {
    const T a2 = a * a, b2 = b * b;
    T pa = T(1), pb = T(1);  // a^(2 eta - 4), b^(2 eta - 4)
    for (int k = 2; k < eta; ++k) {
      pa *= a2;
      pb *= b2;
    }
    const T qa = eta >= 2 ? a2 * pa : T(1), qb = eta >= 2 ? b2 * pb : T(1);  // ^(2 eta - 2)
    numerator = a2 * qa + b2 * qb - T(1);
    denominator = qa + qb + T(eta - 1);
    const T two_eta = T(2 * eta), two_eta_2 = T(2 * eta - 2);
    ga = two_eta * a * qa * denominator - numerator * two_eta_2 * a * pa;
    gb = two_eta * b * qb * denominator - numerator * two_eta_2 * b * pb;
  }
  T value() const { return numerator / denominator; }
};

/// s^(1/n) for s >= 0: repeated square roots when n is a power of two (eta = 2, 4, 8,
/// 16), several times cheaper than pow, which would dominate auto mode's time in rooms.
template <class T>
inline T nth_root(T s, int n) {
  if (n > 0 && (n & (n - 1)) == 0) {
    for (; n > 1; n >>= 1) s = std::sqrt(s);
    return s;
  }
  return std::pow(s, T(1) / T(n));
}

}  // namespace homotopath
