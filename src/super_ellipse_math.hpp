// Internal: the powers and roots of the super-ellipse (eq. 6), shared by the field
// (obstacle_field.cpp) and auto mode's leg models (auto_planner.cpp). No I/O, no heap.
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

/// s^(1/n) for s >= 0: repeated square roots when n is a power of two (eta = 2, 4, 8,
/// 16), several times cheaper than pow, which dominated auto mode's time in rooms.
template <class T>
inline T nth_root(T s, int n) {
  if (n > 0 && (n & (n - 1)) == 0) {
    for (; n > 1; n >>= 1) s = std::sqrt(s);
    return s;
  }
  return std::pow(s, T(1) / T(n));
}

}  // namespace homotopath
