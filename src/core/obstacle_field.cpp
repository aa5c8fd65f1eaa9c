#include "homotopath/obstacle_field.hpp"

#include <cmath>
#include <limits>

#include "core/super_ellipse_math.hpp"

namespace homotopath {

namespace {

// p_i / R_i and the gradient of that term for super-ellipses [begin, begin + n)
// (eq. 6 with u = dx cos + dy sin, v = -dx sin + dy cos, S = (u/alpha)^(2 eta) +
// (v/beta)^(2 eta)): R = S - 1, or with Rational the form R = (S - 1) / B of
// RationalSuperEllipse, the same super-ellipse R = 0 but growing like a squared
// distance far away, as a circle's C does, instead of like distance^(2 eta). Eta > 0
// fixes eta at compile time so that the loop vectorises and the powers unroll; the
// operations and so the results are those of the run-time loop (Eta == 0).
template <class T, int Eta, bool Rational>
inline void super_ellipse_terms(const SuperEllipseBuffer<T>& ellipses, std::size_t begin,
                                std::size_t n, int eta, T x, T y, T* __restrict term,
                                T* __restrict gx, T* __restrict gy) {
  const int k_eta = Eta > 0 ? Eta : eta;
  const T two_eta = T(2 * k_eta);
  const T* __restrict ex = ellipses.cx + begin;
  const T* __restrict ey = ellipses.cy + begin;
  const T* __restrict ec = ellipses.cos_psi + begin;
  const T* __restrict es = ellipses.sin_psi + begin;
  const T* __restrict ea = ellipses.inv_alpha + begin;
  const T* __restrict eb = ellipses.inv_beta + begin;
  const T* __restrict ep = ellipses.repulsion + begin;
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    const T dx = x - ex[i];
    const T dy = y - ey[i];
    const T su = (dx * ec[i] + dy * es[i]) * ea[i];
    const T sv = (-dx * es[i] + dy * ec[i]) * eb[i];
    // The term t = p / R and g dR/du, g dR/dv with g = dt/dR (as products, so that eq. 6's
    // branch rounds as it always did).
    T t, g, dr_du, dr_dv;
    if constexpr (Rational) {
      const RationalSuperEllipse<T> rational(su, sv, k_eta);
      const T inv = T(1) / rational.numerator;
      t = ep[i] * rational.denominator * inv;
      g = -ep[i] * inv * inv;  // d(p / R)/da = g ga
      dr_du = rational.ga * ea[i];
      dr_dv = rational.gb * eb[i];
    } else {
      T u_odd, u_even, v_odd, v_even;
      odd_even_powers(su, k_eta, u_odd, u_even);
      odd_even_powers(sv, k_eta, v_odd, v_even);
      const T inv = T(1) / (u_even + v_even - T(1));
      t = ep[i] * inv;
      g = -t * inv;
      // dR/du = 2 eta u^(2 eta - 1) / alpha.
      dr_du = two_eta * u_odd * ea[i];
      dr_dv = two_eta * v_odd * eb[i];
    }
    term[i] = t;
    gx[i] = g * (dr_du * ec[i] - dr_dv * es[i]);
    gy[i] = g * (dr_du * es[i] + dr_dv * ec[i]);
  }
}

// The circles' part of W and its gradient (eq. 5): d(p/C)/dx = -2 p (x - x_i) / C^2. One
// division per obstacle; the arrays are contiguous and the reduction is declared so the
// loop vectorises.
template <class T>
FieldValue<T> circle_terms(const CircleBuffer<T>& circles, std::size_t n, T x, T y) {
  T w = 0, wx = 0, wy = 0;
  const T* __restrict cx = circles.cx;
  const T* __restrict cy = circles.cy;
  const T* __restrict r2 = circles.radius_sq;
  const T* __restrict p = circles.repulsion;
#pragma omp simd reduction(+ : w, wx, wy)
  for (std::size_t i = 0; i < n; ++i) {
    const T dx = x - cx[i];
    const T dy = y - cy[i];
    const T inv = T(1) / (dx * dx + dy * dy - r2[i]);
    const T term = p[i] * inv;
    const T g = T(-2) * term * inv;
    w += term;
    wx += g * dx;
    wy += g * dy;
  }
  return {w, wx, wy};
}

// super_ellipse_terms() for the chunk [begin, begin + n), with eta fixed at compile time
// for the common values (4 and 8 rational, 1 to 3 as eq. 6).
template <class T>
void super_ellipse_chunk(const SuperEllipseBuffer<T>& ellipses, std::size_t begin, std::size_t n,
                         int eta, bool rational, T x, T y, T* term, T* gx, T* gy) {
  if (rational) {
    switch (eta) {
      case 4: super_ellipse_terms<T, 4, true>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
      case 8: super_ellipse_terms<T, 8, true>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
      default: super_ellipse_terms<T, 0, true>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
    }
    return;
  }
  switch (eta) {
    case 1: super_ellipse_terms<T, 1, false>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
    case 2: super_ellipse_terms<T, 2, false>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
    case 3: super_ellipse_terms<T, 3, false>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
    default: super_ellipse_terms<T, 0, false>(ellipses, begin, n, eta, x, y, term, gx, gy); break;
  }
}

// The scaled rotated coordinates u/alpha and v/beta of super-ellipse i at (x, y) (eq. 6).
template <class T>
struct ScaledCoordinates {
  T a, b;
  ScaledCoordinates(const SuperEllipseBuffer<T>& ellipses, std::size_t i, T x, T y) {
    const T dx = x - ellipses.cx[i];
    const T dy = y - ellipses.cy[i];
    a = (dx * ellipses.cos_psi[i] + dy * ellipses.sin_psi[i]) * ellipses.inv_alpha[i];
    b = (-dx * ellipses.sin_psi[i] + dy * ellipses.cos_psi[i]) * ellipses.inv_beta[i];
  }
};

}  // namespace

template <class T>
ObstacleField<T>::ObstacleField(CircleBuffer<T> circles, SuperEllipseBuffer<T> ellipses, int eta)
    : circles_(circles), ellipses_(ellipses), eta_(eta < 1 ? 1 : eta) {}

template <class T>
bool ObstacleField<T>::add_circle(T cx, T cy, T radius, T repulsion) {
  if (circle_count_ >= circles_.capacity) return false;
  const std::size_t i = circle_count_++;
  circles_.cx[i] = cx;
  circles_.cy[i] = cy;
  circles_.radius_sq[i] = radius * radius;
  circles_.repulsion[i] = repulsion;
  return true;
}

template <class T>
bool ObstacleField<T>::add_super_ellipse(T cx, T cy, T alpha, T beta, T psi, T repulsion) {
  return add_super_ellipse(cx, cy, alpha, beta, T(std::cos(psi)), T(std::sin(psi)), repulsion);
}

template <class T>
bool ObstacleField<T>::add_super_ellipse(T cx, T cy, T alpha, T beta, T cos_psi, T sin_psi,
                                         T repulsion) {
  if (ellipse_count_ >= ellipses_.capacity) return false;
  const std::size_t i = ellipse_count_++;
  ellipses_.cx[i] = cx;
  ellipses_.cy[i] = cy;
  ellipses_.cos_psi[i] = cos_psi;
  ellipses_.sin_psi[i] = sin_psi;
  ellipses_.inv_alpha[i] = T(1) / alpha;
  ellipses_.inv_beta[i] = T(1) / beta;
  ellipses_.repulsion[i] = repulsion;
  return true;
}

template <class T>
FieldValue<T> ObstacleField<T>::evaluate(T x, T y) const {
  const FieldValue<T> from_circles = circle_terms(circles_, circle_count_, x, y);
  T w = from_circles.w, wx = from_circles.dw_dx, wy = from_circles.dw_dy;
  // Super-ellipses (eq. 6) in chunks: the terms are computed by a vectorised loop,
  // then added in index order, so the sums are the same as those of a plain loop.
  constexpr std::size_t kChunk = 32;
  T term[kChunk], gx[kChunk], gy[kChunk];
  for (std::size_t begin = 0; begin < ellipse_count_; begin += kChunk) {
    const std::size_t n = ellipse_count_ - begin < kChunk ? ellipse_count_ - begin : kChunk;
    super_ellipse_chunk(ellipses_, begin, n, eta_, rational_, x, y, term, gx, gy);
    for (std::size_t i = 0; i < n; ++i) {
      w += term[i];
      wx += gx[i];
      wy += gy[i];
    }
  }
  return {w, wx, wy};
}

template <class T>
T ObstacleField<T>::circle_function(std::size_t i, T x, T y) const {
  const T dx = x - circles_.cx[i];
  const T dy = y - circles_.cy[i];
  return dx * dx + dy * dy - circles_.radius_sq[i];
}

template <class T>
T ObstacleField<T>::super_ellipse_function(std::size_t i, T x, T y) const {
  const ScaledCoordinates<T> scaled(ellipses_, i, x, y);
  if (rational_) return RationalSuperEllipse<T>(scaled.a, scaled.b, eta_).value();
  T u_odd, u_even, v_odd, v_even;
  odd_even_powers(scaled.a, eta_, u_odd, u_even);
  odd_even_powers(scaled.b, eta_, v_odd, v_even);
  return u_even + v_even - T(1);
}

template <class T>
ObstacleHit ObstacleField<T>::first_containing(T x, T y) const {
  // The smallest circle value (eq. 5) by a vectorised reduction, with the same
  // operations as circle_function(): only when some C_i <= 0 is the first index
  // looked for. A NaN value never counts, as in the scan.
  T c_min = T(1);
  {
    const T* __restrict cx = circles_.cx;
    const T* __restrict cy = circles_.cy;
    const T* __restrict r2 = circles_.radius_sq;
    const std::size_t n = circle_count_;
#pragma omp simd reduction(min : c_min)
    for (std::size_t i = 0; i < n; ++i) {
      const T dx = x - cx[i];
      const T dy = y - cy[i];
      const T c = dx * dx + dy * dy - r2[i];
      c_min = c < c_min ? c : c_min;
    }
  }
  if (!(c_min > T(0)))
    for (std::size_t i = 0; i < circle_count_; ++i)
      if (circle_function(i, x, y) <= T(0)) return {true, true, i};
  for (std::size_t i = 0; i < ellipse_count_; ++i)
    if (super_ellipse_function(i, x, y) <= T(0)) return {true, false, i};
  return {};
}

template <class T>
T ObstacleField<T>::clearance(T x, T y) const {
  T best = std::numeric_limits<T>::infinity();
  {
    const T* __restrict cx = circles_.cx;
    const T* __restrict cy = circles_.cy;
    const T* __restrict r2 = circles_.radius_sq;
    const std::size_t n = circle_count_;
    // One sqrt per circle; the reduction is declared so the loop vectorises.
    T best_gap = std::numeric_limits<T>::infinity();
#pragma omp simd reduction(min : best_gap)
    for (std::size_t i = 0; i < n; ++i) {
      const T dx = x - cx[i];
      const T dy = y - cy[i];
      const T gap = std::sqrt(dx * dx + dy * dy) - std::sqrt(r2[i]);
      best_gap = gap < best_gap ? gap : best_gap;
    }
    best = best_gap;
  }
  switch (eta_) {
    case 4: return super_ellipse_clearance<4>(x, y, best);
    case 8: return super_ellipse_clearance<8>(x, y, best);
    default: return super_ellipse_clearance<0>(x, y, best);
  }
}

template <class T>
template <int Eta>
T ObstacleField<T>::super_ellipse_clearance(T x, T y, T best) const {
  const int eta = Eta > 0 ? Eta : eta_;
  const T* __restrict ex = ellipses_.cx;
  const T* __restrict ey = ellipses_.cy;
  const T* __restrict ec = ellipses_.cos_psi;
  const T* __restrict es = ellipses_.sin_psi;
  const T* __restrict ea = ellipses_.inv_alpha;
  const T* __restrict eb = ellipses_.inv_beta;
  const std::size_t n = ellipse_count_;
  // Both bounds of every super-ellipse, then the smallest: the loop has no branch, and
  // the reduction is declared, so it vectorises.
  T best_d = best;
#pragma omp simd reduction(min : best_d)
  for (std::size_t i = 0; i < n; ++i) {
    const T dx = x - ex[i];
    const T dy = y - ey[i];
    const T ru = dx * ec[i] + dy * es[i];
    const T rv = -dx * es[i] + dy * ec[i];
    const T a = T(1) / ea[i], b = T(1) / eb[i];
    // The distance to the bounding box: outside it, the Euclidean one; inside, the
    // larger (negative) gap to its sides.
    const T u = std::fabs(ru) - a;
    const T v = std::fabs(rv) - b;
    const T out_u = u > T(0) ? u : T(0), out_v = v > T(0) ? v : T(0);
    const T outside = std::sqrt(out_u * out_u + out_v * out_v);
    T d = (u > T(0) || v > T(0)) ? outside : (u > v ? u : v);
    // Inside the box the distance to the super-ellipse itself is still positive:
    // N = S^(1/(2 eta)) is a 2eta-norm of (u/alpha, v/beta), 1/min(alpha, beta)-
    // Lipschitz, and N = 1 on the boundary, so the distance is >= (N - 1) min(alpha, beta).
    T u_odd, u_even, v_odd, v_even;
    odd_even_powers(ru * ea[i], eta, u_odd, u_even);
    odd_even_powers(rv * eb[i], eta, v_odd, v_even);
    const T norm = nth_root(u_even + v_even, 2 * eta);
    const T lipschitz_bound = (norm - T(1)) * (a < b ? a : b);
    d = lipschitz_bound > d ? lipschitz_bound : d;
    best_d = d < best_d ? d : best_d;
  }
  return best_d;
}

template class ObstacleField<float>;
template class ObstacleField<double>;

}  // namespace homotopath
