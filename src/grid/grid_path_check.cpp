// The exact check of a path against an occupancy grid's blocked cells
// (check_path_on_grid, occupancy_grid.hpp). Everything is in grid coordinates, where a
// cell is the unit square [x, x + 1] x [y, y + 1]: the path's vertices are taken there
// once, by the inverse of the grid's origin and yaw, and distances come back to world
// units times the resolution.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "geometry/number_text.hpp"
#include "homotopath/occupancy_grid.hpp"

namespace homotopath {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double point_segment_distance_sq(Vec2d p, Vec2d a, Vec2d b) {
  const Vec2d ab = b - a, ap = p - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
  const Vec2d d{ap.x - t * ab.x, ap.y - t * ab.y};
  return dot(d, d);
}

double point_box_distance_sq(Vec2d p, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
  const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
  return dx * dx + dy * dy;
}

// Whether the segment [a, b] meets the closed box: the part of the segment's parameter
// interval [0, 1] inside both slabs is not empty (Liang-Barsky clipping).
bool segment_meets_box(Vec2d a, Vec2d b, double x0, double y0, double x1, double y1) {
  double t_lo = 0, t_hi = 1;
  const auto clip = [&](double p, double d, double lo, double hi) {
    if (d == 0) return p >= lo && p <= hi;
    double t0 = (lo - p) / d, t1 = (hi - p) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_lo = std::max(t_lo, t0);
    t_hi = std::min(t_hi, t1);
    return t_lo <= t_hi;
  };
  return clip(a.x, b.x - a.x, x0, x1) && clip(a.y, b.y - a.y, y0, y1);
}

// Distance from the segment to the closed unit square of cell (x, y): 0 when they
// meet; otherwise the two convex sets are apart and the nearest pair has a vertex of
// one of them, so it is the least of the endpoints' distances to the square and the
// corners' distances to the segment.
double segment_cell_distance(Vec2d a, Vec2d b, int x, int y) {
  const double x0 = x, y0 = y, x1 = x0 + 1, y1 = y0 + 1;
  if (segment_meets_box(a, b, x0, y0, x1, y1)) return 0;
  double d2 =
      std::min(point_box_distance_sq(a, x0, y0, x1, y1), point_box_distance_sq(b, x0, y0, x1, y1));
  for (const Vec2d c : {Vec2d{x0, y0}, Vec2d{x1, y0}, Vec2d{x0, y1}, Vec2d{x1, y1}})
    d2 = std::min(d2, point_segment_distance_sq(c, a, b));
  return std::sqrt(d2);
}

// Distance from the segment to the outside of the grid [0, W] x [0, H] (the closure of
// the complement, so the boundary counts): 0 when an endpoint is not strictly inside;
// otherwise the segment lies inside the convex box and the distance to its boundary,
// concave along the segment, is least at an endpoint.
double segment_outside_distance(Vec2d a, Vec2d b, double width, double height) {
  double d = kInf;
  for (const Vec2d p : {a, b}) {
    if (!(p.x > 0 && p.x < width && p.y > 0 && p.y < height)) return 0;
    d = std::min({d, p.x, width - p.x, p.y, height - p.y});
  }
  return d;
}

struct Nearest {
  double distance = kInf;  // cells
  int x = -1, y = -1;
};

// The nearest blocked cell among a band of cells around the segment that holds every
// cell within `band` (cells) of it: row by row, the cells over the x-range of the part
// of the segment within the row's slab widened by band, widened by band again. One cell
// more on every side absorbs the rounding of the clipping. The distance found is the
// segment's distance to the blocked cells whenever it is <= band.
Nearest nearest_blocked_in_band(const GridModel& m, Vec2d a, Vec2d b, double band) {
  Nearest best;
  const double width = m.width, height = m.height;
  const double reach = band + 1;
  const double y_min = std::min(a.y, b.y) - reach, y_max = std::max(a.y, b.y) + reach;
  // Clamped as doubles, so that the casts stay in range.
  const int row_lo = static_cast<int>(std::clamp(std::floor(y_min), 0.0, height));
  const int row_hi = static_cast<int>(std::clamp(std::floor(y_max), -1.0, height - 1));
  const double dy = b.y - a.y, dx = b.x - a.x;
  for (int j = row_lo; j <= row_hi; ++j) {
    const double slab_lo = j - reach, slab_hi = j + 1 + reach;
    double t0 = 0, t1 = 1;
    if (dy != 0) {
      t0 = (slab_lo - a.y) / dy;
      t1 = (slab_hi - a.y) / dy;
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0);
      t1 = std::min(t1, 1.0);
      if (t0 > t1) continue;
    } else if (a.y < slab_lo || a.y > slab_hi) {
      continue;
    }
    const double xa = a.x + t0 * dx, xb = a.x + t1 * dx;
    const double x_lo = std::min(xa, xb) - reach - 1, x_hi = std::max(xa, xb) + reach;
    const int col_lo = static_cast<int>(std::clamp(std::ceil(x_lo), 0.0, width));
    const int col_hi = static_cast<int>(std::clamp(std::floor(x_hi), -1.0, width - 1));
    const std::uint8_t* row = m.blocked.data() + static_cast<std::size_t>(j) * m.width;
    // memchr skips the free cells (the mask holds 0 and 1) many at a time.
    for (int i = col_lo; i <= col_hi; ++i) {
      const void* next = std::memchr(row + i, 1, static_cast<std::size_t>(col_hi - i + 1));
      if (!next) break;
      i = static_cast<int>(static_cast<const std::uint8_t*>(next) - row);
      const double d = segment_cell_distance(a, b, i, j);
      if (d < best.distance) best = {d, i, j};
    }
  }
  return best;
}

std::string point_text(Vec2d p) {
  return "(" + detail::number_text(p.x) + ", " + detail::number_text(p.y) + ")";
}

}  // namespace

GridPathCheck check_path_on_grid(const GridModel& m, const std::vector<Vec2d>& path,
                                 double robot_radius) {
  if (!std::isfinite(robot_radius)) throw InvalidInput("robot_radius", "must be a finite number");
  if (robot_radius < 0) throw InvalidInput("robot_radius", "must be >= 0");
  if (path.empty()) throw InvalidInput("path", "has no points");
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].x) || !std::isfinite(path[i].y))
      throw InvalidInput("path[" + std::to_string(i) + "]", "must be finite");

  std::vector<Vec2d> g(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) g[i] = m.to_grid(path[i]);
  const std::size_t segments = path.size() == 1 ? 1 : path.size() - 1;
  const double radius_cells = robot_radius / m.resolution;
  const double width = m.width, height = m.height;

  GridPathCheck out;
  out.ok = true;
  out.failing_segment = segments;
  double best = kInf;  // the path's least distance so far, cells
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2d a = g[s], b = g[path.size() == 1 ? s : s + 1];
    const double outside = segment_outside_distance(a, b, width, height);
    // The band grows until it holds the segment's nearest blocked cell, or the outside
    // is nearer, or the segment cannot beat the path's best; it starts wide enough to
    // decide the collision.
    // An endpoint outside (or on the edge of) the grid puts the segment at distance 0
    // from the outside, whatever the cells.
    double band = radius_cells + 1;
    Nearest near;
    while (outside > 0) {
      near = nearest_blocked_in_band(m, a, b, band);
      const double d = std::min(near.distance, outside);
      if (d <= band || band >= best) break;
      band = std::min({2 * band, outside, best});
    }
    const bool cell_nearer = near.distance < outside;
    const double d_cells = std::min(near.distance, outside);
    if (d_cells < best) {
      best = d_cells;
      out.closest_segment = s;
      out.outside_closest = !cell_nearer;
      out.closest_x = cell_nearer ? near.x : -1;
      out.closest_y = cell_nearer ? near.y : -1;
    }
    if (out.ok && d_cells * m.resolution <= robot_radius) {
      out.ok = false;
      out.failing_segment = s;
      const std::string what = path.size() == 1
                                   ? "the point " + point_text(path[0])
                                   : "segment " + std::to_string(s) + " " + point_text(path[s]) +
                                         " to " + point_text(path[s + 1]);
      const std::string where = cell_nearer ? "blocked cell (" + std::to_string(near.x) + ", " +
                                                  std::to_string(near.y) + ")"
                                            : "the outside of the grid";
      const double distance = d_cells * m.resolution;
      out.message = what +
                    (distance > 0 ? " comes within " + detail::number_text(distance) + " of "
                                  : (cell_nearer ? " enters " : " reaches ")) +
                    where + " (robot radius " + detail::number_text(robot_radius) + ")";
    }
  }
  out.min_clearance = best * m.resolution - robot_radius;
  return out;
}

GridPathCheck check_path_on_grid(const OccupancyGrid& grid, const GridOptions& options,
                                 const std::vector<Vec2d>& path, double robot_radius) {
  return check_path_on_grid(model_grid(grid, options), path, robot_radius);
}

}  // namespace homotopath
