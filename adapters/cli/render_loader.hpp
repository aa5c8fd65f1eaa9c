// The CLI's pictures, from the render module loaded on first use (render_module.hpp):
// commands that draw nothing never load cairo.
#pragma once

#include "homotopath/render/render_module.hpp"

namespace homotopath::cli {

/// The render module's entry points. The module is the file named by the environment
/// variable HOMOTOPATH_RENDER_MODULE, else HOMOTOPATH_RENDER_MODULE_FROM_BIN beside the
/// executable. Throws std::runtime_error naming the file and why when it cannot be
/// loaded or was built against other types.
const render::ModuleApi& render_module();

}  // namespace homotopath::cli
