// Pictures of a map and a plan (cairo): PNG and SVG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::render {

/// An occupancy grid drawn under the map as an image, each cell its own square: the
/// grid a map was modelled from. Cells hold nav_msgs/OccupancyGrid values (-1 unknown,
/// 0 free .. 100 occupied), row-major from the bottom row; cell (x, y) covers
/// origin + R(yaw) [x, x + 1] x [y, y + 1] resolution.
struct GridRaster {
  int width = 0, height = 0;
  double resolution = 0;
  Vec2d origin{};
  double yaw = 0;  ///< radians, counter-clockwise
  std::vector<std::int8_t> cells;
};

struct RenderOptions {
  int width_px = 900;        ///< PNG width; the height follows the map's aspect ratio
  bool show_model = true;    ///< outline the planner's obstacle models
  bool show_caption = true;  ///< status, length, steps and time below the plot
  std::string title;         ///< defaults to the problem's name
  /// Used to draw the obstacle models when there is no result (a result carries its own).
  PlannerParameters parameters;
  /// When set, the grid is drawn as an image and the obstacles (its cells merged into
  /// rectangles) as outlines over it. Not owned; must outlive the call.
  const GridRaster* grid = nullptr;
};

/// Writes a PNG or SVG picture of the problem and, when `result` is not null,
/// the plan. Throws std::runtime_error when the file cannot be written.
void render_png(const Problem& problem, const PlanResult* result, const std::string& path,
                const RenderOptions& options = {});
void render_svg(const Problem& problem, const PlanResult* result, const std::string& path,
                const RenderOptions& options = {});

}  // namespace homotopath::render
