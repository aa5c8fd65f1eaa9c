// A picture of a drive (homotopath::drive, or any robot's log): the driven trajectory
// over the map, drawn by render_png(), with the robot's v(t) and omega(t) below it as in
// the paper's Fig. 29. Plain numbers in, so that the renderer needs nothing of the drive
// library.
#pragma once

#include <string>
#include <vector>

#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"
#include "homotopath/render/render.hpp"

namespace homotopath::render {

/// The samples of a drive, all of one length: time (s), position, and the velocity.
struct DrivePlot {
  std::vector<double> t, x, y, v, omega;
  double max_linear_speed = 0;   ///< drawn as dashed limits when > 0, m/s
  double max_angular_speed = 0;  ///< rad/s
  /// Lines of text under the panels (mode, time to goal, errors, clearance).
  std::vector<std::string> caption;
};

/// Writes a PNG: the map with the trajectory (x, y) as its path (options.title on top; the
/// plan's own caption is left out), then the v(t) and omega(t) panels and the caption.
/// Throws std::invalid_argument for samples of different lengths or fewer than two, and
/// std::runtime_error when the file cannot be written.
void render_drive_png(const Problem& problem, const DrivePlot& plot, const std::string& path,
                      const RenderOptions& options = {});

}  // namespace homotopath::render
