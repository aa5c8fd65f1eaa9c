// Internal, for the tests and the benchmark: a seeded office-like floor as an occupancy
// grid (0.05 m cells): rooms in rows and columns separated by walls 0.2 m (4 cells)
// thick, a door 0.9 m wide in each room's left and bottom wall, a few furniture blocks
// per room, optional single-cell speckle in the free space. Values are those of
// map_server's trinary output: 0 free, 100 occupied. Header-only, no I/O.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "homotopath/occupancy_grid.hpp"

namespace homotopath::detail {

struct OfficeFloorOptions {
  int width = 1000, height = 1000;         ///< cells
  int room_width = 100, room_height = 80;  ///< cells between wall centres (5 m x 4 m)
  int wall = 4;                            ///< wall thickness, cells
  int door = 18;                           ///< door width, cells
  int speckles = 0;                        ///< single occupied cells put in free space
  std::uint64_t seed = 1;
};

// SplitMix64, the project's generator, written out here so the header stands alone.
class OfficeRandom {
 public:
  explicit OfficeRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int uniform(int lo, int hi) {  // lo..hi inclusive
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_;
};

inline OccupancyGrid office_floor(const OfficeFloorOptions& o = {}) {
  OccupancyGrid g;
  g.width = o.width;
  g.height = o.height;
  g.resolution = 0.05;
  g.cells.assign(static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height), 0);
  const auto fill = [&](int x0, int y0, int x1, int y1, std::int8_t v) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, o.width);
    y1 = std::min(y1, o.height);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) g.cells[static_cast<std::size_t>(y) * o.width + x] = v;
  };
  OfficeRandom random(o.seed);
  // Wall lines at every multiple of the room's size, and the outer walls.
  for (int x = 0; x < o.width; x += o.room_width) fill(x, 0, x + o.wall, o.height, 100);
  for (int y = 0; y < o.height; y += o.room_height) fill(0, y, o.width, y + o.wall, 100);
  fill(o.width - o.wall, 0, o.width, o.height, 100);
  fill(0, o.height - o.wall, o.width, o.height, 100);
  for (int ry = 0; ry < o.height; ry += o.room_height)
    for (int rx = 0; rx < o.width; rx += o.room_width) {
      const int x_end = std::min(rx + o.room_width, o.width - o.wall);
      const int y_end = std::min(ry + o.room_height, o.height - o.wall);
      const int inner_w = x_end - rx - o.wall, inner_h = y_end - ry - o.wall;
      if (inner_w < o.door + 8 || inner_h < o.door + 8) continue;
      // Doors in the left and bottom walls, not on the outer walls.
      if (rx > 0) {
        const int d = random.uniform(ry + o.wall + 2, y_end - o.door - 2);
        fill(rx, d, rx + o.wall, d + o.door, 0);
      }
      if (ry > 0) {
        const int d = random.uniform(rx + o.wall + 2, x_end - o.door - 2);
        fill(d, ry, d + o.door, ry + o.wall, 0);
      }
      // Furniture: desks and cabinets away from the walls (and so from the doors).
      const int blocks = random.uniform(0, 3);
      for (int b = 0; b < blocks; ++b) {
        const int bw = random.uniform(8, std::min(32, inner_w / 3));
        const int bh = random.uniform(8, std::min(20, inner_h / 3));
        const int x0 = random.uniform(rx + o.wall + 6, x_end - bw - 6);
        const int y0 = random.uniform(ry + o.wall + 6, y_end - bh - 6);
        fill(x0, y0, x0 + bw, y0 + bh, 100);
      }
    }
  for (int s = 0; s < o.speckles; ++s) {
    const int x = random.uniform(1, o.width - 2), y = random.uniform(1, o.height - 2);
    const std::size_t k = static_cast<std::size_t>(y) * o.width + x;
    if (g.cells[k] == 0) g.cells[k] = 100;
  }
  return g;
}

/// The centre (grid coordinates) of the free cell nearest to `cell`, scanning squares of
/// growing size around it, whose centre keeps more than `clearance` (world units) from
/// every blocked cell and the outside; `cell` itself when the grid has none.
inline Vec2d free_cell_near(const GridModel& m, Vec2d cell, double clearance) {
  const int cx = static_cast<int>(cell.x), cy = static_cast<int>(cell.y);
  for (int d = 0; d < std::max(m.width, m.height); ++d)
    for (int y = cy - d; y <= cy + d; ++y)
      for (int x = cx - d; x <= cx + d; ++x) {
        if (std::max(std::abs(x - cx), std::abs(y - cy)) != d) continue;
        if (x < 0 || y < 0 || x >= m.width || y >= m.height) continue;
        const Vec2d p{x + 0.5, y + 0.5};
        if (check_path_on_grid(m, {m.to_world(p)}, clearance).ok) return p;
      }
  return cell;
}

}  // namespace homotopath::detail
