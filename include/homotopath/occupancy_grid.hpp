// Occupancy grids, the maps robots carry (ROS nav_msgs/OccupancyGrid), as homotopath
// problems: the blocked cells become few axis-aligned rectangles whose union is exactly
// those cells, and a path is checked exactly against the cells themselves. No I/O: the
// file readers (map_server YAML + image) build an OccupancyGrid and call this.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath {

/// An occupancy grid as nav_msgs/OccupancyGrid holds it.
///
/// Cell (x, y), 0 <= x < width, 0 <= y < height, is cells[y * width + x]. Row y = 0 is
/// the BOTTOM row (the one at the origin), as in the message; an image file's first row
/// is its top row, so a reader flips the rows. The cell's square has the world corners
///   origin + R(yaw) * (x * resolution, y * resolution)   (its corner nearest the origin)
///   ... to origin + R(yaw) * ((x + 1) * resolution, (y + 1) * resolution),
/// where R(yaw) is the counter-clockwise rotation by yaw. Values: -1 unknown, 0..100 the
/// probability of occupancy in percent (map_server's trinary mode writes 0, 100, -1).
struct OccupancyGrid {
  int width = 0;                   ///< cells along the grid's x axis
  int height = 0;                  ///< cells along the grid's y axis
  double resolution = 0;           ///< side of a cell, world units (metres) per cell
  Vec2d origin{};                  ///< world position of the corner of cell (0, 0)
  double yaw = 0;                  ///< rotation of the grid's x axis, radians, counter-clockwise
  std::vector<std::int8_t> cells;  ///< width * height values, row-major, row 0 at the bottom
};

/// How the cells' values become blocked cells.
struct GridOptions {
  /// Unknown cells (-1) are free when true, blocked when false (the safe default).
  bool unknown_is_free = false;
  /// A cell of value >= occupied_threshold (1..100) is occupied. 65 is map_server's
  /// default occupied_thresh (0.65); map_server's trinary output (0, 100, -1) reads the
  /// same for any threshold in 1..100.
  int occupied_threshold = 65;
  /// Blobs of blocked cells, 8-connected (diagonal neighbours join, so that a diagonal
  /// wall one cell thick stays whole), of fewer than this many cells are free: speckle.
  /// A blob that touches the grid's edge joins the outside, which is blocked, and is
  /// kept whatever its size. 0 keeps every blob.
  std::size_t min_obstacle_cells = 0;
};

/// Limits of a grid (validate_grid).
inline constexpr int kMaxGridSide = 1 << 20;                        ///< cells per side
inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 28;  ///< width * height
/// Rectangles a grid's problem may have (grid_obstacles): the map file's obstacle limit.
inline constexpr std::size_t kMaxGridRectangles = 1000000;

/// Throws InvalidInput naming the field ("width", "height", "cells", "cells[12]",
/// "resolution", "origin[0]", "origin[1]", "yaw", "occupied_threshold") for: width or
/// height <= 0 or above kMaxGridSide, width * height above kMaxGridCells, cells.size() !=
/// width * height, a cell value outside -1..100, a resolution that is not finite or
/// outside [1e-100, 1e100], an origin or yaw that is not finite, an origin more than
/// 2^32 cells from (0, 0) (the cells' corners would lose their place to rounding), and
/// occupied_threshold outside 1..100.
void validate_grid(const OccupancyGrid& grid, const GridOptions& options = {});

/// The blocked cells, 1 for blocked and 0 for free, as OccupancyGrid::cells: occupied
/// cells, unknown ones unless unknown_is_free, less the speckle min_obstacle_cells
/// removes (GridModel::blocked). Validates first; throws InvalidInput only.
std::vector<std::uint8_t> blocked_mask(const OccupancyGrid& grid, const GridOptions& options = {});

/// A blocked cell's rectangle in grid coordinates: the cells x0 <= x < x1, y0 <= y < y1.
struct CellRectangle {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::size_t cells() const {
    return static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0);
  }
};

/// A grid read with its options: which cells are blocked, and the rectangles that
/// cover exactly those cells.
struct GridModel {
  int width = 0, height = 0;
  double resolution = 0;
  Vec2d origin{};
  double yaw = 0;
  /// 1 for a blocked cell, 0 for a free one, as OccupancyGrid::cells: occupied cells,
  /// unknown ones unless unknown_is_free, less the speckle removed.
  std::vector<std::uint8_t> blocked;
  std::size_t blocked_cells = 0;  ///< blocked cells after the speckle's removal
  std::size_t removed_blobs = 0;  ///< speckle blobs made free by min_obstacle_cells
  std::size_t removed_cells = 0;  ///< cells of those blobs
  /// Disjoint rectangles whose union is exactly the blocked cells: runs of blocked
  /// cells along each row, a run joined to the rectangle above it when both span the
  /// same columns. Ordered by the row after their last (y1), then by x0.
  std::vector<CellRectangle> rectangles;

  bool is_blocked(int x, int y) const {
    return blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(x)] != 0;
  }
  /// World point of grid point (gx, gy) (in cells): origin + R(yaw) * resolution * g.
  Vec2d to_world(Vec2d grid_point) const;
  /// Grid point (in cells) of a world point: the inverse of to_world.
  Vec2d to_grid(Vec2d world_point) const;
};

/// Validates the grid and the options (validate_grid), then finds the blocked cells,
/// removes the speckle and covers the rest with rectangles. Throws InvalidInput only.
GridModel model_grid(const OccupancyGrid& grid, const GridOptions& options = {});

/// The model's rectangles as homotopath obstacles in world units (centre, full size,
/// angle = yaw in degrees, the shape's default repulsion), in the order of
/// GridModel::rectangles, followed by four walls one cell thick just outside the grid's
/// edges (bottom, top, left, right: the outside is blocked, and the walls keep a disc of
/// any radius inside). Throws InvalidInput ("cells") when there would be more than
/// kMaxGridRectangles.
std::vector<Obstacle> grid_obstacles(const GridModel& model);

/// The grid as a Problem: grid_obstacles(), with the grid's extent as bounds when
/// yaw == 0 (bounds are axis-aligned; a rotated grid has none and is held in by its four
/// walls alone), and the given start, goal and robot radius (not validated here).
Problem grid_problem(const GridModel& model, Vec2d start, Vec2d goal, double robot_radius);

/// The verdict of check_path_on_grid().
struct GridPathCheck {
  bool ok = false;  ///< every segment keeps a distance > robot_radius from every blocked cell
  /// The first segment (vertex, for a path of one point) within robot_radius of a blocked
  /// cell or of the outside; the number of segments when ok.
  std::size_t failing_segment = 0;
  /// Smallest distance from the path to a blocked cell's square or to the outside of the
  /// grid, minus robot_radius (world units). Exact, over the whole path.
  double min_clearance = 0;
  std::size_t closest_segment = 0;
  /// The blocked cell nearest to the path; outside_closest when the grid's outside is.
  int closest_x = -1, closest_y = -1;
  bool outside_closest = false;
  std::string message;  ///< what failed: segment, cell (x, y) or the outside, distance
};

/// Checks a polyline (world units) against the blocked cells themselves: each cell is a
/// closed square, inflated by robot_radius into a rounded square, and a segment whose
/// distance to a square is <= robot_radius collides; so does one within robot_radius of
/// the grid's outside. Exact: the segment is taken into grid coordinates (the inverse of
/// origin and yaw), the cells it could touch are a band around it, row by row, and each
/// blocked one gets the closed-form segment-square distance; nothing is sampled. Throws
/// InvalidInput for a non-finite vertex or robot_radius, or robot_radius < 0, or an empty
/// path.
GridPathCheck check_path_on_grid(const GridModel& model, const std::vector<Vec2d>& path,
                                 double robot_radius);
/// The same on the grid read with the options (model_grid() first).
GridPathCheck check_path_on_grid(const OccupancyGrid& grid, const GridOptions& options,
                                 const std::vector<Vec2d>& path, double robot_radius);

/// What plan() on a grid gives.
struct GridPlan {
  PlanResult result;
  std::size_t blocked_cells = 0;
  std::size_t rectangles = 0;  ///< GridModel::rectangles (the problem adds four walls)
  std::size_t removed_blobs = 0, removed_cells = 0;
  GridPathCheck grid_check;  ///< on a success of homotopath::plan(); default otherwise
  double model_ms = 0;       ///< model_grid(), the start's and goal's checks, grid_problem()
  double grid_check_ms = 0;  ///< check_path_on_grid() of the result
};

/// Plans on a grid: model_grid(), grid_problem() and homotopath::plan() with the
/// parameters and options, then check_path_on_grid() on a success; a success that fails
/// it becomes PlanReason::collision with the check's message (the rectangles cover the
/// blocked cells exactly, so the two checks agree but for a path that touches a cell:
/// the grid's check counts touching as collision). Throws InvalidInput for an invalid
/// grid or options, and for a start or goal ("start", "goal") within robot_radius of a
/// blocked cell or of the outside. The time budget covers homotopath::plan(); the grid's
/// modelling and the final check come on top (GridPlan reports their times).
GridPlan plan(const OccupancyGrid& grid, const GridOptions& options, Vec2d start, Vec2d goal,
              double robot_radius, const PlannerParameters& parameters = {},
              const PlanOptions& plan_options = {});
/// The same on a grid already modelled (model_grid()), for many queries on one grid;
/// GridPlan::model_ms is then only grid_problem()'s time and the start and goal checks.
GridPlan plan(const GridModel& model, Vec2d start, Vec2d goal, double robot_radius,
              const PlannerParameters& parameters = {}, const PlanOptions& plan_options = {});

}  // namespace homotopath
