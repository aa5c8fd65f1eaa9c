// Owners of the obstacle buffers that an ObstacleField views: a heap-backed one
// sized at run time (PC) and a static one sized at compile time (microcontroller).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "homotopath/obstacle_field.hpp"

namespace homotopath {

/// Buffers sized at run time. Not copyable: the field points into it.
template <class T>
class ObstacleStore {
 public:
  ObstacleStore(std::size_t circles, std::size_t super_ellipses)
      : c_(4 * circles), e_(7 * super_ellipses), nc_(circles), ne_(super_ellipses) {}
  ObstacleStore(const ObstacleStore&) = delete;
  ObstacleStore& operator=(const ObstacleStore&) = delete;

  /// A field over these buffers (empty until obstacles are added).
  ObstacleField<T> field(int eta = 2) {
    T* c = c_.data();
    T* e = e_.data();
    const std::size_t n = nc_, m = ne_;
    return ObstacleField<T>({c, c + n, c + 2 * n, c + 3 * n, n},
                            {e, e + m, e + 2 * m, e + 3 * m, e + 4 * m, e + 5 * m, e + 6 * m, m},
                            eta);
  }

 private:
  std::vector<T> c_, e_;
  std::size_t nc_, ne_;
};

/// Buffers sized at compile time, for builds without a heap.
template <class T, std::size_t Circles, std::size_t SuperEllipses>
class StaticObstacleStore {
 public:
  StaticObstacleStore() = default;
  StaticObstacleStore(const StaticObstacleStore&) = delete;
  StaticObstacleStore& operator=(const StaticObstacleStore&) = delete;

  ObstacleField<T> field(int eta = 2) {
    return ObstacleField<T>({cx_.data(), cy_.data(), r2_.data(), p_.data(), Circles},
                            {ex_.data(), ey_.data(), ec_.data(), es_.data(), ea_.data(), eb_.data(),
                             ep_.data(), SuperEllipses},
                            eta);
  }

 private:
  // At least one element each so that data() is never null.
  static constexpr std::size_t kC = Circles ? Circles : 1;
  static constexpr std::size_t kE = SuperEllipses ? SuperEllipses : 1;
  std::array<T, kC> cx_{}, cy_{}, r2_{}, p_{};
  std::array<T, kE> ex_{}, ey_{}, ec_{}, es_{}, ea_{}, eb_{}, ep_{};
};

}  // namespace homotopath
