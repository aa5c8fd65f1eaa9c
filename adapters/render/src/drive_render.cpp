// render_drive_png(): render_png()'s picture of the map with the trajectory, and below it
// the velocity panels (Fig. 29) and the caption, on a taller canvas.
#include "homotopath/render/drive_render.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cairo_picture.hpp"

namespace homotopath::render {

namespace {

using detail::ContextPtr;
using detail::SurfacePtr;

std::string number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// A step of 1, 2 or 5 times a power of ten near `raw`.
double tick_step(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * power;
}

// One panel: values over time, the limits dashed, axes with ticks and a label.
void draw_panel(cairo_t* cr, double x0, double y0, double w, double h, double unit,
                const std::vector<double>& t, const std::vector<double>& values, double limit,
                const std::string& label, bool last) {
  const double t_end = std::max(t.back(), 1e-9);
  double lo = std::min(0.0, *std::min_element(values.begin(), values.end()));
  double hi = std::max(0.0, *std::max_element(values.begin(), values.end()));
  if (limit > 0) {
    lo = std::min(lo, hi > 0 && lo >= 0 ? 0.0 : -limit);
    hi = std::max(hi, limit);
  }
  if (!(hi > lo)) hi = lo + 1;
  const double pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
  const auto px = [&](double tv) { return x0 + tv / t_end * w; };
  const auto py = [&](double v) { return y0 + h - (v - lo) / (hi - lo) * h; };

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_fill(cr);
  cairo_set_font_size(cr, 12 * unit);
  // Horizontal grid lines and value ticks.
  const double v_step = tick_step((hi - lo) / 4);
  const int v_decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(v_step) - 1e-9)));
  for (double v = std::ceil(lo / v_step) * v_step; v <= hi; v += v_step) {
    cairo_set_source_rgb(cr, 0.89, 0.89, 0.89);
    cairo_set_line_width(cr, unit);
    cairo_move_to(cr, x0, py(v));
    cairo_line_to(cr, x0 + w, py(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    const std::string text = number(std::abs(v) < 1e-12 ? 0.0 : v, v_decimals);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    cairo_move_to(cr, x0 - 6 * unit - e.x_advance, py(v) + 4 * unit);
    cairo_show_text(cr, text.c_str());
  }
  // Time ticks.
  const double t_step = tick_step(t_end / 8);
  const int t_decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(t_step) - 1e-9)));
  for (double tv = 0; tv <= t_end + 1e-9; tv += t_step) {
    cairo_set_source_rgb(cr, 0.89, 0.89, 0.89);
    cairo_move_to(cr, px(tv), y0);
    cairo_line_to(cr, px(tv), y0 + h);
    cairo_stroke(cr);
    if (last) {
      cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
      const std::string text = number(tv, t_decimals);
      cairo_text_extents_t e;
      cairo_text_extents(cr, text.c_str(), &e);
      cairo_move_to(cr, px(tv) - 0.5 * e.x_advance, y0 + h + 16 * unit);
      cairo_show_text(cr, text.c_str());
    }
  }
  // The limits, dashed.
  if (limit > 0) {
    const double dash[] = {6 * unit, 4 * unit};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
    cairo_set_line_width(cr, 1.2 * unit);
    for (double l : {limit, -limit}) {
      if (l < lo || l > hi) continue;
      cairo_move_to(cr, x0, py(l));
      cairo_line_to(cr, x0 + w, py(l));
      cairo_stroke(cr);
    }
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  // The values.
  cairo_set_source_rgb(cr, 0.00, 0.45, 0.70);
  cairo_set_line_width(cr, 1.8 * unit);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_move_to(cr, px(t.front()), py(values.front()));
  for (std::size_t i = 1; i < t.size(); ++i) cairo_line_to(cr, px(t[i]), py(values[i]));
  cairo_stroke(cr);
  // Frame and label.
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, unit);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 13 * unit);
  cairo_move_to(cr, x0 + 8 * unit, y0 + 17 * unit);
  cairo_show_text(cr, label.c_str());
  if (last) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, "t (s)", &e);
    cairo_move_to(cr, x0 + 0.5 * (w - e.x_advance), y0 + h + 34 * unit);
    cairo_show_text(cr, "t (s)");
  }
}

}  // namespace

void render_drive_png(const Problem& problem, const DrivePlot& plot, const std::string& path,
                      const RenderOptions& options) {
  const std::size_t n = plot.t.size();
  if (n < 2 || plot.x.size() != n || plot.y.size() != n || plot.v.size() != n ||
      plot.omega.size() != n)
    throw std::invalid_argument("render_drive_png: needs two or more samples of t, x, y, v, omega");

  // The map with the trajectory as the path (at most about 5000 of its points: the picture
  // has fewer pixels than that along it).
  PlanResult shown;
  shown.reason = PlanReason::goal_reached;
  const std::size_t stride = std::max<std::size_t>(1, n / 5000);
  for (std::size_t i = 0; i < n; i += stride) shown.path.push_back({plot.x[i], plot.y[i]});
  if ((n - 1) % stride != 0) shown.path.push_back({plot.x.back(), plot.y.back()});
  RenderOptions map_options = options;
  map_options.show_caption = false;
  map_options.show_model = false;
  const SurfacePtr map = detail::render_image(problem, &shown, path, map_options);
  const int width = cairo_image_surface_get_width(map.get());
  const int map_height = cairo_image_surface_get_height(map.get());
  const double unit = std::max(width / 900.0, 0.75);
  const double panel_h = 150 * unit, gap = 14 * unit, left = 70 * unit, right = 24 * unit;
  const double caption_h = (40 + 18 * static_cast<double>(plot.caption.size())) * unit;
  const int height = map_height + static_cast<int>(2 * panel_h + gap + 44 * unit + caption_h);

  SurfacePtr canvas(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(canvas.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create a picture for '" + path + "'");
  {
    ContextPtr cr(cairo_create(canvas.get()));
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_set_source_surface(cr.get(), map.get(), 0, 0);
    cairo_paint(cr.get());
    cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    const double w = width - left - right;
    double y = map_height + 6 * unit;
    draw_panel(cr.get(), left, y, w, panel_h, unit, plot.t, plot.v, plot.max_linear_speed,
               "v (m/s)", false);
    y += panel_h + gap;
    draw_panel(cr.get(), left, y, w, panel_h, unit, plot.t, plot.omega, plot.max_angular_speed,
               "omega (rad/s)", true);
    y += panel_h + 44 * unit;
    cairo_set_source_rgb(cr.get(), 0.15, 0.15, 0.15);
    cairo_set_font_size(cr.get(), 13 * unit);
    y += 18 * unit;
    cairo_move_to(cr.get(), left, y);
    cairo_show_text(cr.get(), "The path drawn is the robot centre's driven trajectory.");
    for (const std::string& line : plot.caption) {
      y += 18 * unit;
      cairo_move_to(cr.get(), left, y);
      cairo_show_text(cr.get(), line.c_str());
    }
  }
  const cairo_status_t status = cairo_surface_write_to_png(canvas.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write PNG file '" + path +
                             "': " + cairo_status_to_string(status));
}

}  // namespace homotopath::render
