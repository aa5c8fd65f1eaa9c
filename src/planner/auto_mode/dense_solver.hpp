// Internal to auto mode: a dense linear solver for the normal equations of the
// repulsion fit (repulsions.cpp), a few dozen unknowns at most.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>

#include "scratch/scratch_memory.hpp"

namespace homotopath::auto_mode {

// Solves m x = rhs for the n x n matrix m (row-major) by Gaussian elimination with
// partial pivoting; x replaces rhs and m is overwritten. False when m is singular or
// the solution is not finite.
inline bool solve_dense(detail::ScratchVector<double>& m, detail::ScratchVector<double>& rhs,
                        std::size_t n) {
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::fabs(m[r * n + col]) > std::fabs(m[pivot * n + col])) pivot = r;
    if (!(std::fabs(m[pivot * n + col]) > 1e-300)) return false;
    if (pivot != col) {
      for (std::size_t k = 0; k < n; ++k) std::swap(m[col * n + k], m[pivot * n + k]);
      std::swap(rhs[col], rhs[pivot]);
    }
    for (std::size_t r = col + 1; r < n; ++r) {
      const double factor = m[r * n + col] / m[col * n + col];
      if (factor == 0) continue;
      for (std::size_t k = col; k < n; ++k) m[r * n + k] -= factor * m[col * n + k];
      rhs[r] -= factor * rhs[col];
    }
  }
  for (std::size_t i = n; i-- > 0;) {
    double sum = rhs[i];
    for (std::size_t k = i + 1; k < n; ++k) sum -= m[i * n + k] * rhs[k];
    rhs[i] = sum / m[i * n + i];
    if (!std::isfinite(rhs[i])) return false;
  }
  return true;
}

}  // namespace homotopath::auto_mode
