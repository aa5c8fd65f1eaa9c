// Occupancy grids: validation, the blocked cells, speckle removal, the covering
// rectangles, and the grid as a Problem (occupancy_grid.hpp).
#include "homotopath/occupancy_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "geometry/number_text.hpp"
#include "grid/grid_plan.hpp"

namespace homotopath {

namespace {

// The grid's corners must keep their place to well below a cell at the origin's
// magnitude: 2^32 cells from (0, 0) leaves 2^-20 of a cell of rounding.
constexpr double kMaxOriginCells = 4294967296.0;
constexpr double kMinResolution = 1e-100, kMaxResolution = 1e100;

// Flood fill over the 8-connected blobs of blocked cells, a span of a row at a time: a
// blob of fewer than `min_cells` cells that does not touch the grid's edge becomes free.
// Visited cells are marked 2 and set back to 1 at the end, so the fill needs no mask of
// its own; its memory is a stack of seeds (one per span found next to a filled one) and
// the spans of the blob's first min_cells cells, to clear them.
void remove_speckle(GridModel& m, std::size_t min_cells) {
  const std::size_t w = static_cast<std::size_t>(m.width), h = static_cast<std::size_t>(m.height);
  std::uint8_t* const cells = m.blocked.data();
  struct Span {
    std::size_t start, length;
  };
  std::vector<std::size_t> seeds;
  std::vector<Span> spans;
  for (std::size_t first = 0; first < m.blocked.size(); ++first) {
    if (cells[first] != 1) continue;
    seeds.assign(1, first);
    spans.clear();
    std::size_t size = 0;
    bool touches_edge = false;
    while (!seeds.empty()) {
      const std::size_t k = seeds.back();
      seeds.pop_back();
      if (cells[k] != 1) continue;  // filled since it was pushed
      const std::size_t y = k / w;
      std::uint8_t* const row = cells + y * w;
      std::size_t x0 = k - y * w, x1 = x0 + 1;
      while (x0 > 0 && row[x0 - 1] == 1) --x0;
      while (x1 < w && row[x1] == 1) ++x1;
      std::fill(row + x0, row + x1, std::uint8_t{2});
      if (size < min_cells) spans.push_back({y * w + x0, x1 - x0});
      size += x1 - x0;
      if (x0 == 0 || x1 == w || y == 0 || y + 1 == h) touches_edge = true;
      // The rows below and above, over the span widened by one (diagonal neighbours).
      const std::size_t lo = x0 > 0 ? x0 - 1 : 0, hi = x1 < w ? x1 + 1 : w;
      for (const std::size_t ny : {y - 1, y + 1}) {
        if (ny >= h) continue;  // y - 1 wraps round at y = 0
        const std::uint8_t* const next = cells + ny * w;
        for (std::size_t x = lo; x < hi; ++x)
          if (next[x] == 1 && (x == lo || next[x - 1] != 1)) seeds.push_back(ny * w + x);
      }
    }
    if (size < min_cells && !touches_edge) {
      for (const Span& s : spans) std::fill_n(cells + s.start, s.length, std::uint8_t{0});
      ++m.removed_blobs;
      m.removed_cells += size;
    }
  }
  for (std::uint8_t& b : m.blocked)
    if (b == 2) b = 1;
}

// Runs of blocked cells along each row; a run continues the rectangle of the row below
// when both span the same columns. Open rectangles, like the runs of a row, are
// disjoint and sorted by x0, so one pass over the row's runs pairs them.
std::vector<CellRectangle> cover_with_rectangles(const GridModel& m) {
  std::vector<CellRectangle> done, open, next_open;
  const std::size_t w = static_cast<std::size_t>(m.width);
  for (int y = 0; y < m.height; ++y) {
    const std::uint8_t* row = m.blocked.data() + static_cast<std::size_t>(y) * w;
    next_open.clear();
    std::size_t k = 0;
    int x = 0;
    while (x < m.width) {
      while (x < m.width && row[x] == 0) ++x;
      if (x == m.width) break;
      const int x0 = x;
      while (x < m.width && row[x] != 0) ++x;
      const int x1 = x;
      for (; k < open.size() && open[k].x0 < x0; ++k) {
        open[k].y1 = y;
        done.push_back(open[k]);
      }
      if (k < open.size() && open[k].x0 == x0 && open[k].x1 == x1) {
        next_open.push_back(open[k++]);
      } else {
        next_open.push_back({x0, y, x1, y + 1});
      }
    }
    for (; k < open.size(); ++k) {
      open[k].y1 = y;
      done.push_back(open[k]);
    }
    std::swap(open, next_open);
  }
  for (CellRectangle& r : open) {
    r.y1 = m.height;
    done.push_back(r);
  }
  return done;
}

}  // namespace

void validate_grid(const OccupancyGrid& g, const GridOptions& options) {
  if (g.width <= 0)
    throw InvalidInput("width", "must be > 0 (got " + std::to_string(g.width) + ")");
  if (g.height <= 0)
    throw InvalidInput("height", "must be > 0 (got " + std::to_string(g.height) + ")");
  if (g.width > kMaxGridSide)
    throw InvalidInput("width", std::to_string(g.width) + " cells is more than the limit of " +
                                    std::to_string(kMaxGridSide));
  if (g.height > kMaxGridSide)
    throw InvalidInput("height", std::to_string(g.height) + " cells is more than the limit of " +
                                     std::to_string(kMaxGridSide));
  const std::size_t n = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  if (n > kMaxGridCells)
    throw InvalidInput("width", "width * height = " + std::to_string(n) +
                                    " cells is more than the limit of " +
                                    std::to_string(kMaxGridCells));
  if (g.cells.size() != n)
    throw InvalidInput("cells", "has " + std::to_string(g.cells.size()) +
                                    " values, width * height = " + std::to_string(n));
  if (!std::isfinite(g.resolution)) throw InvalidInput("resolution", "must be a finite number");
  if (!(g.resolution > 0))
    throw InvalidInput("resolution", "must be > 0 (got " + detail::number_text(g.resolution) + ")");
  if (g.resolution < kMinResolution || g.resolution > kMaxResolution)
    throw InvalidInput("resolution", "must be within [1e-100, 1e100] (got " +
                                         detail::number_text(g.resolution) + ")");
  if (!std::isfinite(g.origin.x)) throw InvalidInput("origin[0]", "must be a finite number");
  if (!std::isfinite(g.origin.y)) throw InvalidInput("origin[1]", "must be a finite number");
  const double max_origin = kMaxOriginCells * g.resolution;
  if (std::fabs(g.origin.x) > max_origin)
    throw InvalidInput("origin[0]", "lies more than 2^32 cells (" +
                                        detail::number_text(max_origin) +
                                        ") from 0: the cells' corners would lose their place");
  if (std::fabs(g.origin.y) > max_origin)
    throw InvalidInput("origin[1]", "lies more than 2^32 cells (" +
                                        detail::number_text(max_origin) +
                                        ") from 0: the cells' corners would lose their place");
  if (!std::isfinite(g.yaw)) throw InvalidInput("yaw", "must be a finite number");
  if (options.occupied_threshold < 1 || options.occupied_threshold > 100)
    throw InvalidInput("occupied_threshold", "must be in 1..100 (got " +
                                                 std::to_string(options.occupied_threshold) + ")");
  for (std::size_t k = 0; k < n; ++k) {
    const int v = g.cells[k];
    if (v < -1 || v > 100)
      throw InvalidInput("cells[" + std::to_string(k) + "]",
                         "cell (" + std::to_string(k % static_cast<std::size_t>(g.width)) + ", " +
                             std::to_string(k / static_cast<std::size_t>(g.width)) +
                             ") has value " + std::to_string(v) +
                             ": must be -1 (unknown) or 0..100");
  }
}

Vec2d GridModel::to_world(Vec2d g) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double u = g.x * resolution, v = g.y * resolution;
  return {origin.x + (c * u - s * v), origin.y + (s * u + c * v)};
}

Vec2d GridModel::to_grid(Vec2d p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = p.x - origin.x, dy = p.y - origin.y;
  return {(c * dx + s * dy) / resolution, (c * dy - s * dx) / resolution};
}

namespace {

// The model without its rectangles: the grid's frame and the blocked cells.
GridModel blocked_model(const OccupancyGrid& grid, const GridOptions& options) {
  validate_grid(grid, options);
  GridModel m;
  m.width = grid.width;
  m.height = grid.height;
  m.resolution = grid.resolution;
  m.origin = grid.origin;
  m.yaw = grid.yaw;
  m.blocked.resize(grid.cells.size());
  const std::int8_t threshold = static_cast<std::int8_t>(options.occupied_threshold);
  const std::uint8_t unknown = options.unknown_is_free ? 0 : 1;
  for (std::size_t k = 0; k < grid.cells.size(); ++k) {
    const std::int8_t v = grid.cells[k];
    m.blocked[k] = v < 0 ? unknown : static_cast<std::uint8_t>(v >= threshold);
  }
  // Every blob has at least one cell: fewer than 0 or 1 cells removes nothing.
  if (options.min_obstacle_cells > 1) remove_speckle(m, options.min_obstacle_cells);
  m.blocked_cells = static_cast<std::size_t>(std::count(m.blocked.begin(), m.blocked.end(), 1));
  return m;
}

}  // namespace

std::vector<std::uint8_t> blocked_mask(const OccupancyGrid& grid, const GridOptions& options) {
  return blocked_model(grid, options).blocked;
}

GridModel model_grid(const OccupancyGrid& grid, const GridOptions& options) {
  GridModel m = blocked_model(grid, options);
  m.rectangles = cover_with_rectangles(m);
  return m;
}

std::vector<Obstacle> grid_obstacles(const GridModel& m) {
  if (m.rectangles.size() > kMaxGridRectangles)
    throw InvalidInput("cells", "the blocked cells need " + std::to_string(m.rectangles.size()) +
                                    " rectangles, more than the limit of " +
                                    std::to_string(kMaxGridRectangles) +
                                    " (min_obstacle_cells removes speckle)");
  const double angle_deg = m.yaw * (180 / kPi);
  std::vector<Obstacle> obstacles;
  obstacles.reserve(m.rectangles.size() + 4);
  const auto add = [&](double x0, double y0, double x1, double y1) {
    const Vec2d center = m.to_world({0.5 * (x0 + x1), 0.5 * (y0 + y1)});
    obstacles.push_back(Obstacle::rectangle(
        center, {(x1 - x0) * m.resolution, (y1 - y0) * m.resolution}, angle_deg));
  };
  for (const CellRectangle& r : m.rectangles) add(r.x0, r.y0, r.x1, r.y1);
  const double w = m.width, h = m.height;
  add(-1, -1, w + 1, 0);  // bottom, over the corners
  add(-1, h, w + 1, h + 1);
  add(-1, 0, 0, h);  // left
  add(w, 0, w + 1, h);
  return obstacles;
}

Problem grid_problem(const GridModel& m, Vec2d start, Vec2d goal, double robot_radius) {
  Problem p;
  p.name = "occupancy-grid";
  p.start = start;
  p.goal = goal;
  p.robot_radius = robot_radius;
  p.obstacles = grid_obstacles(m);
  if (m.yaw == 0)
    p.bounds = Bounds{m.origin,
                      {m.origin.x + m.width * m.resolution, m.origin.y + m.height * m.resolution}};
  return p;
}

GridPlan plan(const GridModel& model, Vec2d start, Vec2d goal, double robot_radius,
              const PlannerParameters& parameters, const PlanOptions& plan_options) {
  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  GridPlan out;
  auto t = Clock::now();
  if (!std::isfinite(robot_radius)) throw InvalidInput("robot_radius", "must be a finite number");
  if (robot_radius < 0) throw InvalidInput("robot_radius", "must be >= 0");
  const auto require_free = [&](Vec2d q, const char* field) {
    if (!std::isfinite(q.x))
      throw InvalidInput(std::string(field) + "[0]", "must be a finite number");
    if (!std::isfinite(q.y))
      throw InvalidInput(std::string(field) + "[1]", "must be a finite number");
    const GridPathCheck c = check_path_on_grid(model, {q}, robot_radius);
    if (!c.ok) throw InvalidInput(field, c.message);
  };
  require_free(start, "start");
  require_free(goal, "goal");
  const Problem problem = grid_problem(model, start, goal, robot_radius);
  out.blocked_cells = model.blocked_cells;
  out.rectangles = model.rectangles.size();
  out.removed_blobs = model.removed_blobs;
  out.removed_cells = model.removed_cells;
  out.model_ms = ms_since(t);
  out.result = plan(problem, parameters, plan_options);
  if (out.result.success()) {
    t = Clock::now();
    out.grid_check = check_path_on_grid(model, out.result.path, robot_radius);
    out.grid_check_ms = ms_since(t);
    detail::reject_unless_grid_clear(out.result, out.grid_check);
  }
  return out;
}

GridPlan plan(const OccupancyGrid& grid, const GridOptions& options, Vec2d start, Vec2d goal,
              double robot_radius, const PlannerParameters& parameters,
              const PlanOptions& plan_options) {
  const auto t = std::chrono::steady_clock::now();
  const GridModel model = model_grid(grid, options);
  const double model_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  GridPlan out = plan(model, start, goal, robot_radius, parameters, plan_options);
  out.model_ms += model_ms;
  return out;
}

}  // namespace homotopath
