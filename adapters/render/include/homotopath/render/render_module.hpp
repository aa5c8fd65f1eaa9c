// The pictures as a module that a program loads (dlopen) only when it draws: cairo and
// the two dozen libraries under it (pixman, fontconfig, freetype, X11, xcb ...) then cost
// nothing to the commands that draw nothing. The CLI loads it this way; a program that
// links homotopath::render directly needs none of this.
#pragma once

#include <cstddef>

#include "homotopath/render/drive_render.hpp"
#include "homotopath/render/render.hpp"

namespace homotopath::render {

/// Raised when the layout of ModuleApi or of the types it passes changes.
inline constexpr int kModuleVersion = 2;

/// render_png() or render_svg() behind a C boundary: no exception leaves the module (it
/// carries its own C++ runtime, as the CLI does). Returns true when the picture was
/// written; otherwise false, with the error's message in `error` (truncated to fit,
/// always terminated).
using DrawFunction = bool (*)(const Problem& problem, const PlanResult* result, const char* path,
                              const RenderOptions& options, char* error,
                              std::size_t error_size) noexcept;

/// render_drive_png() behind the same C boundary.
using DriveDrawFunction = bool (*)(const Problem& problem, const DrivePlot& plot, const char* path,
                                   const RenderOptions& options, char* error,
                                   std::size_t error_size) noexcept;

/// The module's entry points, and the sizes of the types they take as the module was
/// built with them: a loader refuses a module whose figures differ from its own (a
/// module of another build).
struct ModuleApi {
  int version = kModuleVersion;
  std::size_t problem_size = sizeof(Problem);
  std::size_t result_size = sizeof(PlanResult);
  std::size_t options_size = sizeof(RenderOptions);
  std::size_t drive_plot_size = sizeof(DrivePlot);
  DrawFunction png = nullptr;
  DrawFunction svg = nullptr;
  DriveDrawFunction drive_png = nullptr;

  /// The module was built against the same types as the caller.
  bool matches_caller() const {
    return version == kModuleVersion && problem_size == sizeof(Problem) &&
           result_size == sizeof(PlanResult) && options_size == sizeof(RenderOptions) &&
           drive_plot_size == sizeof(DrivePlot);
  }
};

}  // namespace homotopath::render

/// The symbol a loader looks up with dlsym().
#define HOMOTOPATH_RENDER_MODULE_ENTRY "homotopath_render_module_api"

extern "C" const homotopath::render::ModuleApi* homotopath_render_module_api();
