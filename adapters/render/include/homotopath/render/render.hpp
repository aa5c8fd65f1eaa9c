// Pictures of a map and a plan (cairo): PNG and SVG.
#pragma once

#include <string>

#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::render {

struct RenderOptions {
  int width_px = 900;        ///< PNG width; the height follows the map's aspect ratio
  bool show_model = true;    ///< outline the planner's obstacle models
  bool show_caption = true;  ///< status, length, steps and time below the plot
  std::string title;         ///< defaults to the problem's name
  /// Used to draw the obstacle models when there is no result (a result carries its own).
  PlannerParameters parameters;
};

/// Writes a PNG or SVG picture of the problem and, when `result` is not null,
/// the plan. Throws std::runtime_error when the file cannot be written.
void render_png(const Problem& problem, const PlanResult* result, const std::string& path,
                const RenderOptions& options = {});
void render_svg(const Problem& problem, const PlanResult* result, const std::string& path,
                const RenderOptions& options = {});

}  // namespace homotopath::render
