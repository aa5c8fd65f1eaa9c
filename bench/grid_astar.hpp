// The classic grid planner, as a baseline for the grid comparison (not part of the
// library): A* over the 8-connected cell centres of a grid whose blocked cells are
// grown by the robot, with the octile distance as its heuristic.
//
// A cell centre is free when its distance to every blocked cell square is at least
// robot_radius + resolution * sqrt(2) / 2. Every point of a move between two adjacent
// free centres, and of the first and last moves from the start and to the goal inside
// their cells, lies within resolution * sqrt(2) / 2 of a free centre, so the polyline
// keeps the robot_radius from every blocked cell: it passes the exact grid check. The
// price is the grid planner's: passages narrower than that margin are closed to it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath::bench {

struct GridAStarResult {
  bool found = false;
  std::vector<Vec2d> path;  ///< world units, start .. goal
  double length = 0;
  std::size_t expanded = 0;
};

class GridAStar {
 public:
  /// `blocked`: width * height flags, row-major from the bottom row; cell (x, y) covers
  /// origin + R(yaw) [x, x + 1] x [y, y + 1] resolution.
  GridAStar(const std::vector<std::uint8_t>& blocked, int width, int height, double resolution,
            Vec2d origin, double yaw, double robot_radius)
      : width_(width),
        height_(height),
        resolution_(resolution),
        origin_(origin),
        cos_(std::cos(yaw)),
        sin_(std::sin(yaw)),
        free_(grow(blocked, width, height, robot_radius / resolution + std::sqrt(0.5))) {}

  /// Whether a world point's cell centre is free (false outside the grid).
  bool free_at(Vec2d p) const {
    const int c = cell_of(p);
    return c >= 0 && free_[c];
  }

  GridAStarResult plan(Vec2d start, Vec2d goal) const {
    GridAStarResult result;
    const int s = cell_of(start), g = cell_of(goal);
    if (s < 0 || g < 0 || !free_[s] || !free_[g]) return result;
    const std::size_t n = free_.size();
    std::vector<double> cost(n, std::numeric_limits<double>::infinity());
    std::vector<int> parent(n, -1);
    std::vector<std::uint8_t> closed(n, 0);
    using Entry = std::pair<double, int>;  // f, cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const int gx = g % width_, gy = g / width_;
    const auto heuristic = [&](int c) {
      const int dx = std::abs(c % width_ - gx), dy = std::abs(c / width_ - gy);
      return (std::max(dx, dy) - std::min(dx, dy)) + std::sqrt(2.0) * std::min(dx, dy);
    };
    cost[s] = 0;
    open.push({heuristic(s), s});
    static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const int c = open.top().second;
      open.pop();
      if (closed[c]) continue;
      closed[c] = 1;
      ++result.expanded;
      if (c == g) break;
      const int cx = c % width_, cy = c / width_;
      for (int k = 0; k < 8; ++k) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        const int nc = ny * width_ + nx;
        if (!free_[nc] || closed[nc]) continue;
        const double step = k < 4 ? 1.0 : std::sqrt(2.0);
        if (cost[c] + step < cost[nc]) {
          cost[nc] = cost[c] + step;
          parent[nc] = c;
          open.push({cost[nc] + heuristic(nc), nc});
        }
      }
    }
    if (!closed[g]) return result;
    std::vector<Vec2d> reversed{goal};
    for (int c = g; c >= 0; c = parent[c]) reversed.push_back(centre_of(c));
    reversed.push_back(start);
    result.path.assign(reversed.rbegin(), reversed.rend());
    result.found = true;
    for (std::size_t i = 1; i < result.path.size(); ++i) {
      const Vec2d d = result.path[i] - result.path[i - 1];
      result.length += std::hypot(d.x, d.y);
    }
    return result;
  }

 private:
  // Free centres: farther than `reach` cells from every blocked cell square.
  static std::vector<std::uint8_t> grow(const std::vector<std::uint8_t>& blocked, int width,
                                        int height, double reach) {
    std::vector<std::uint8_t> free(blocked.size(), 1);
    const int r = static_cast<int>(std::ceil(reach)) + 1;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        if (!blocked[static_cast<std::size_t>(y) * width + x]) continue;
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
            // Distance from the centre of (nx, ny) to the square of (x, y), in cells.
            const double ux = std::max(std::fabs(dx) - 0.5, 0.0);
            const double uy = std::max(std::fabs(dy) - 0.5, 0.0);
            if (ux * ux + uy * uy < reach * reach)
              free[static_cast<std::size_t>(ny) * width + nx] = 0;
          }
      }
    // Cells whose centre is within `reach` of the grid's edge: the outside is blocked.
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double edge = std::min({x + 0.5, y + 0.5, width - x - 0.5, height - y - 0.5});
        if (edge < reach) free[static_cast<std::size_t>(y) * width + x] = 0;
      }
    return free;
  }

  // The cell holding a world point, or -1 outside the grid.
  int cell_of(Vec2d p) const {
    const double dx = p.x - origin_.x, dy = p.y - origin_.y;
    const double u = (cos_ * dx + sin_ * dy) / resolution_,
                 v = (-sin_ * dx + cos_ * dy) / resolution_;
    if (!(u >= 0 && v >= 0 && u < width_ && v < height_)) return -1;
    return static_cast<int>(v) * width_ + static_cast<int>(u);
  }
  Vec2d centre_of(int c) const {
    const double u = (c % width_ + 0.5) * resolution_, v = (c / width_ + 0.5) * resolution_;
    return {origin_.x + cos_ * u - sin_ * v, origin_.y + sin_ * u + cos_ * v};
  }

  int width_, height_;
  double resolution_;
  Vec2d origin_;
  double cos_, sin_;
  std::vector<std::uint8_t> free_;
};

}  // namespace homotopath::bench
