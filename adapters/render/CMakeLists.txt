# Pictures need cairo; without it (or with HOMOTOPATH_WITH_CAIRO=OFF) the CLI builds
# without --png/--svg.
option(HOMOTOPATH_WITH_CAIRO "Build pictures with cairo when it is found" ON)
if(NOT HOMOTOPATH_WITH_CAIRO)
  message(STATUS "homotopath: HOMOTOPATH_WITH_CAIRO=OFF, pictures disabled")
  return()
endif()
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
endif()
if(NOT CAIRO_FOUND)
  message(STATUS "homotopath: cairo not found, pictures disabled")
  return()
endif()
add_library(homotopath_render src/render.cpp src/drive_render.cpp)
add_library(homotopath::render ALIAS homotopath_render)
target_include_directories(homotopath_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(homotopath_render PUBLIC homotopath PRIVATE PkgConfig::CAIRO
                      homotopath_warnings)
set_target_properties(homotopath_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The same as a module the CLI loads only when it draws (render_module.hpp). It sits in
# <libdir>/homotopath/, and HOMOTOPATH_RENDER_MODULE_FROM_BIN is its path relative to
# the directory of the executable, in the build tree as once installed.
file(RELATIVE_PATH _bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(HOMOTOPATH_RENDER_MODULE_FROM_BIN "${_bin_to_lib}/homotopath/libhomotopath-render.so"
    CACHE INTERNAL "")
add_library(homotopath_render_module MODULE src/render_module.cpp)
target_link_libraries(homotopath_render_module PRIVATE homotopath_render homotopath_warnings)
set_target_properties(homotopath_render_module PROPERTIES
  OUTPUT_NAME homotopath-render PREFIX lib
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${_bin_to_lib}/homotopath)
# Only the entry point is exported; the module's copies of the library, and of the C++
# runtime (the CLI links its own statically: adapters/cli/CMakeLists.txt), stay its own.
target_link_options(homotopath_render_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
if(NOT HOMOTOPATH_SANITIZE)
  target_link_options(homotopath_render_module PRIVATE -static-libstdc++ -static-libgcc)
endif()
install(TARGETS homotopath_render_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/homotopath)
