// The render module's one exported symbol (render_module.hpp).
#include "homotopath/render/render_module.hpp"

#include <cstdio>
#include <exception>

namespace {

using homotopath::PlanResult;
using homotopath::Problem;
using homotopath::render::RenderOptions;

// Runs one renderer with no exception leaving it: true when it drew, else false with
// the message in `error`.
template <class Draw>
bool guarded(const char* path, char* error, std::size_t error_size, Draw draw) noexcept {
  try {
    draw();
    return true;
  } catch (const std::exception& e) {
    std::snprintf(error, error_size, "%s", e.what());
  } catch (...) {
    std::snprintf(error, error_size, "%s: the picture could not be drawn", path);
  }
  return false;
}

template <void (*Render)(const Problem&, const PlanResult*, const std::string&,
                         const RenderOptions&)>
bool draw(const Problem& problem, const PlanResult* result, const char* path,
          const RenderOptions& options, char* error, std::size_t error_size) noexcept {
  return guarded(path, error, error_size, [&] { Render(problem, result, path, options); });
}

bool draw_drive(const Problem& problem, const homotopath::render::DrivePlot& plot, const char* path,
                const RenderOptions& options, char* error, std::size_t error_size) noexcept {
  return guarded(path, error, error_size,
                 [&] { homotopath::render::render_drive_png(problem, plot, path, options); });
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const homotopath::render::ModuleApi*
homotopath_render_module_api() {
  static const homotopath::render::ModuleApi api = [] {
    homotopath::render::ModuleApi a;
    a.png = &draw<homotopath::render::render_png>;
    a.svg = &draw<homotopath::render::render_svg>;
    a.drive_png = &draw_drive;
    return a;
  }();
  return &api;
}
