// Private to the renderers: cairo handles, and the map picture as an image in memory, for
// render_png() and for pictures that draw more around it (render_drive_png()).
#pragma once

#include <cairo.h>

#include <memory>

#include "homotopath/render/render.hpp"

namespace homotopath::render::detail {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

/// The picture render_png() writes, as an RGB24 image surface. Throws std::runtime_error
/// naming `path` (the file the picture is for) when cairo cannot create it.
SurfacePtr render_image(const Problem& problem, const PlanResult* result, const std::string& path,
                        const RenderOptions& options);

}  // namespace homotopath::render::detail
