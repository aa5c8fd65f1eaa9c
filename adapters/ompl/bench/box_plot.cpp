#include "box_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace homotopath::bench {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

namespace {

constexpr int kWidth = 1000, kHeight = 560;
constexpr double kLeft = 90, kRight = 20, kTop = 50, kBottom = 80;

std::string tick_label(double v) {
  char buf[32];
  if (v != 0 && (std::abs(v) < 0.01 || std::abs(v) >= 10000))
    std::snprintf(buf, sizeof buf, "%.0e", v);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void centred_text(cairo_t* cr, double x, double y, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, x - e.width / 2 - e.x_bearing, y);
  cairo_show_text(cr, text.c_str());
}

}  // namespace

bool write_box_plot(const BoxPlot& plot, const std::string& png_path) {
  // The value range over every series (and the reference line).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const BoxSeries& s : plot.series)
    for (double v : s.values)
      if (std::isfinite(v) && (!plot.log_scale || v > 0)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (plot.reference) {
    lo = std::min(lo, *plot.reference);
    hi = std::max(hi, *plot.reference);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (plot.log_scale) {
    lo = std::pow(10, std::floor(std::log10(lo)));
    hi = std::pow(10, std::ceil(std::log10(hi)));
    if (hi <= lo) hi = lo * 10;
  } else {
    const double pad = hi > lo ? 0.05 * (hi - lo) : 0.5;
    lo = std::max(0.0, lo - pad);
    hi += pad;
  }
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto y_of = [&](double v) {
    const double t = plot.log_scale
                         ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                         : (v - lo) / (hi - lo);
    return kTop + plot_h * (1 - t);
  };

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kWidth, kHeight);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Title, axes, grid and ticks.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 18);
  centred_text(cr, kWidth / 2.0, 30, plot.title);
  cairo_set_font_size(cr, 13);
  std::vector<double> ticks;
  if (plot.log_scale) {
    for (double t = lo; t <= hi * 1.0001; t *= 10) ticks.push_back(t);
  } else {
    const double raw = (hi - lo) / 6;
    const double mag = std::pow(10, std::floor(std::log10(raw)));
    const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
    for (double t = std::ceil(lo / step) * step; t <= hi; t += step) ticks.push_back(t);
  }
  for (double t : ticks) {
    const double y = y_of(t);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, kWidth - kRight, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string label = tick_label(t);
    cairo_text_extents_t e;
    cairo_text_extents(cr, label.c_str(), &e);
    cairo_move_to(cr, kLeft - 8 - e.width, y + e.height / 2);
    cairo_show_text(cr, label.c_str());
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, kLeft, kTop, plot_w, plot_h);
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_translate(cr, 22, kTop + plot_h / 2);
  cairo_rotate(cr, -1.5707963267948966);  // the y label reads upwards
  centred_text(cr, 0, 0, plot.y_label);
  cairo_restore(cr);

  if (plot.reference) {
    const double y = y_of(*plot.reference);
    const double dash[] = {6, 4};
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, kWidth - kRight, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_move_to(cr, kLeft + 6, y - 5);
    cairo_show_text(cr, plot.reference_label.c_str());
  }

  // One box per series.
  const double slot = plot_w / static_cast<double>(std::max<std::size_t>(1, plot.series.size()));
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const BoxSeries& s = plot.series[i];
    const double cx = kLeft + slot * (static_cast<double>(i) + 0.5);
    cairo_set_source_rgb(cr, 0, 0, 0);
    centred_text(cr, cx, kTop + plot_h + 22, s.label);
    std::vector<double> v;
    for (double x : s.values)
      if (std::isfinite(x) && (!plot.log_scale || x > 0)) v.push_back(x);
    if (v.empty()) {
      cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
      centred_text(cr, cx, kTop + plot_h / 2, "no data");
      continue;
    }
    const double q0 = quantile(v, 0), q1 = quantile(v, 0.25), q2 = quantile(v, 0.5),
                 q3 = quantile(v, 0.75), q4 = quantile(v, 1);
    const double half = std::min(30.0, slot * 0.3);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, cx, y_of(q0));
    cairo_line_to(cr, cx, y_of(q4));
    cairo_stroke(cr);
    for (double q : {q0, q4}) {
      cairo_move_to(cr, cx - half / 2, y_of(q));
      cairo_line_to(cr, cx + half / 2, y_of(q));
      cairo_stroke(cr);
    }
    const double top = y_of(q3), bottom = y_of(q1);
    cairo_rectangle(cr, cx - half, top, 2 * half, std::max(1.0, bottom - top));
    cairo_set_source_rgb(cr, 0.55, 0.72, 0.9);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.2, 0.45);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, cx - half, y_of(q2));
    cairo_line_to(cr, cx + half, y_of(q2));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_font_size(cr, 11);
    centred_text(cr, cx, kTop + plot_h + 40, "n=" + std::to_string(v.size()));
    cairo_set_font_size(cr, 13);
  }

  cairo_destroy(cr);
  const bool ok = cairo_surface_write_to_png(surface, png_path.c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(surface);
  return ok;
}

}  // namespace homotopath::bench
