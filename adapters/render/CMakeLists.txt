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
