// Occupancy grids: validation, the blocked cells, the covering rectangles (exact union,
// how few), speckle removal, the exact check against the cells (against a brute-force
// reference written here), and plans on grids checked both ways.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "grid/grid_plan.hpp"
#include "grid/office_floor.hpp"
#include "homotopath/generators.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"

namespace homotopath {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

OccupancyGrid empty_grid(int width, int height, double resolution = 1) {
  OccupancyGrid g;
  g.width = width;
  g.height = height;
  g.resolution = resolution;
  g.cells.assign(static_cast<std::size_t>(width) * height, 0);
  return g;
}

void set(OccupancyGrid& g, int x, int y, std::int8_t v) {
  g.cells[static_cast<std::size_t>(y) * g.width + x] = v;
}

// Random cells: blobs (runs and blocks) and single cells, some unknown, some of values
// between the free and occupied ones.
OccupancyGrid random_grid(SplitMix64& rng, int width, int height, double density,
                          int max_blocks = 6) {
  OccupancyGrid g = empty_grid(width, height, rng.uniform(0.02, 0.5));
  for (std::int8_t& c : g.cells) {
    const double u = rng.uniform(0, 1);
    c = u < density ? 100 : u < density * 1.3 ? -1 : u < density * 1.6 ? 50 : 0;
  }
  const int blocks = static_cast<int>(rng.uniform(0, max_blocks));
  for (int b = 0; b < blocks; ++b) {
    const int x0 = static_cast<int>(rng.uniform(0, width - 1));
    const int y0 = static_cast<int>(rng.uniform(0, height - 1));
    const int x1 = std::min(width, x0 + 1 + static_cast<int>(rng.uniform(0, 8)));
    const int y1 = std::min(height, y0 + 1 + static_cast<int>(rng.uniform(0, 8)));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) set(g, x, y, 100);
  }
  return g;
}

std::string field_of(const OccupancyGrid& g, const GridOptions& o = {}) {
  try {
    validate_grid(g, o);
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "";
}

TEST(OccupancyGrid, BadInputNamesTheField) {
  const OccupancyGrid good = empty_grid(4, 3, 0.05);
  EXPECT_EQ(field_of(good), "");
  OccupancyGrid g = good;
  g.width = 0;
  EXPECT_EQ(field_of(g), "width");
  g = good;
  g.height = -2;
  EXPECT_EQ(field_of(g), "height");
  g = good;
  g.width = kMaxGridSide + 1;
  EXPECT_EQ(field_of(g), "width");
  g = good;
  g.width = 1 << 15;
  g.height = 1 << 14;  // 2^29 cells
  EXPECT_EQ(field_of(g), "width");
  g = good;
  g.cells.pop_back();
  EXPECT_EQ(field_of(g), "cells");
  g = good;
  g.cells[5] = 101;
  EXPECT_EQ(field_of(g), "cells[5]");
  g.cells[5] = -2;
  EXPECT_EQ(field_of(g), "cells[5]");
  for (const double r : {0.0, -0.05, std::nan(""), kInf, 1e-200, 1e101}) {
    g = good;
    g.resolution = r;
    EXPECT_EQ(field_of(g), "resolution") << r;
  }
  g = good;
  g.origin.x = std::nan("");
  EXPECT_EQ(field_of(g), "origin[0]");
  g = good;
  g.origin.y = kInf;
  EXPECT_EQ(field_of(g), "origin[1]");
  g = good;
  g.origin.y = 0.05 * 5e9;  // more than 2^32 cells away
  EXPECT_EQ(field_of(g), "origin[1]");
  g = good;
  g.yaw = kInf;
  EXPECT_EQ(field_of(g), "yaw");
  GridOptions o;
  o.occupied_threshold = 0;
  EXPECT_EQ(field_of(good, o), "occupied_threshold");
  o.occupied_threshold = 101;
  EXPECT_EQ(field_of(good, o), "occupied_threshold");

  // The message says what is wrong, and model_grid() and plan() validate as well.
  g = good;
  g.cells.resize(3);
  try {
    model_grid(g);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "cells: has 3 values, width * height = 12");
  }
  EXPECT_THROW(plan(g, {}, {0.1, 0.1}, {0.15, 0.1}, 0), InvalidInput);
}

TEST(OccupancyGrid, BlockedCellsFollowTheThresholdAndUnknown) {
  OccupancyGrid g = empty_grid(5, 1);
  g.cells = {0, 64, 65, 100, -1};
  GridModel m = model_grid(g);
  EXPECT_EQ(m.blocked, (std::vector<std::uint8_t>{0, 0, 1, 1, 1}));
  GridOptions o;
  o.unknown_is_free = true;
  o.occupied_threshold = 50;
  m = model_grid(g, o);
  EXPECT_EQ(m.blocked, (std::vector<std::uint8_t>{0, 1, 1, 1, 0}));
  EXPECT_EQ(m.blocked_cells, 3u);
  EXPECT_EQ(blocked_mask(g, o), m.blocked);
  EXPECT_EQ(blocked_mask(g), (std::vector<std::uint8_t>{0, 0, 1, 1, 1}));
  g.cells[0] = 127;
  EXPECT_THROW(blocked_mask(g), InvalidInput);
}

// Every cell is blocked exactly when some rectangle covers it, and then by exactly one;
// in world units, every cell's centre lies inside one obstacle (the rectangles, with
// the grid's origin and yaw) when blocked and in none when free.
TEST(OccupancyGrid, RectanglesCoverExactlyTheBlockedCells) {
  SplitMix64 rng(2024);
  std::size_t total_blocked = 0, total_rectangles = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int width = static_cast<int>(rng.uniform(1, 40));
    const int height = static_cast<int>(rng.uniform(1, 40));
    OccupancyGrid g = random_grid(rng, width, height, rng.uniform(0, 0.6));
    if (trial % 3 != 0) {
      g.yaw = rng.uniform(-4, 4);
      g.origin = {rng.uniform(-100, 100), rng.uniform(-100, 100)};
    }
    GridOptions o;
    o.unknown_is_free = trial % 2 == 0;
    const GridModel m = model_grid(g, o);
    std::vector<int> covered(g.cells.size(), 0);
    for (const CellRectangle& r : m.rectangles) {
      ASSERT_TRUE(r.x0 >= 0 && r.x0 < r.x1 && r.x1 <= width && r.y0 >= 0 && r.y0 < r.y1 &&
                  r.y1 <= height);
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) ++covered[static_cast<std::size_t>(y) * width + x];
    }
    std::size_t blocked = 0;
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
      const int v = g.cells[k];
      const bool expected = v < 0 ? !o.unknown_is_free : v >= 65;
      blocked += expected;
      ASSERT_EQ(covered[k], expected ? 1 : 0) << "trial " << trial << " cell " << k;
    }
    EXPECT_EQ(m.blocked_cells, blocked);
    total_blocked += blocked;
    total_rectangles += m.rectangles.size();

    const std::vector<Obstacle> obstacles = grid_obstacles(m);
    ASSERT_EQ(obstacles.size(), m.rectangles.size() + 4);
    const double c = std::cos(g.yaw), s = std::sin(g.yaw);
    for (int y = -1; y <= height; ++y)
      for (int x = -1; x <= width; ++x) {
        const double u = (x + 0.5) * g.resolution, v = (y + 0.5) * g.resolution;
        const Vec2d centre{g.origin.x + c * u - s * v, g.origin.y + s * u + c * v};
        int inside = 0;
        for (const Obstacle& ob : obstacles) inside += point_distance(centre, ob) < 0;
        const bool outside = x < 0 || y < 0 || x >= width || y >= height;
        const bool expected = outside || m.is_blocked(x, y);
        ASSERT_EQ(inside, expected ? 1 : 0) << "trial " << trial << " cell " << x << ", " << y;
      }
  }
  EXPECT_GT(total_blocked, 2 * total_rectangles);
}

TEST(OccupancyGrid, OfficeFloorNeedsFewRectangles) {
  const OccupancyGrid g = detail::office_floor({});
  const GridModel m = model_grid(g);
  std::printf("office floor 1000 x 1000: %zu blocked cells, %zu rectangles (%.0f cells each)\n",
              m.blocked_cells, m.rectangles.size(),
              static_cast<double>(m.blocked_cells) / m.rectangles.size());
  EXPECT_GT(m.blocked_cells, 50000u);
  EXPECT_LT(m.rectangles.size() * 10, m.blocked_cells);
  EXPECT_LT(m.rectangles.size(), 2000u);
  std::size_t area = 0;
  for (const CellRectangle& r : m.rectangles) area += r.cells();
  EXPECT_EQ(area, m.blocked_cells);
}

// A checkerboard needs a rectangle per blocked cell: beyond kMaxGridRectangles the
// problem is refused, naming the cells.
TEST(OccupancyGrid, TooManyRectanglesAreRefused) {
  OccupancyGrid g = empty_grid(1500, 1500, 0.05);
  for (int y = 0; y < 1500; ++y)
    for (int x = y % 2; x < 1500; x += 2) set(g, x, y, 100);
  const GridModel m = model_grid(g);
  EXPECT_EQ(m.rectangles.size(), 1125000u);
  try {
    grid_obstacles(m);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "cells");
    EXPECT_NE(std::string(e.what()).find("1125000 rectangles"), std::string::npos) << e.what();
  }
  try {
    plan(g, {}, {0.025, 0.075}, {0.075, 0.025}, 0);  // free cells (0, 1) and (1, 0)
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "cells") << e.what();
  }
}

// Blobs, 8-connected: a single cell, a diagonal pair (one blob of 2), an L of 3, a
// block of 4, and a single cell on the grid's edge, which is kept.
TEST(OccupancyGrid, SpeckleRemovalCountsBlobsAndCells) {
  OccupancyGrid g = empty_grid(12, 8);
  set(g, 2, 2, 100);  // single
  set(g, 5, 2, 100);  // diagonal pair
  set(g, 6, 3, 100);
  set(g, 2, 5, 100);  // L of 3
  set(g, 3, 5, 100);
  set(g, 3, 6, -1);   // unknown, blocked by default
  set(g, 8, 5, 100);  // block of 4
  set(g, 9, 5, 100);
  set(g, 8, 6, 100);
  set(g, 9, 6, 100);
  set(g, 11, 0, 100);  // on the edge
  GridOptions o;
  EXPECT_EQ(model_grid(g, o).blocked_cells, 11u);
  o.min_obstacle_cells = 1;
  EXPECT_EQ(model_grid(g, o).removed_cells, 0u);
  o.min_obstacle_cells = 2;
  GridModel m = model_grid(g, o);
  EXPECT_EQ(blocked_mask(g, o), m.blocked);
  EXPECT_EQ(m.removed_blobs, 1u);
  EXPECT_EQ(m.removed_cells, 1u);
  EXPECT_FALSE(m.is_blocked(2, 2));
  EXPECT_TRUE(m.is_blocked(5, 2));  // 4-connected, the pair would be two singles
  EXPECT_TRUE(m.is_blocked(11, 0));
  o.min_obstacle_cells = 4;
  m = model_grid(g, o);
  EXPECT_EQ(m.removed_blobs, 3u);
  EXPECT_EQ(m.removed_cells, 6u);
  EXPECT_EQ(m.blocked_cells, 5u);
  EXPECT_TRUE(m.is_blocked(8, 5));
  EXPECT_TRUE(m.is_blocked(11, 0));
  std::size_t area = 0;
  for (const CellRectangle& r : m.rectangles) area += r.cells();
  EXPECT_EQ(area, 5u);
  o.min_obstacle_cells = 5;
  m = model_grid(g, o);
  EXPECT_EQ(m.removed_blobs, 4u);
  EXPECT_EQ(m.blocked_cells, 1u);
  o.unknown_is_free = true;
  o.min_obstacle_cells = 3;
  m = model_grid(g, o);  // the L loses its unknown cell: a blob of 2
  EXPECT_EQ(m.removed_blobs, 3u);
  EXPECT_EQ(m.removed_cells, 5u);
}

// The span fill against a plain 8-connected breadth-first labelling, on random grids.
TEST(OccupancyGrid, SpeckleMatchesACellByCellFill) {
  SplitMix64 rng(77);
  std::size_t removed_total = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const int width = static_cast<int>(rng.uniform(1, 50));
    const int height = static_cast<int>(rng.uniform(1, 50));
    const OccupancyGrid g = random_grid(rng, width, height, rng.uniform(0.05, 0.5));
    GridOptions o;
    o.min_obstacle_cells = static_cast<std::size_t>(rng.uniform(2, 30));
    const GridModel m = model_grid(g, o);
    std::vector<int> label(g.cells.size(), -1);
    std::vector<std::uint8_t> expected(g.cells.size(), 0);
    std::size_t blobs = 0, cells = 0;
    for (std::size_t k = 0; k < g.cells.size(); ++k)
      expected[k] = g.cells[k] < 0 || g.cells[k] >= 65;
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
      if (!expected[k] || label[k] >= 0) continue;
      std::vector<std::size_t> queue{k};
      label[k] = static_cast<int>(k);
      bool edge = false;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const int x = static_cast<int>(queue[q] % width), y = static_cast<int>(queue[q] / width);
        edge = edge || x == 0 || y == 0 || x == width - 1 || y == height - 1;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
            const std::size_t n = static_cast<std::size_t>(ny) * width + nx;
            if (expected[n] && label[n] < 0) {
              label[n] = static_cast<int>(k);
              queue.push_back(n);
            }
          }
      }
      if (!edge && queue.size() < o.min_obstacle_cells) {
        ++blobs;
        cells += queue.size();
        for (const std::size_t n : queue) expected[n] = 2;  // removed, cleared below
      }
    }
    for (std::uint8_t& e : expected) e = e == 1;
    ASSERT_EQ(m.blocked, expected) << "trial " << trial;
    EXPECT_EQ(m.removed_blobs, blobs);
    EXPECT_EQ(m.removed_cells, cells);
    removed_total += blobs;
  }
  EXPECT_GT(removed_total, 100u);
}

TEST(OccupancyGrid, SpeckleOnTheOfficeFloor) {
  detail::OfficeFloorOptions f;
  const GridModel clean = model_grid(detail::office_floor(f));
  f.speckles = 400;
  const OccupancyGrid noisy = detail::office_floor(f);
  const GridModel kept = model_grid(noisy);
  GridOptions o;
  o.min_obstacle_cells = 10;
  const GridModel cleaned = model_grid(noisy, o);
  std::printf(
      "office floor with speckle: %zu rectangles; min_obstacle_cells 10: %zu blobs "
      "(%zu cells) removed, %zu rectangles (%zu without speckle)\n",
      kept.rectangles.size(), cleaned.removed_blobs, cleaned.removed_cells,
      cleaned.rectangles.size(), clean.rectangles.size());
  EXPECT_GT(kept.rectangles.size(), clean.rectangles.size() + 300);
  EXPECT_GT(cleaned.removed_blobs, 300u);
  EXPECT_EQ(cleaned.blocked_cells + cleaned.removed_cells, kept.blocked_cells);
  // Speckle next to a wall joins the wall; the rest is gone.
  EXPECT_LT(cleaned.rectangles.size(), clean.rectangles.size() + 100);
  for (std::size_t k = 0; k < clean.blocked.size(); ++k) {
    if (clean.blocked[k]) {
      ASSERT_TRUE(cleaned.blocked[k]) << k;
    }
  }
}

// ---- The brute-force reference of check_path_on_grid ----------------------------------
// Written from the definition in world coordinates: each blocked cell, and each cell of
// a ring around the grid (the outside), is the polygon of its four world corners; the
// distance from a segment to it is the minimum along the segment of the point-polygon
// distance (a convex function), found by golden-section search, and 0 when the segment
// meets the polygon (separating-axis test, exact on the lattice when yaw = 0).

struct Square {
  Vec2d corner[4];  // counter-clockwise
};

// The cell's square, shrunk by `shrink` cells on every side.
Square world_square(const OccupancyGrid& g, int x, int y, double shrink) {
  const double c = std::cos(g.yaw), s = std::sin(g.yaw);
  const auto at = [&](double u, double v) {
    u *= g.resolution;
    v *= g.resolution;
    return Vec2d{g.origin.x + c * u - s * v, g.origin.y + s * u + c * v};
  };
  const double x0 = x + shrink, y0 = y + shrink, x1 = x + 1 - shrink, y1 = y + 1 - shrink;
  return {{at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)}};
}

double ref_point_segment(Vec2d p, Vec2d a, Vec2d b) {
  const double lx = b.x - a.x, ly = b.y - a.y, l2 = lx * lx + ly * ly;
  double t = l2 > 0 ? ((p.x - a.x) * lx + (p.y - a.y) * ly) / l2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return std::hypot(p.x - (a.x + t * lx), p.y - (a.y + t * ly));
}

double ref_point_square(Vec2d p, const Square& q) {
  bool inside = true;
  double d = kInf;
  for (int k = 0; k < 4; ++k) {
    const Vec2d a = q.corner[k], b = q.corner[(k + 1) % 4];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0) inside = false;
    d = std::min(d, ref_point_segment(p, a, b));
  }
  return inside ? 0 : d;
}

bool ref_meets(Vec2d a, Vec2d b, const Square& q) {
  // Separating axes: the square's two edge normals and the segment's normal.
  const Vec2d axes[3] = {{q.corner[1].y - q.corner[0].y, q.corner[0].x - q.corner[1].x},
                         {q.corner[2].y - q.corner[1].y, q.corner[1].x - q.corner[2].x},
                         {a.y - b.y, b.x - a.x}};
  for (const Vec2d& n : axes) {
    if (n.x == 0 && n.y == 0) continue;
    double lo = kInf, hi = -kInf;
    for (const Vec2d& c : q.corner) {
      lo = std::min(lo, n.x * c.x + n.y * c.y);
      hi = std::max(hi, n.x * c.x + n.y * c.y);
    }
    const double pa = n.x * a.x + n.y * a.y, pb = n.x * b.x + n.y * b.y;
    if (std::max(pa, pb) < lo || std::min(pa, pb) > hi) return false;
  }
  return true;
}

double ref_segment_square(Vec2d a, Vec2d b, const Square& q) {
  if (ref_meets(a, b, q)) return 0;
  const auto f = [&](double t) {
    return ref_point_square({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, q);
  };
  double lo = 0, hi = 1;
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo), f1 = f(m1), f2 = f(m2);
  for (int k = 0; k < 60; ++k) {
    if (f1 <= f2) {
      hi = m2;
      m2 = m1;
      f2 = f1;
      m1 = hi - phi * (hi - lo);
      f1 = f(m1);
    } else {
      lo = m1;
      m1 = m2;
      f1 = f2;
      m2 = lo + phi * (hi - lo);
      f2 = f(m2);
    }
  }
  return std::min({f(0), f(1), f1, f2});
}

// The distance of each segment to the blocked cells and the outside (world units), with
// the squares shrunk by `shrink` cells.
std::vector<double> ref_segment_distances(const OccupancyGrid& g, const GridOptions& o,
                                          const std::vector<Vec2d>& path, int ring, double shrink) {
  std::vector<Square> squares;
  for (int y = -ring; y < g.height + ring; ++y)
    for (int x = -ring; x < g.width + ring; ++x) {
      bool blocked = x < 0 || y < 0 || x >= g.width || y >= g.height;
      if (!blocked) {
        const int v = g.cells[static_cast<std::size_t>(y) * g.width + x];
        blocked = v < 0 ? !o.unknown_is_free : v >= o.occupied_threshold;
      }
      if (blocked) squares.push_back(world_square(g, x, y, shrink));
    }
  std::vector<double> out;
  const std::size_t segments = path.size() == 1 ? 1 : path.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2d a = path[s], b = path[path.size() == 1 ? s : s + 1];
    double d = kInf;
    for (const Square& q : squares) d = std::min(d, ref_segment_square(a, b, q));
    out.push_back(d);
  }
  return out;
}

// Random polylines over random grids, with vertices anywhere, on cell corners and on
// cell edges (so that segments graze corners and run along edges), radius 0 and > 0,
// against the reference: the verdict, the first failing segment and min_clearance.
void compare_with_reference(bool rotated, std::uint64_t seed) {
  SplitMix64 rng(seed);
  int decided = 0, collisions = 0, clear = 0, ties = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int width = static_cast<int>(rng.uniform(2, 11));
    const int height = static_cast<int>(rng.uniform(2, 9));
    OccupancyGrid g = random_grid(rng, width, height, rng.uniform(0.02, 0.2), 2);
    g.resolution = rotated ? rng.uniform(0.03, 2) : 0.25;
    if (rotated) {
      g.yaw = rng.uniform(-3.2, 3.2);
      g.origin = {rng.uniform(-50, 50), rng.uniform(-50, 50)};
    }
    const double radius_cells = trial % 3 == 0 ? 0 : trial % 3 == 1 ? rng.uniform(0, 0.5) : 1.5;
    const double radius = radius_cells * g.resolution;
    const double c = std::cos(g.yaw), s = std::sin(g.yaw);
    std::vector<Vec2d> path;
    const int points = static_cast<int>(rng.uniform(1, 4));
    for (int k = 0; k < points; ++k) {
      // Mostly inside the grid, sometimes beyond its edge.
      const double beyond = rng.uniform(0, 1) < 0.1 ? 1 : -0.2;
      double u = rng.uniform(-beyond, width + beyond), v = rng.uniform(-beyond, height + beyond);
      const int kind = static_cast<int>(rng.uniform(0, 3));
      if (kind == 1) u = std::round(u), v = std::round(v);  // a corner
      if (kind == 2) v = std::round(v);                     // on a row's edge
      if (kind == 2 && k > 0 && rng.uniform(0, 1) < 0.5) {
        const double pv =
            (-s * (path.back().x - g.origin.x) + c * (path.back().y - g.origin.y)) / g.resolution;
        v = std::round(pv);  // along the same edge as the last vertex
      }
      u *= g.resolution;
      v *= g.resolution;
      path.push_back({g.origin.x + c * u - s * v, g.origin.y + s * u + c * v});
    }
    GridOptions o;
    o.unknown_is_free = trial % 2 == 1;
    const int ring = static_cast<int>(std::ceil(radius_cells)) + 2;
    const std::vector<double> ref = ref_segment_distances(g, o, path, ring, 0);
    const GridPathCheck got = check_path_on_grid(g, o, path, radius);
    // Ties (a distance equal to the radius) are decided by rounding when rotated.
    const double tie =
        rotated ? 1e-9 * (g.resolution + std::fabs(g.origin.x) + std::fabs(g.origin.y)) : 0;
    // A segment that meets a square even when the squares are shrunk by the tie (in
    // cells) collides whatever the rounding.
    const double tie_cells = tie / g.resolution;
    const std::vector<double> deep =
        tie > 0 ? ref_segment_distances(g, o, path, ring, tie_cells) : ref;
    std::size_t first = ref.size();
    bool ambiguous = false;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      if (deep[k] <= radius) {
        first = k;
        break;
      }
      if (ref[k] <= radius + tie) {
        ambiguous = tie > 0;
        first = k;
        break;
      }
    }
    double least = kInf;
    for (const double d : ref) least = std::min(least, d);
    const double tolerance = 1e-9 * (g.resolution + std::fabs(g.origin.x) + std::fabs(g.origin.y));
    ASSERT_NEAR(got.min_clearance, least - radius, tolerance)
        << "trial " << trial << " seed " << seed;
    if (ambiguous) {
      ++ties;
      continue;
    }
    ++decided;
    ASSERT_EQ(got.ok, first == ref.size()) << "trial " << trial << ": " << got.message;
    ASSERT_EQ(got.failing_segment, first) << "trial " << trial << ": " << got.message;
    (got.ok ? clear : collisions) += 1;
  }
  std::printf("%s: %d decided (%d clear, %d collisions), %d ties left to rounding\n",
              rotated ? "rotated" : "axis-aligned", decided, clear, collisions, ties);
  EXPECT_GT(clear, 30);
  EXPECT_GT(collisions, 30);
  EXPECT_GT(decided, 170);  // vertices on edges and corners graze: ties when rotated
}

TEST(OccupancyGrid, CheckMatchesBruteForceAxisAligned) {
  compare_with_reference(false, 7);
  compare_with_reference(false, 8);
}

TEST(OccupancyGrid, CheckMatchesBruteForceRotatedAndShifted) {
  compare_with_reference(true, 9);
  compare_with_reference(true, 10);
}

// Hand-made cases on a lattice with exact arithmetic: touching is a collision.
TEST(OccupancyGrid, CheckCountsTouchingAsCollision) {
  OccupancyGrid g = empty_grid(10, 10);
  set(g, 4, 4, 100);
  set(g, 6, 6, 100);
  set(g, 7, 5, 100);
  const auto check = [&](std::vector<Vec2d> path, double r) {
    return check_path_on_grid(g, {}, path, r);
  };
  // Along the bottom edge of cell (4, 4).
  EXPECT_FALSE(check({{1, 4}, {8, 4}}, 0).ok);
  EXPECT_EQ(check({{1, 4}, {8, 4}}, 0).min_clearance, 0);
  // At exactly the radius below that edge, and a little further.
  EXPECT_FALSE(check({{1, 3.75}, {3.5, 3.75}, {8, 3.75}}, 0.25).ok);
  EXPECT_EQ(check({{1, 3.75}, {3.5, 3.75}, {8, 3.75}}, 0.25).failing_segment, 1u);
  EXPECT_TRUE(check({{1, 3.5}, {8, 3.5}}, 0.25).ok);
  EXPECT_DOUBLE_EQ(check({{1, 3.5}, {8, 3.5}}, 0.25).min_clearance, 0.25);
  // Through the corner (4, 4) diagonally from outside the cell.
  EXPECT_FALSE(check({{3, 5}, {5, 3}}, 0).ok);
  // Between the diagonal pair (6, 6) and (7, 5) through their shared corner (7, 6).
  EXPECT_FALSE(check({{6, 5}, {8, 7}}, 0).ok);
  // Near the corner (4, 4) at a known distance: the line x + y = 7 is 1/sqrt(2) away.
  const GridPathCheck near = check({{2, 5}, {5, 2}}, 0.5);
  EXPECT_TRUE(near.ok);
  EXPECT_NEAR(near.min_clearance, std::sqrt(0.5) - 0.5, 1e-15);
  EXPECT_EQ(near.closest_x, 4);
  EXPECT_EQ(near.closest_y, 4);
  // The outside is blocked: along the grid's edge, and leaving it.
  EXPECT_FALSE(check({{0, 1}, {0, 9}}, 0).ok);
  const GridPathCheck out = check({{1, 1}, {1, 2}, {-3, 2}}, 0);
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.failing_segment, 1u);
  EXPECT_TRUE(out.outside_closest);
  EXPECT_NE(out.message.find("outside"), std::string::npos) << out.message;
  // A single point.
  EXPECT_FALSE(check({{4.5, 4.5}}, 0).ok);
  EXPECT_NE(check({{4.5, 4.5}}, 0).message.find("blocked cell (4, 4)"), std::string::npos);
  EXPECT_TRUE(check({{2, 2}}, 0.9).ok);
  EXPECT_THROW(check({}, 0), InvalidInput);
  EXPECT_THROW(check({{1, 1}}, -1), InvalidInput);
  EXPECT_THROW(check({{1, std::nan("")}}, 0), InvalidInput);
  // Vertices far away are outside, and the check does not overflow.
  EXPECT_FALSE(check({{1, 1}, {1e300, -1e300}, {-1e308, 1e308}}, 0).ok);
}

// min_clearance is exact even where the nearest blocked cell is far from the path.
TEST(OccupancyGrid, MinClearanceFindsFarCells) {
  OccupancyGrid g = empty_grid(400, 300, 0.05);
  set(g, 200, 150, 100);
  const GridPathCheck c = check_path_on_grid(g, {}, {{5, 2}, {15, 2}}, 0.1);
  EXPECT_TRUE(c.ok);
  // From the cell (200, 150) (world square [10, 10.05] x [7.5, 7.55]) to y = 2: 5.5;
  // the grid's edge y = 0 is 2 away.
  EXPECT_NEAR(c.min_clearance, 2 - 0.1, 1e-12);
  EXPECT_TRUE(c.outside_closest);
  const GridPathCheck d = check_path_on_grid(g, {}, {{5, 6}, {15, 6}}, 0.1);
  EXPECT_NEAR(d.min_clearance, 1.5 - 0.1, 1e-12);
  EXPECT_EQ(d.closest_x, 200);
  EXPECT_EQ(d.closest_y, 150);
}

// The message names what failed: a point inside a blocked cell enters it; a point near
// one comes within its distance; a point beyond the edge reaches the outside.
TEST(OccupancyGrid, CheckMessagesSayHowThePathFails) {
  OccupancyGrid g = empty_grid(20, 10, 0.1);
  set(g, 10, 5, 100);
  const GridPathCheck inside = check_path_on_grid(g, {}, {{1.05, 0.55}}, 0.2);
  EXPECT_FALSE(inside.ok);
  EXPECT_NE(inside.message.find("enters blocked cell (10, 5)"), std::string::npos)
      << inside.message;
  const GridPathCheck near = check_path_on_grid(g, {}, {{1.25, 0.55}}, 0.2);
  EXPECT_FALSE(near.ok);
  EXPECT_NE(near.message.find("comes within 0.15 of blocked cell (10, 5)"), std::string::npos)
      << near.message;
  const GridPathCheck outside = check_path_on_grid(g, {}, {{2.5, 0.55}}, 0.2);
  EXPECT_FALSE(outside.ok);
  EXPECT_NE(outside.message.find("reaches the outside of the grid"), std::string::npos)
      << outside.message;
}

// ---- Plans on grids ---------------------------------------------------------------------

// Two rooms 3 m x 4 m at 0.05 m per cell, a wall 0.2 m thick between them with a door,
// a table in each room and a little unknown corner.
OccupancyGrid two_rooms() {
  OccupancyGrid g = empty_grid(120, 80, 0.05);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 120; ++x) {
      const bool outer = x < 4 || y < 4 || x >= 116 || y >= 76;
      const bool wall = x >= 58 && x < 62 && !(y >= 50 && y < 68);
      const bool table =
          (x >= 20 && x < 40 && y >= 30 && y < 42) || (x >= 80 && x < 92 && y >= 10 && y < 40);
      const bool unknown = x >= 100 && y >= 66;
      set(g, x, y, outer || wall || table ? 100 : unknown ? -1 : 0);
    }
  return g;
}

TEST(OccupancyGrid, PlanOnTwoRoomsPassesBothChecks) {
  for (const double yaw : {0.0, 0.7}) {
    OccupancyGrid g = two_rooms();
    g.yaw = yaw;
    g.origin = {12.5, -3.25};
    GridModel m = model_grid(g);
    const Vec2d start = m.to_world({15, 15}), goal = m.to_world({105, 20});
    const double radius = 0.15;
    const GridPlan p = plan(g, {}, start, goal, radius);
    std::printf(
        "two rooms, yaw %.1f: %s, %zu blocked cells, %zu rectangles, length %.3f, "
        "clearance %.4f (grid %.4f), model %.2f ms, plan %.2f ms, grid check %.2f ms\n",
        yaw, to_string(p.result.reason), p.blocked_cells, p.rectangles, p.result.length,
        p.result.min_clearance, p.grid_check.min_clearance, p.model_ms, p.result.stats.time_ms,
        p.grid_check_ms);
    ASSERT_TRUE(p.result.success()) << p.result.detail;
    EXPECT_TRUE(p.grid_check.ok) << p.grid_check.message;
    EXPECT_EQ(p.rectangles, m.rectangles.size());
    // The path goes through the door: it crosses the wall's line x = 60 cells in the
    // door's rows.
    bool through_door = false;
    for (std::size_t k = 0; k + 1 < p.result.path.size(); ++k) {
      const Vec2d a = m.to_grid(p.result.path[k]), b = m.to_grid(p.result.path[k + 1]);
      if ((a.x - 60) * (b.x - 60) <= 0 && a.x != b.x) {
        const double y = a.y + (60 - a.x) / (b.x - a.x) * (b.y - a.y);
        through_door = through_door || (y > 50 && y < 68);
      }
    }
    EXPECT_TRUE(through_door);
    // Both checks: the planner's against the rectangles and walls, the grid's against the
    // cells, with the same clearance.
    const Problem problem = grid_problem(m, start, goal, radius);
    const PathCheck rectangles = check_path(problem, p.result.path);
    EXPECT_TRUE(rectangles.ok) << rectangles.message;
    EXPECT_NEAR(rectangles.min_clearance, p.grid_check.min_clearance, 1e-9);
    EXPECT_GT(p.grid_check.min_clearance, 0);
  }
}

// Across the 1000 x 1000 office floor (rotated and shifted, speckle removed): rooms,
// doors and furniture, 600 rectangles; both checks pass with the same clearance.
TEST(OccupancyGrid, PlanAcrossTheOfficeFloor) {
  detail::OfficeFloorOptions f;
  f.speckles = 200;
  OccupancyGrid g = detail::office_floor(f);
  g.yaw = 0.3;
  g.origin = {-20, 35};
  GridOptions o;
  o.min_obstacle_cells = 10;
  const GridModel m = model_grid(g, o);
  // Free cells near the floor's opposite corners.
  const Vec2d start = m.to_world(detail::free_cell_near(m, {50, 50}, 0.3));
  const Vec2d goal = m.to_world(detail::free_cell_near(m, {950, 930}, 0.3));
  const double radius = 0.2;
  ASSERT_TRUE(check_path_on_grid(m, {start}, 0.3).ok);
  ASSERT_TRUE(check_path_on_grid(m, {goal}, 0.3).ok);
  PlanOptions po;
  po.time_limit_s = 0;  // no budget: the sanitizer builds run this too
  const GridPlan p = plan(g, o, start, goal, radius, {}, po);
  std::printf(
      "office floor: %s, %zu blocked cells, %zu rectangles, %zu speckle blobs removed, "
      "length %.2f, %ld legs, clearance %.4f, plan %.0f ms\n",
      to_string(p.result.reason), p.blocked_cells, p.rectangles, p.removed_blobs, p.result.length,
      p.result.legs, p.grid_check.min_clearance, p.result.stats.time_ms);
  ASSERT_TRUE(p.result.success()) << p.result.detail;
  EXPECT_TRUE(p.grid_check.ok) << p.grid_check.message;
  const PathCheck rectangles = check_path(grid_problem(m, start, goal, radius), p.result.path);
  EXPECT_TRUE(rectangles.ok) << rectangles.message;
  EXPECT_NEAR(rectangles.min_clearance, p.grid_check.min_clearance, 1e-9);
}

// Speckle leaves gaps exactly as wide as the robot (cells 0.5 m apart, radius 0.25): the
// route search passes them within its tolerance, the exact check does not. These
// queries are solved only by the planner's last route, which keeps a hair's breadth from
// every obstacle; each succeeds, checked against the cells.
TEST(OccupancyGrid, SpeckleGapsAsWideAsTheRobotAreNotTaken) {
  struct Query {
    std::uint64_t seed;
    Vec2d start, goal;
  };
  for (const Query& q :
       {Query{2, {11.925, 14.625}, {10.975, 3.275}}, Query{2, {13.575, 4.075}, {1.275, 12.575}},
        Query{2, {12.625, 6.775}, {3.625, 5.225}}, Query{2, {9.825, 5.575}, {3.525, 10.225}},
        Query{3, {3.175, 4.225}, {1.375, 10.075}}, Query{4, {15.625, 7.625}, {10.025, 8.825}}}) {
    SCOPED_TRACE(testing::Message() << "seed " << q.seed << " (" << q.start.x << ", " << q.start.y
                                    << ") to (" << q.goal.x << ", " << q.goal.y << ")");
    detail::OfficeFloorOptions f;
    f.width = 400;
    f.height = 320;
    f.speckles = 600;
    f.seed = q.seed;
    const GridModel m = model_grid(detail::office_floor(f));
    PlanOptions po;
    po.time_limit_s = 0;  // no budget: the sanitizer builds run this too
    const GridPlan p = plan(m, q.start, q.goal, 0.25, {}, po);
    ASSERT_TRUE(p.result.success()) << to_string(p.result.reason) << ": " << p.result.detail;
    EXPECT_TRUE(p.grid_check.ok) << p.grid_check.message;
  }
}

// The planner's check against the rectangles and the grid's check against the cells
// give the same verdict and clearance on random polylines in the rooms.
TEST(OccupancyGrid, RectangleCheckAgreesWithGridCheck) {
  SplitMix64 rng(5);
  int clear = 0, blocked = 0;
  for (const double yaw : {0.0, -1.1}) {
    OccupancyGrid g = two_rooms();
    g.yaw = yaw;
    g.origin = {-7, 3};
    const GridModel m = model_grid(g);
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<Vec2d> path;
      const int points = static_cast<int>(rng.uniform(2, 4));
      for (int k = 0; k < points; ++k)
        path.push_back(m.to_world({rng.uniform(1, 119), rng.uniform(1, 79)}));
      const double radius = rng.uniform(0, 0.2);
      Problem problem = grid_problem(m, path.front(), path.back(), radius);
      const PathCheck rectangles = check_path(problem, path);
      const GridPathCheck cells = check_path_on_grid(m, path, radius);
      ASSERT_EQ(rectangles.collision_free, cells.ok) << trial << ": " << cells.message;
      if (cells.ok) {
        ++clear;
        ASSERT_NEAR(rectangles.min_clearance, cells.min_clearance, 1e-9) << trial;
      } else {
        ++blocked;
      }
    }
  }
  EXPECT_GT(clear, 30);
  EXPECT_GT(blocked, 100);
}

TEST(OccupancyGrid, PlanRefusesBlockedStartAndGoal) {
  const OccupancyGrid g = two_rooms();
  const auto field = [&](Vec2d start, Vec2d goal, double radius) -> std::string {
    try {
      plan(g, {}, start, goal, radius);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(field({1.5, 1.8}, {5, 1}, 0).rfind("start: ", 0), 0u);         // inside the table
  EXPECT_EQ(field({0.75, 0.75}, {5.55, 3.55}, 0).rfind("goal: ", 0), 0u);  // unknown corner
  EXPECT_EQ(field({0.75, 0.75}, {-1, 1}, 0).rfind("goal: ", 0), 0u);       // outside the grid
  EXPECT_EQ(field({0.3, 0.75}, {5, 1}, 0.2).rfind("start: ", 0), 0u);      // radius hits the wall
  EXPECT_EQ(field({0.75, 0.75}, {5, 1}, -1).rfind("robot_radius: ", 0), 0u);
  GridOptions o;
  o.unknown_is_free = true;
  EXPECT_NO_THROW(plan(g, o, {0.75, 0.75}, {5.55, 3.55}, 0));
}

// A success whose path fails the grid's check becomes a collision with its message;
// failures and checked successes stay as they are.
TEST(OccupancyGrid, GridCheckFailureTurnsSuccessIntoCollision) {
  PlanResult r;
  r.reason = PlanReason::goal_reached;
  GridPathCheck c;
  c.ok = false;
  c.message = "segment 3 comes within 0 of blocked cell (1, 2)";
  detail::reject_unless_grid_clear(r, c);
  EXPECT_EQ(r.reason, PlanReason::collision);
  EXPECT_NE(r.detail.find("blocked cell (1, 2)"), std::string::npos);
  PlanResult ok;
  ok.reason = PlanReason::goal_reached;
  c.ok = true;
  detail::reject_unless_grid_clear(ok, c);
  EXPECT_TRUE(ok.success());
  PlanResult failed;
  failed.reason = PlanReason::max_steps;
  failed.detail = "ran out";
  c.ok = false;
  detail::reject_unless_grid_clear(failed, c);
  EXPECT_EQ(failed.reason, PlanReason::max_steps);
  EXPECT_EQ(failed.detail, "ran out");
}

}  // namespace
}  // namespace homotopath
