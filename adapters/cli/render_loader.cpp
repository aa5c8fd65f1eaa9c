#include "render_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace homotopath::cli {

namespace {

std::string module_path() {
  if (const char* file = std::getenv("HOMOTOPATH_RENDER_MODULE"); file && *file) return file;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("pictures: cannot find the executable's directory: " + ec.message());
  return (exe.parent_path() / HOMOTOPATH_RENDER_MODULE_FROM_BIN).lexically_normal().string();
}

const render::ModuleApi& load() {
  const std::string path = module_path();
  // RTLD_LOCAL: the module keeps its copy of the library to itself.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error("pictures need the render module " + path + ": " +
                             (why ? why : "cannot be loaded"));
  }
  using Entry = const render::ModuleApi* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, HOMOTOPATH_RENDER_MODULE_ENTRY));
  const render::ModuleApi* api = entry ? entry() : nullptr;
  if (!api || !api->matches_caller() || !api->png || !api->svg || !api->drive_png)
    throw std::runtime_error("pictures: the render module " + path +
                             " belongs to another build of homotopath");
  return *api;  // the module stays loaded until the process ends
}

}  // namespace

const render::ModuleApi& render_module() {
  static const render::ModuleApi& api = load();
  return api;
}

}  // namespace homotopath::cli
