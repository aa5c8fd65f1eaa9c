// Internal: a uniform grid over the axis-aligned boxes of items (obstacles), each item
// listed in every cell its box touches, for "which items may be near this point, this
// segment, this box" without a scan of them all. Used by the route search
// (shortest_path.cpp, tangent_graph*.cpp) and by the route's widening
// (route_clearance.cpp). No I/O.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "homotopath/problem.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath {

struct AxisBox {
  Vec2d lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2d hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  void include(Vec2d p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  void include(const AxisBox& other) {
    include(other.lo);
    include(other.hi);
  }
  AxisBox padded(double margin) const {
    return {{lo.x - margin, lo.y - margin}, {hi.x + margin, hi.y + margin}};
  }
};

class BoxGrid {
 public:
  BoxGrid() = default;
  // Square cells over `extent`, about `cells_per_item` of them per item and at most
  // `max_cells` per side; item k's box is boxes[k].
  BoxGrid(const detail::ScratchVector<AxisBox>& boxes, const AxisBox& extent, double cells_per_item,
          int max_cells)
      : origin_(extent.lo), last_visit_(boxes.size(), 0) {
    const double width = extent.hi.x - extent.lo.x, height = extent.hi.y - extent.lo.y;
    const double cells = std::max(1.0, cells_per_item * static_cast<double>(boxes.size()));
    cell_size_ =
        std::max({std::sqrt(width * height / cells), width / max_cells, height / max_cells});
    // Items much larger than the cells would each be listed in very many (100000 circles
    // of radii up to 0.05 in the unit square: 2000 cells each, 800 MB of lists): cells of
    // at least half the items' mean side keep it to about nine.
    if (!boxes.empty()) {
      double sides = 0;
      for (const AxisBox& box : boxes) sides += (box.hi.x - box.lo.x) + (box.hi.y - box.lo.y);
      const double mean_side = sides / (2.0 * static_cast<double>(boxes.size()));
      if (std::isfinite(mean_side)) cell_size_ = std::max(cell_size_, 0.5 * mean_side);
    }
    if (!(cell_size_ > 0)) cell_size_ = std::max({width, height, 1.0});
    columns_ = std::clamp(static_cast<int>(std::ceil(width / cell_size_)), 1, max_cells);
    rows_ = std::clamp(static_cast<int>(std::ceil(height / cell_size_)), 1, max_cells);
    cells_of_.resize(boxes.size());
    for (std::size_t k = 0; k < boxes.size(); ++k)
      cells_of_[k] = {column(boxes[k].lo.x), column(boxes[k].hi.x), row(boxes[k].lo.y),
                      row(boxes[k].hi.y)};
    fill_cells([](std::size_t) { return true; });
  }

  // The same grid with only the items k with keep[k] set.
  void select(const BoxGrid& all, const detail::ScratchVector<char>& keep) {
    origin_ = all.origin_;
    cell_size_ = all.cell_size_;
    columns_ = all.columns_;
    rows_ = all.rows_;
    cells_of_ = all.cells_of_;
    last_visit_.assign(all.last_visit_.size(), 0);
    visit_ = 0;
    fill_cells([&](std::size_t k) { return keep[k] != 0; });
  }

  // Calls hit(k) for the items listed in p's cell; true as soon as one returns true.
  template <class Hit>
  bool any_at_point(Vec2d p, Hit&& hit) const {
    const std::size_t c = cell_index(column(p.x), row(p.y));
    for (std::uint32_t i = cell_begin_[c]; i < cell_begin_[c + 1]; ++i)
      if (hit(items_[i])) return true;
    return false;
  }

  // Calls hit(k) once for each item listed in a cell the segment crosses, walking
  // from a to b (a grid walk after Amanatides and Woo); true as soon as one returns true.
  template <class Hit>
  bool any_along_segment(Vec2d a, Vec2d b, Hit&& hit) {
    ++visit_;
    int x = column(a.x), y = row(a.y);
    const int end_x = column(b.x), end_y = row(b.y);
    const double dx = b.x - a.x, dy = b.y - a.y;
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    const double infinity = std::numeric_limits<double>::infinity();
    const double delta_x = dx != 0 ? cell_size_ / std::fabs(dx) : infinity;
    const double delta_y = dy != 0 ? cell_size_ / std::fabs(dy) : infinity;
    double next_x =
        dx != 0 ? (origin_.x + (x + (dx > 0 ? 1 : 0)) * cell_size_ - a.x) / dx : infinity;
    double next_y =
        dy != 0 ? (origin_.y + (y + (dy > 0 ? 1 : 0)) * cell_size_ - a.y) / dy : infinity;
    // Rounding may step past the last cell: never walk more cells than the two spans.
    for (int steps = std::abs(end_x - x) + std::abs(end_y - y); steps >= 0; --steps) {
      const std::size_t c = cell_index(x, y);
      for (std::uint32_t i = cell_begin_[c]; i < cell_begin_[c + 1]; ++i) {
        const std::uint32_t k = items_[i];
        if (last_visit_[k] == visit_) continue;
        last_visit_[k] = visit_;
        if (hit(k)) return true;
      }
      if (next_x < next_y) {
        x = std::clamp(x + step_x, 0, columns_ - 1);
        next_x += delta_x;
      } else {
        y = std::clamp(y + step_y, 0, rows_ - 1);
        next_y += delta_y;
      }
    }
    return false;
  }

  // Cell by cell visits: begin_visits(), then visit_cell(x, y, visit) calls visit(k)
  // for the items listed in cell (x, y) not visited since begin_visits().
  void begin_visits() { ++visit_; }
  template <class Visit>
  void visit_cell(int x, int y, Visit&& visit) {
    const std::size_t c = cell_index(x, y);
    for (std::uint32_t i = cell_begin_[c]; i < cell_begin_[c + 1]; ++i) {
      const std::uint32_t k = items_[i];
      if (last_visit_[k] == visit_) continue;
      last_visit_[k] = visit_;
      visit(k);
    }
  }
  std::uint32_t items_in_cell(int x, int y) const {
    const std::size_t c = cell_index(x, y);
    return cell_begin_[c + 1] - cell_begin_[c];
  }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  Vec2d origin() const { return origin_; }
  double cell_size() const { return cell_size_; }

  // Calls visit(k) once for each item listed in a cell the box touches.
  template <class Visit>
  void for_each_in_box(const AxisBox& box, Visit&& visit) {
    ++visit_;
    for (int y = row(box.lo.y); y <= row(box.hi.y); ++y)
      for (int x = column(box.lo.x); x <= column(box.hi.x); ++x) {
        const std::size_t c = cell_index(x, y);
        for (std::uint32_t i = cell_begin_[c]; i < cell_begin_[c + 1]; ++i) {
          const std::uint32_t k = items_[i];
          if (last_visit_[k] == visit_) continue;
          last_visit_[k] = visit_;
          visit(k);
        }
      }
  }

 private:
  struct CellRange {
    int x0, x1, y0, y1;
  };

  // Each cell's list of the items `listed` accepts whose boxes touch it.
  template <class Listed>
  void fill_cells(Listed&& listed) {
    cell_begin_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
    for (std::size_t k = 0; k < cells_of_.size(); ++k) {
      if (!listed(k)) continue;
      const CellRange& cells = cells_of_[k];
      for (int y = cells.y0; y <= cells.y1; ++y)
        for (int x = cells.x0; x <= cells.x1; ++x) ++cell_begin_[cell_index(x, y) + 1];
    }
    for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
    items_.resize(cell_begin_.back());
    fill_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
    for (std::size_t k = 0; k < cells_of_.size(); ++k) {
      if (!listed(k)) continue;
      const CellRange& cells = cells_of_[k];
      for (int y = cells.y0; y <= cells.y1; ++y)
        for (int x = cells.x0; x <= cells.x1; ++x)
          items_[fill_[cell_index(x, y)]++] = static_cast<std::uint32_t>(k);
    }
  }

  int column(double x) const { return to_cell((x - origin_.x) / cell_size_, columns_); }
  int row(double y) const { return to_cell((y - origin_.y) / cell_size_, rows_); }
  static int to_cell(double t, int count) {
    return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(count - 1)));
  }
  std::size_t cell_index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(x);
  }

  Vec2d origin_{};
  double cell_size_ = 1;
  int columns_ = 1, rows_ = 1;
  detail::ScratchVector<CellRange> cells_of_;  // of each item's box
  detail::ScratchVector<std::uint32_t> cell_begin_, items_, fill_;
  detail::ScratchVector<std::uint32_t> last_visit_;
  std::uint32_t visit_ = 0;
};

}  // namespace homotopath
