// Pictures of a map and a plan with cairo. One layout, computed once in device units
// (pixels for PNG, points for SVG), is drawn onto either surface.
#include "homotopath/render/render.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cairo_picture.hpp"

namespace homotopath::render {
namespace {

struct Rgb {
  double r, g, b;
};

// Colour-blind safe choices (Okabe-Ito where possible); the obstacles stay neutral.
constexpr Rgb kBlack{0.10, 0.10, 0.10};
constexpr Rgb kText{0.15, 0.15, 0.15};
constexpr Rgb kOutside{0.95, 0.95, 0.95};
constexpr Rgb kGrid{0.89, 0.89, 0.89};
constexpr Rgb kObstacleFill{0.62, 0.62, 0.62};
constexpr Rgb kObstacleEdge{0.42, 0.42, 0.42};
constexpr Rgb kModel{0.90, 0.55, 0.00};
constexpr Rgb kPath{0.00, 0.45, 0.70};
constexpr Rgb kPartialPath{0.62, 0.20, 0.70};
constexpr Rgb kBarrier{0.80, 0.10, 0.15};
constexpr Rgb kStart{0.00, 0.62, 0.45};
constexpr Rgb kGoal{0.84, 0.15, 0.16};
constexpr Rgb kBounds{0.25, 0.25, 0.25};
constexpr Rgb kDetail{0.40, 0.40, 0.40};

void set_colour(cairo_t* cr, const Rgb& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

using detail::ContextPtr;
using detail::SurfacePtr;

bool finite(Vec2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

/// An axis-aligned box that grows to include points.
struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(Vec2d p) {
    if (!finite(p)) return;
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  void add(Vec2d c, double reach) {
    if (!std::isfinite(reach)) return;
    add({c.x - reach, c.y - reach});
    add({c.x + reach, c.y + reach});
  }
  bool valid() const { return x0 <= x1 && y0 <= y1; }
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

/// The corners of a rotated rectangle, counter-clockwise in world coordinates.
std::vector<Vec2d> rectangle_corners(const Obstacle& o) {
  const double a = o.angle_deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  const double hw = o.size.x / 2, hh = o.size.y / 2;
  const double local[4][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
  std::vector<Vec2d> out;
  for (const auto& q : local)
    out.push_back({o.center.x + c * q[0] - s * q[1], o.center.y + s * q[0] + c * q[1]});
  return out;
}

/// Points of |u/alpha|^(2 eta) + |v/beta|^(2 eta) = 1, rotated and shifted, counter-clockwise.
std::vector<Vec2d> super_ellipse_points(const ModelObstacle& m, int count) {
  const double a = m.angle_deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  const double inv_eta = 1.0 / std::max(1, m.eta);
  const auto signed_pow = [inv_eta](double x) {
    return std::copysign(std::pow(std::fabs(x), inv_eta), x);
  };
  std::vector<Vec2d> out;
  out.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double t = 2 * kPi * i / count;
    const double u = m.alpha * signed_pow(std::cos(t)), v = m.beta * signed_pow(std::sin(t));
    out.push_back({m.center.x + c * u - s * v, m.center.y + s * u + c * v});
  }
  return out;
}

/// The bounds when they describe a real rectangle, else null.
const Bounds* usable_bounds(const Problem& problem) {
  if (!problem.bounds) return nullptr;
  const Bounds& b = *problem.bounds;
  const bool ok = finite(b.min) && finite(b.max) && b.min.x < b.max.x && b.min.y < b.max.y;
  return ok ? &b : nullptr;
}

bool well_formed(const Obstacle& o) {
  if (!finite(o.center) || !std::isfinite(o.angle_deg)) return false;
  if (o.shape == ObstacleShape::circle) return std::isfinite(o.radius) && o.radius > 0;
  return finite(o.size) && o.size.x > 0 && o.size.y > 0;
}

/// The models a picture shows: the result's own, else built from the options' parameters
/// for the obstacles the planner would accept (a malformed one has no meaningful model).
std::vector<ModelObstacle> models_for(const Problem& problem, const PlanResult* result,
                                      const RenderOptions& options) {
  if (result) return result->model;
  if (!std::isfinite(problem.robot_radius) || problem.robot_radius < 0) return {};
  Problem usable = problem;
  usable.obstacles.clear();
  for (const Obstacle& o : problem.obstacles)
    if (well_formed(o)) usable.obstacles.push_back(o);
  PlannerParameters parameters = options.parameters;
  parameters.eta = std::clamp(parameters.eta, 1, 64);
  try {
    return obstacle_models(usable, parameters);
  } catch (const std::exception&) {
    return {};
  }
}

/// 1, 2 or 5 times a power of ten, the smallest not below `raw`.
double nice_step(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return 1;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0})
    if (f * power >= raw * (1 - 1e-9)) return f * power;
  return 10 * power;
}

std::string format_number(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  // "-0.0" would look like a bug on an axis.
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

std::string format_time_ms(double ms) {
  const int decimals = ms >= 100 ? 0 : ms >= 10 ? 1 : ms >= 1 ? 2 : 3;
  return format_number(ms, decimals) + " ms";
}

std::string spaced(const char* identifier) {
  std::string text = identifier;
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

// ---- text --------------------------------------------------------------------------------

struct Font {
  double size;
  bool bold = false;
  bool italic = false;
};

void use_font(cairo_t* cr, const Font& f) {
  cairo_select_font_face(cr, "sans-serif",
                         f.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         f.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, f.size);
}

double text_width(cairo_t* cr, const Font& f, const std::string& text) {
  use_font(cr, f);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

enum class Align { start, centre, end };

/// Draws text with its horizontal anchor at x and its vertical centre (of a capital) at y,
/// so that labels line up with ticks and markers regardless of descenders.
void draw_text(cairo_t* cr, const Font& f, const std::string& text, double x, double y,
               Align align = Align::start, double halo = 0) {
  use_font(cr, f);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double shift = align == Align::start    ? 0
                       : align == Align::centre ? e.x_advance / 2
                                                : e.x_advance;
  const double baseline = y + f.size * 0.36;
  cairo_move_to(cr, x - shift, baseline);
  if (halo > 0) {
    // A white outline keeps a label readable where it crosses lines or obstacles.
    cairo_save(cr);
    cairo_text_path(cr, text.c_str());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, halo);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
    cairo_restore(cr);
    cairo_fill(cr);
  } else {
    cairo_show_text(cr, text.c_str());
  }
}

/// Shortens text with an ellipsis until it fits max_width.
std::string fit_text(cairo_t* cr, const Font& f, std::string text, double max_width) {
  if (text_width(cr, f, text) <= max_width) return text;
  const std::string ellipsis = "\xe2\x80\xa6";
  while (!text.empty() && text_width(cr, f, text + ellipsis) > max_width) {
    text.pop_back();
    // Never leave half of a UTF-8 sequence behind.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80)
      text.pop_back();
    if (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0xC0) text.pop_back();
  }
  return text + ellipsis;
}

// ---- layout ------------------------------------------------------------------------------

enum class Swatch { filled, dashed, line, partial_line, start, goal, bounds, barrier };

struct LegendItem {
  Swatch swatch;
  std::string label;
  double x = 0, y = 0;  ///< left end of the swatch, vertical centre
};

struct CaptionLine {
  std::string text;
  Font font;
  Rgb colour;
  double y = 0;
};

/// Everything the drawing needs, in device units.
struct Layout {
  double width = 0, height = 0;
  double unit = 1;  ///< the size of one "design pixel" at this width
  double plot_x = 0, plot_y = 0, plot_w = 0, plot_h = 0;
  Box view;          ///< world box shown in the plot
  double scale = 1;  ///< device units per world unit, both axes
  int decimals = 0;  ///< of the tick labels
  std::vector<double> x_ticks, y_ticks;
  double tick_len = 0, tick_gap = 0;
  double x_label_y = 0, x_title_y = 0, y_title_x = 0;  ///< centres of axis text
  Font tick_font, axis_font, legend_font, marker_font;
  std::vector<LegendItem> legend;
  std::vector<CaptionLine> caption;

  double to_x(double x) const { return plot_x + (x - view.x0) * scale; }
  double to_y(double y) const { return plot_y + plot_h - (y - view.y0) * scale; }
};

// The four corners of a grid in world units.
std::array<Vec2d, 4> grid_corners(const GridRaster& g) {
  const double c = std::cos(g.yaw), s = std::sin(g.yaw);
  const double w = g.width * g.resolution, h = g.height * g.resolution;
  const auto at = [&](double u, double v) {
    return Vec2d{g.origin.x + c * u - s * v, g.origin.y + s * u + c * v};
  };
  return {at(0, 0), at(w, 0), at(w, h), at(0, h)};
}

bool drawable(const GridRaster* g) {
  return g && g->width > 0 && g->height > 0 && g->resolution > 0 &&
         g->cells.size() == static_cast<std::size_t>(g->width) * g->height;
}

Box view_box(const Problem& problem, const PlanResult* result,
             const std::vector<ModelObstacle>& models, const GridRaster* grid) {
  Box box;
  const Bounds* bounds = usable_bounds(problem);
  if (drawable(grid)) {
    for (Vec2d p : grid_corners(*grid)) box.add(p);
    box.add(problem.start);
    box.add(problem.goal);
  } else if (bounds) {
    box.add(bounds->min);
    box.add(bounds->max);
  } else {
    box.add(problem.start);
    box.add(problem.goal);
    for (const Obstacle& o : problem.obstacles) {
      if (!well_formed(o)) continue;
      if (o.shape == ObstacleShape::circle) {
        box.add(o.center, o.radius);
      } else {
        for (Vec2d p : rectangle_corners(o)) box.add(p);
      }
    }
    for (const ModelObstacle& m : models)
      box.add(m.center, m.shape == ObstacleShape::circle ? m.radius : std::hypot(m.alpha, m.beta));
    if (result)
      for (Vec2d p : result->path) box.add(p);
  }
  if (!box.valid()) box = {0, 0, 1, 1};
  // A degenerate box (one point, a horizontal line) still needs an area to show.
  const double extent = std::max({box.width(), box.height(), 1e-9});
  const double min_side = std::max(extent * 0.2, 1e-6);
  if (box.width() < min_side) {
    const double c = (box.x0 + box.x1) / 2;
    box.x0 = c - min_side / 2;
    box.x1 = c + min_side / 2;
  }
  if (box.height() < min_side) {
    const double c = (box.y0 + box.y1) / 2;
    box.y0 = c - min_side / 2;
    box.y1 = c + min_side / 2;
  }
  // A small margin keeps the bounds line, markers and labels off the frame.
  const double margin = (bounds ? 0.03 : 0.06) * std::max(box.width(), box.height());
  return {box.x0 - margin, box.y0 - margin, box.x1 + margin, box.y1 + margin};
}

std::vector<double> ticks_in(double lo, double hi, double step) {
  std::vector<double> out;
  const double first = std::ceil(lo / step - 1e-9);
  for (double i = first; i * step <= hi + step * 1e-9 && out.size() < 200; i += 1)
    out.push_back(i * step);
  return out;
}

/// Ticks at multiples of `step`; an axis much shorter than the other (a corridor) gets
/// finer ticks so that it still shows at least three.
std::vector<double> axis_ticks(double lo, double hi, double step) {
  std::vector<double> ticks = ticks_in(lo, hi, step);
  for (int i = 0; i < 8 && ticks.size() < 3; ++i) {
    step = nice_step(step * 0.99 / 2.5);  // the next smaller of 1, 2, 5 x 10^k
    ticks = ticks_in(lo, hi, step);
  }
  return ticks;
}

double tick_step(const std::vector<double>& ticks, double fallback) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : fallback;
}

std::string caption_stats(const Problem& problem, const PlanResult* result) {
  const std::string dot = "   \xc2\xb7   ";
  if (!result) {
    const std::size_t n = problem.obstacles.size();
    return "map only, " + std::to_string(n) + (n == 1 ? " obstacle" : " obstacles");
  }
  std::string status = result->success() ? "success" : "failed";
  status += " (" + spaced(to_string(result->reason)) + ")";
  char length[64];
  std::snprintf(length, sizeof length, "length %.3f", result->length);
  return status + dot + length + dot + std::to_string(result->stats.steps) + " steps" + dot +
         format_time_ms(result->stats.time_ms);
}

Layout make_layout(const Problem& problem, const PlanResult* result,
                   const std::vector<ModelObstacle>& models, const RenderOptions& options) {
  // Text is measured on a scratch surface: the real one needs the height we compute here.
  SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  ContextPtr ctx(cairo_create(scratch.get()));
  cairo_t* cr = ctx.get();

  Layout L;
  L.width = std::clamp(options.width_px, 200, 20000);
  // Sizes follow the width, but text stays legible in small pictures.
  const double u = std::max(L.width / 900.0, 0.75);
  L.unit = u;
  L.tick_font = {12.5 * u};
  L.axis_font = {14 * u, false, true};
  L.legend_font = {12.5 * u};
  L.marker_font = {14 * u, true};
  const Font title_font{14.5 * u, true};
  const Font stats_font{13.5 * u};
  const Font detail_font{12 * u};

  L.view = view_box(problem, result, models, options.grid);
  L.tick_len = 5 * u;
  L.tick_gap = 4 * u;

  // The tick step depends on the scale, the scale on the margins, the margins on the
  // tick labels: guess the plot width, then measure the labels once.
  const double guess_w = L.width * 0.86;
  const double step = nice_step(70 * u * L.view.width() / guess_w);
  L.x_ticks = axis_ticks(L.view.x0, L.view.x1, step);
  L.y_ticks = axis_ticks(L.view.y0, L.view.y1, step);
  const double finest = std::min(tick_step(L.x_ticks, step), tick_step(L.y_ticks, step));
  L.decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(finest) - 1e-9)));
  double label_w = 0;
  for (double t : L.y_ticks)
    label_w = std::max(label_w, text_width(cr, L.tick_font, format_number(t, L.decimals)));
  const double y_title_w = text_width(cr, L.axis_font, "y");

  const double left = 14 * u + y_title_w + 10 * u + label_w + L.tick_gap + L.tick_len;
  const double right = 22 * u;  // room for the last x label's right half
  const double top = 16 * u;
  const double avail_w = L.width - left - right;
  const double aspect = L.view.height() / L.view.width();
  // Very tall maps would make very tall pictures: narrow the plot instead.
  const double max_h = 1.5 * avail_w;
  L.plot_w = avail_w;
  L.plot_h = avail_w * aspect;
  if (L.plot_h > max_h) {
    L.plot_h = max_h;
    L.plot_w = max_h / aspect;
  }
  L.plot_x = left + (avail_w - L.plot_w) / 2;
  L.plot_y = top;
  L.scale = L.plot_w / L.view.width();

  L.y_title_x = L.plot_x - L.tick_len - L.tick_gap - label_w - 10 * u;
  L.x_label_y = L.plot_y + L.plot_h + L.tick_len + L.tick_gap + L.tick_font.size * 0.6;
  L.x_title_y = L.x_label_y + L.tick_font.size * 0.6 + 8 * u + L.axis_font.size * 0.5;
  double y = L.x_title_y + L.axis_font.size * 0.5;

  // Legend: rows of [swatch label], wrapped to the plot width and centred under it.
  std::vector<LegendItem> items;
  items.push_back({Swatch::filled, "obstacle"});
  if (options.show_model && !models.empty()) items.push_back({Swatch::dashed, "planning model"});
  if (usable_bounds(problem)) items.push_back({Swatch::bounds, "bounds"});
  if (result && result->path.size() >= 2)
    items.push_back(result->success() ? LegendItem{Swatch::line, "path"}
                                      : LegendItem{Swatch::partial_line, "partial path"});
  if (result && !result->barrier.empty()) items.push_back({Swatch::barrier, "barrier (no path)"});
  items.push_back({Swatch::start, "start (A)"});
  items.push_back({Swatch::goal, "goal (B)"});
  const double swatch_w = 22 * u, swatch_gap = 6 * u, item_gap = 20 * u;
  const double row_h = 20 * u;
  const double row_limit = std::max(L.plot_w, L.width * 0.8);
  std::vector<std::vector<LegendItem>> rows(1);
  std::vector<double> row_w(1, 0);
  for (LegendItem& item : items) {
    const double w = swatch_w + swatch_gap + text_width(cr, L.legend_font, item.label);
    const double needed = row_w.back() == 0 ? w : row_w.back() + item_gap + w;
    if (needed > row_limit && row_w.back() > 0) {
      rows.emplace_back();
      row_w.push_back(w);
    } else {
      row_w.back() = needed;
    }
    rows.back().push_back(item);
  }
  y += 12 * u;
  const double centre_x = L.plot_x + L.plot_w / 2;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = centre_x - row_w[r] / 2;
    const double row_y = y + row_h * (r + 0.5);
    for (LegendItem& item : rows[r]) {
      item.x = x;
      item.y = row_y;
      L.legend.push_back(item);
      x += swatch_w + swatch_gap + text_width(cr, L.legend_font, item.label) + item_gap;
    }
  }
  y += row_h * rows.size();

  if (options.show_caption) {
    const std::string title = options.title.empty() ? problem.name : options.title;
    const std::string stats = caption_stats(problem, result);
    const double text_limit = L.width - 24 * u;
    y += 10 * u;
    const double one_line =
        text_width(cr, title_font, title) + 14 * u + text_width(cr, stats_font, stats);
    if (!title.empty() && one_line <= text_limit) {
      // Title and figures on one line; drawn as two runs, so mark them with a shared y.
      L.caption.push_back({title, title_font, kBlack, y + title_font.size * 0.6});
      L.caption.push_back({stats, stats_font, kText, y + title_font.size * 0.6});
      y += title_font.size * 1.45;
    } else {
      if (!title.empty()) {
        L.caption.push_back({fit_text(cr, title_font, title, text_limit), title_font, kBlack,
                             y + title_font.size * 0.6});
        y += title_font.size * 1.45;
      }
      L.caption.push_back({fit_text(cr, stats_font, stats, text_limit), stats_font, kText,
                           y + stats_font.size * 0.6});
      y += stats_font.size * 1.45;
    }
    if (result && !result->success() && !result->detail.empty()) {
      L.caption.push_back({fit_text(cr, detail_font, result->detail, text_limit), detail_font,
                           kDetail, y + detail_font.size * 0.6});
      y += detail_font.size * 1.45;
    }
  }
  L.height = std::ceil(y + 10 * u);
  return L;
}

// ---- drawing -----------------------------------------------------------------------------

void add_circle(cairo_t* cr, const Layout& L, Vec2d c, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, L.to_x(c.x), L.to_y(c.y), std::max(r * L.scale, 0.0), 0, 2 * kPi);
}

void add_polygon(cairo_t* cr, const Layout& L, const std::vector<Vec2d>& points) {
  if (points.empty()) return;
  cairo_new_sub_path(cr);
  for (Vec2d p : points) cairo_line_to(cr, L.to_x(p.x), L.to_y(p.y));
  cairo_close_path(cr);
}

// The true shape of an obstacle as a sub-path (a malformed one adds nothing).
void add_obstacle(cairo_t* cr, const Layout& L, const Obstacle& o) {
  if (!well_formed(o)) return;
  if (o.shape == ObstacleShape::circle)
    add_circle(cr, L, o.center, o.radius);
  else
    add_polygon(cr, L, rectangle_corners(o));
}

// Grey levels of occupancy values: free white, occupied dark, unknown light grey.
std::uint8_t grid_shade(std::int8_t v) {
  if (v < 0) return 215;
  const int occupied = std::min<int>(v, 100);
  return static_cast<std::uint8_t>(255 - occupied * 190 / 100);
}

void draw_grid_raster(cairo_t* cr, const Layout& L, const GridRaster& g) {
  SurfacePtr image(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width, g.height));
  if (cairo_surface_status(image.get()) != CAIRO_STATUS_SUCCESS) return;
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  for (int y = 0; y < g.height; ++y) {
    // The image's first row is the grid's top row.
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(g.height - 1 - y) *
                                                            stride);
    const std::int8_t* cells = g.cells.data() + static_cast<std::size_t>(y) * g.width;
    for (int x = 0; x < g.width; ++x) {
      const std::uint32_t v = grid_shade(cells[x]);
      row[x] = (v << 16) | (v << 8) | v;
    }
  }
  cairo_surface_mark_dirty(image.get());
  cairo_save(cr);
  // Device <- world (y up) <- grid (rotated by yaw, cells of `resolution`) <- image rows.
  cairo_translate(cr, L.to_x(g.origin.x), L.to_y(g.origin.y));
  cairo_scale(cr, L.scale, -L.scale);
  cairo_rotate(cr, g.yaw);
  cairo_scale(cr, g.resolution, g.resolution);
  cairo_translate(cr, 0, g.height);
  cairo_scale(cr, 1, -1);
  cairo_set_source_surface(cr, image.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, g.width, g.height);
  cairo_fill(cr);
  cairo_restore(cr);
}

// The rectangles a grid's cells were merged into: thin outlines over the image.
void draw_obstacle_outlines(cairo_t* cr, const Layout& L, const Problem& problem) {
  cairo_new_path(cr);
  for (const Obstacle& o : problem.obstacles) add_obstacle(cr, L, o);
  set_colour(cr, kObstacleEdge);
  cairo_set_line_width(cr, 0.4 * L.unit);
  cairo_stroke(cr);
}

void draw_obstacles(cairo_t* cr, const Layout& L, const Problem& problem) {
  // One path for all obstacles, all wound the same way: overlaps merge, and 200+ circles
  // cost a single fill and a single stroke.
  cairo_new_path(cr);
  for (const Obstacle& o : problem.obstacles) add_obstacle(cr, L, o);
  set_colour(cr, kObstacleFill);
  cairo_fill_preserve(cr);
  set_colour(cr, kObstacleEdge);
  cairo_set_line_width(cr, 0.8 * L.unit);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_stroke(cr);
}

void draw_models(cairo_t* cr, const Layout& L, const std::vector<ModelObstacle>& models) {
  cairo_new_path(cr);
  for (const ModelObstacle& m : models) {
    if (!finite(m.center)) continue;
    if (m.shape == ObstacleShape::circle) {
      if (std::isfinite(m.radius) && m.radius > 0) add_circle(cr, L, m.center, m.radius);
    } else if (std::isfinite(m.alpha) && std::isfinite(m.beta) && m.alpha > 0 && m.beta > 0) {
      // Enough points for a smooth curve at its size on screen, few for tiny ones.
      const double perimeter = 2 * kPi * std::max(m.alpha, m.beta) * L.scale;
      const int count = std::clamp(static_cast<int>(perimeter / 2), 48, 720);
      add_polygon(cr, L, super_ellipse_points(m, count));
    }
  }
  const double dash[] = {5 * L.unit, 3.5 * L.unit};
  set_colour(cr, kModel);
  cairo_set_line_width(cr, 1.3 * L.unit);
  cairo_set_dash(cr, dash, 2, 0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// The certificate of no_path_exists: the barrier's obstacles outlined, and the closed
// curve through the witnesses that turns at each obstacle's centre (barrier.hpp).
void draw_barrier(cairo_t* cr, const Layout& L, const Problem& problem, const PlanResult& result) {
  const std::size_t n = result.barrier.size();
  cairo_new_path(cr);
  for (const BarrierLink& link : result.barrier) {
    if (link.obstacle >= 0 && link.obstacle < static_cast<long>(problem.obstacles.size()))
      add_obstacle(cr, L, problem.obstacles[static_cast<std::size_t>(link.obstacle)]);
  }
  set_colour(cr, kBarrier);
  cairo_set_line_width(cr, 1.8 * L.unit);
  cairo_stroke(cr);
  cairo_new_path(cr);
  for (std::size_t i = 0; i < n; ++i) {
    const BarrierLink& link = result.barrier[i];
    const Vec2d before = result.barrier[(i + n - 1) % n].witness;
    if (!finite(before) || !finite(link.witness)) continue;
    if (link.obstacle < 0 || link.obstacle >= static_cast<long>(problem.obstacles.size())) continue;
    const Vec2d c = problem.obstacles[static_cast<std::size_t>(link.obstacle)].center;
    cairo_move_to(cr, L.to_x(before.x), L.to_y(before.y));
    cairo_line_to(cr, L.to_x(c.x), L.to_y(c.y));
    cairo_line_to(cr, L.to_x(link.witness.x), L.to_y(link.witness.y));
  }
  const double dash[] = {3 * L.unit, 2.5 * L.unit};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.4 * L.unit);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void draw_path(cairo_t* cr, const Layout& L, const PlanResult& result) {
  bool pen_down = false;
  cairo_new_path(cr);
  for (Vec2d p : result.path) {
    if (!finite(p)) {
      pen_down = false;
      continue;
    }
    if (pen_down)
      cairo_line_to(cr, L.to_x(p.x), L.to_y(p.y));
    else
      cairo_move_to(cr, L.to_x(p.x), L.to_y(p.y));
    pen_down = true;
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  if (result.success()) {
    set_colour(cr, kPath);
    cairo_set_line_width(cr, 2.2 * L.unit);
  } else {
    const double dash[] = {7 * L.unit, 4 * L.unit};
    set_colour(cr, kPartialPath);
    cairo_set_line_width(cr, 2.0 * L.unit);
    cairo_set_dash(cr, dash, 2, 0);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void draw_start_marker(cairo_t* cr, double x, double y, double unit) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 5.5 * unit, 0, 2 * kPi);
  set_colour(cr, kStart);
  cairo_fill_preserve(cr);
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, 1.0 * unit);
  cairo_stroke(cr);
}

void draw_goal_marker(cairo_t* cr, double x, double y, double unit) {
  // A diamond, so that start and goal differ in shape as well as colour (grey-scale print).
  const double r = 7 * unit;
  cairo_new_path(cr);
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + r, y);
  cairo_line_to(cr, x, y + r);
  cairo_line_to(cr, x - r, y);
  cairo_close_path(cr);
  set_colour(cr, kGoal);
  cairo_fill_preserve(cr);
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, 1.0 * unit);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_stroke(cr);
}

/// Places a marker's label on the side away from where the path leaves (or arrives).
void draw_marker_label(cairo_t* cr, const Layout& L, const std::string& label, Vec2d at,
                       Vec2d toward) {
  double dx = L.to_x(toward.x) - L.to_x(at.x), dy = L.to_y(toward.y) - L.to_y(at.y);
  const double n = std::hypot(dx, dy);
  if (n > 1e-9) {
    dx /= n;
    dy /= n;
  } else {
    dx = -0.7071;
    dy = 0.7071;
  }
  const double offset = 15 * L.unit;
  set_colour(cr, kBlack);
  draw_text(cr, L.marker_font, label, L.to_x(at.x) - dx * offset, L.to_y(at.y) - dy * offset,
            Align::centre, 3.5 * L.unit);
}

void draw_endpoints(cairo_t* cr, const Layout& L, const Problem& problem,
                    const PlanResult* result) {
  if (!finite(problem.start) || !finite(problem.goal)) return;
  // The direction the path leaves A and enters B: a few points in, to skip tiny first steps.
  Vec2d after_start = problem.goal, before_goal = problem.start;
  if (result && result->path.size() >= 2) {
    const std::size_t n = result->path.size(), k = std::min<std::size_t>(n - 1, 5);
    after_start = result->path[k];
    if (result->success()) before_goal = result->path[n - 1 - k];
  }
  draw_start_marker(cr, L.to_x(problem.start.x), L.to_y(problem.start.y), L.unit);
  draw_goal_marker(cr, L.to_x(problem.goal.x), L.to_y(problem.goal.y), L.unit);
  draw_marker_label(cr, L, "A", problem.start, after_start);
  draw_marker_label(cr, L, "B", problem.goal, before_goal);
}

void draw_axes(cairo_t* cr, const Layout& L) {
  const double bottom = L.plot_y + L.plot_h;
  cairo_set_line_width(cr, 1.0 * L.unit);
  set_colour(cr, kBlack);
  cairo_rectangle(cr, L.plot_x, L.plot_y, L.plot_w, L.plot_h);
  cairo_stroke(cr);

  cairo_set_line_width(cr, 0.9 * L.unit);
  for (double t : L.x_ticks) {
    cairo_move_to(cr, L.to_x(t), bottom);
    cairo_line_to(cr, L.to_x(t), bottom + L.tick_len);
  }
  for (double t : L.y_ticks) {
    cairo_move_to(cr, L.plot_x, L.to_y(t));
    cairo_line_to(cr, L.plot_x - L.tick_len, L.to_y(t));
  }
  cairo_stroke(cr);

  set_colour(cr, kText);
  for (double t : L.x_ticks)
    draw_text(cr, L.tick_font, format_number(t, L.decimals), L.to_x(t), L.x_label_y, Align::centre);
  for (double t : L.y_ticks)
    draw_text(cr, L.tick_font, format_number(t, L.decimals), L.plot_x - L.tick_len - L.tick_gap,
              L.to_y(t), Align::end);
  set_colour(cr, kBlack);
  draw_text(cr, L.axis_font, "x", L.plot_x + L.plot_w / 2, L.x_title_y, Align::centre);
  draw_text(cr, L.axis_font, "y", L.y_title_x, L.plot_y + L.plot_h / 2, Align::end);
}

void draw_grid(cairo_t* cr, const Layout& L) {
  set_colour(cr, kGrid);
  cairo_set_line_width(cr, 0.6 * L.unit);
  for (double t : L.x_ticks) {
    cairo_move_to(cr, L.to_x(t), L.plot_y);
    cairo_line_to(cr, L.to_x(t), L.plot_y + L.plot_h);
  }
  for (double t : L.y_ticks) {
    cairo_move_to(cr, L.plot_x, L.to_y(t));
    cairo_line_to(cr, L.plot_x + L.plot_w, L.to_y(t));
  }
  cairo_stroke(cr);
}

// A dashed line of a legend's swatch: `dash` holds the dash and the gap.
void dashed_swatch(cairo_t* cr, double x, double y, double w, std::array<double, 2> dash,
                   const Rgb& colour, double width) {
  cairo_set_dash(cr, dash.data(), 2, 0);
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + w, y);
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void draw_swatch(cairo_t* cr, const Layout& L, Swatch swatch, double x, double y, double w) {
  const double u = L.unit;
  cairo_new_path(cr);
  switch (swatch) {
    case Swatch::filled:
      cairo_rectangle(cr, x + 3 * u, y - 6 * u, w - 6 * u, 12 * u);
      set_colour(cr, kObstacleFill);
      cairo_fill_preserve(cr);
      set_colour(cr, kObstacleEdge);
      cairo_set_line_width(cr, 0.8 * u);
      cairo_stroke(cr);
      break;
    case Swatch::dashed: dashed_swatch(cr, x, y, w, {5 * u, 3.5 * u}, kModel, 1.3 * u); break;
    case Swatch::bounds:
      cairo_rectangle(cr, x + 3 * u, y - 6 * u, w - 6 * u, 12 * u);
      set_colour(cr, kBounds);
      cairo_set_line_width(cr, 1.2 * u);
      cairo_stroke(cr);
      break;
    case Swatch::line:
    case Swatch::partial_line: {
      const bool partial = swatch == Swatch::partial_line;
      const double dash[] = {7 * u, 4 * u};
      if (partial) cairo_set_dash(cr, dash, 2, 0);
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + w, y);
      set_colour(cr, partial ? kPartialPath : kPath);
      cairo_set_line_width(cr, (partial ? 2.0 : 2.2) * u);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      break;
    }
    case Swatch::barrier: dashed_swatch(cr, x, y, w, {3 * u, 2.5 * u}, kBarrier, 1.4 * u); break;
    case Swatch::start: draw_start_marker(cr, x + w / 2, y, u); break;
    case Swatch::goal: draw_goal_marker(cr, x + w / 2, y, u); break;
  }
}

void draw_legend(cairo_t* cr, const Layout& L) {
  const double swatch_w = 22 * L.unit, swatch_gap = 6 * L.unit;
  for (const LegendItem& item : L.legend) {
    draw_swatch(cr, L, item.swatch, item.x, item.y, swatch_w);
    set_colour(cr, kText);
    draw_text(cr, L.legend_font, item.label, item.x + swatch_w + swatch_gap, item.y);
  }
}

void draw_caption(cairo_t* cr, const Layout& L) {
  // Consecutive lines at the same height are runs of one line: centre them together.
  for (std::size_t i = 0; i < L.caption.size();) {
    std::size_t j = i + 1;
    while (j < L.caption.size() && L.caption[j].y == L.caption[i].y) ++j;
    const double gap = 14 * L.unit;
    double total = 0;
    for (std::size_t k = i; k < j; ++k)
      total += text_width(cr, L.caption[k].font, L.caption[k].text) + (k > i ? gap : 0);
    double x = (L.width - total) / 2;
    for (std::size_t k = i; k < j; ++k) {
      set_colour(cr, L.caption[k].colour);
      draw_text(cr, L.caption[k].font, L.caption[k].text, x, L.caption[k].y);
      x += text_width(cr, L.caption[k].font, L.caption[k].text) + gap;
    }
    i = j;
  }
}

void draw_figure(cairo_t* cr, const Layout& L, const Problem& problem, const PlanResult* result,
                 const std::vector<ModelObstacle>& models, const RenderOptions& options) {
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GOOD);
  cairo_set_tolerance(cr, 0.25);
  cairo_font_options_t* fonts = cairo_font_options_create();
  cairo_font_options_set_antialias(fonts, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_metrics(fonts, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, fonts);
  cairo_font_options_destroy(fonts);

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Everything of the map is clipped to the plot; axes, legend and caption are outside.
  cairo_save(cr);
  cairo_rectangle(cr, L.plot_x, L.plot_y, L.plot_w, L.plot_h);
  cairo_clip(cr);
  const Bounds* bounds = usable_bounds(problem);
  if (bounds) {
    // Shade what lies outside the bounds, where the robot's centre may not go.
    const Bounds& b = *bounds;
    set_colour(cr, kOutside);
    cairo_paint(cr);
    cairo_rectangle(cr, L.to_x(b.min.x), L.to_y(b.max.y), (b.max.x - b.min.x) * L.scale,
                    (b.max.y - b.min.y) * L.scale);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
  }
  draw_grid(cr, L);
  if (drawable(options.grid)) {
    draw_grid_raster(cr, L, *options.grid);
    draw_obstacle_outlines(cr, L, problem);
  } else {
    draw_obstacles(cr, L, problem);
  }
  if (options.show_model) draw_models(cr, L, models);
  if (bounds) {
    const Bounds& b = *bounds;
    cairo_rectangle(cr, L.to_x(b.min.x), L.to_y(b.max.y), (b.max.x - b.min.x) * L.scale,
                    (b.max.y - b.min.y) * L.scale);
    set_colour(cr, kBounds);
    cairo_set_line_width(cr, 1.2 * L.unit);
    cairo_stroke(cr);
  }
  if (result && !result->barrier.empty()) draw_barrier(cr, L, problem, *result);
  if (result && result->path.size() >= 2) draw_path(cr, L, *result);
  draw_endpoints(cr, L, problem, result);
  cairo_restore(cr);

  draw_axes(cr, L);
  draw_legend(cr, L);
  draw_caption(cr, L);
}

std::string status_text(cairo_status_t status) {
  return cairo_status_to_string(status);
}

}  // namespace

SurfacePtr detail::render_image(const Problem& problem, const PlanResult* result,
                                const std::string& path, const RenderOptions& options) {
  const std::vector<ModelObstacle> models = models_for(problem, result, options);
  const Layout layout = make_layout(problem, result, models, options);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(layout.width),
                                                static_cast<int>(layout.height)));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create a picture for '" + path +
                             "': " + status_text(cairo_surface_status(surface.get())));
  {
    ContextPtr cr(cairo_create(surface.get()));
    draw_figure(cr.get(), layout, problem, result, models, options);
  }
  return surface;
}

void render_png(const Problem& problem, const PlanResult* result, const std::string& path,
                const RenderOptions& options) {
  const SurfacePtr surface = detail::render_image(problem, result, path, options);
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write PNG file '" + path + "': " + status_text(status));
}

void render_svg(const Problem& problem, const PlanResult* result, const std::string& path,
                const RenderOptions& options) {
  const std::vector<ModelObstacle> models = models_for(problem, result, options);
  const Layout layout = make_layout(problem, result, models, options);
  SurfacePtr surface(cairo_svg_surface_create(path.c_str(), layout.width, layout.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write SVG file '" + path +
                             "': " + status_text(cairo_surface_status(surface.get())));
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
  cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
#endif
  {
    ContextPtr cr(cairo_create(surface.get()));
    draw_figure(cr.get(), layout, problem, result, models, options);
  }
  // The file is completed (and write errors surface) only when the surface finishes.
  cairo_surface_finish(surface.get());
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write SVG file '" + path + "': " + status_text(status));
}

}  // namespace homotopath::render
