find_package(CLI11 REQUIRED)
add_executable(homotopath_cli main.cpp)
set_target_properties(homotopath_cli PROPERTIES OUTPUT_NAME homotopath)
# homotopath::maps: `homotopath generate` writes the generators' maps.
target_link_libraries(homotopath_cli PRIVATE homotopath::homotopath homotopath::maps homotopath::io
                      CLI11::CLI11 homotopath_warnings)
target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_VERSION="${PROJECT_VERSION}")
# Pictures come from the render module, loaded when a command draws (render_loader.hpp):
# the CLI links neither cairo nor homotopath::render, only their header.
if(TARGET homotopath_render_module)
  target_sources(homotopath_cli PRIVATE render_loader.cpp)
  add_dependencies(homotopath_cli homotopath_render_module)
  target_include_directories(homotopath_cli PRIVATE ${PROJECT_SOURCE_DIR}/adapters/render/include)
  target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_HAVE_RENDER=1
    HOMOTOPATH_RENDER_MODULE_FROM_BIN="${HOMOTOPATH_RENDER_MODULE_FROM_BIN}")
  target_link_libraries(homotopath_cli PRIVATE ${CMAKE_DL_LIBS})
endif()
# Process start: the shared C++ runtime and yaml-cpp cost a `homotopath --version` most of
# its time above an empty program's (symbol lookups at load: docs/benchmarks.md, "Process
# start"). The CLI links them, libpng and zlib statically where Debian ships the archives;
# placed before the shared ones on the link line, --as-needed then drops those.
# Sanitizer builds keep the shared runtime, and so does a CLI linked with MRPT (below),
# whose libraries bring the shared one: two C++ runtimes must not meet in one process.
option(HOMOTOPATH_CLI_STATIC_RUNTIME "Link the CLI's C++ runtime, yaml-cpp, libpng and zlib statically" ON)
option(HOMOTOPATH_CLI_DRIVE_MRPT "homotopath drive links MRPT's simulator when it is built" OFF)
if(HOMOTOPATH_CLI_STATIC_RUNTIME AND NOT HOMOTOPATH_SANITIZE AND NOT HOMOTOPATH_CLI_DRIVE_MRPT)
  set(_static_archives)
  foreach(_lib yaml-cpp png16 z)
    find_library(HOMOTOPATH_STATIC_${_lib} NAMES lib${_lib}.a)
    if(HOMOTOPATH_STATIC_${_lib})
      list(APPEND _static_archives ${HOMOTOPATH_STATIC_${_lib}})
    endif()
  endforeach()
  target_link_libraries(homotopath_cli PRIVATE ${_static_archives})
  target_link_options(homotopath_cli PRIVATE -static-libstdc++ -static-libgcc -Wl,--as-needed)
endif()

# `homotopath drive` when the drive adapter is built (adapters/drive), with the kinematic
# simulator: MRPT's fifteen shared libraries (and their shared C++ runtime) would load at
# every command's start. HOMOTOPATH_CLI_DRIVE_MRPT=ON links MRPT's simulator too (then the
# default of `drive --simulator`).
if(TARGET homotopath::drive)
  target_sources(homotopath_cli PRIVATE drive_command.cpp)
  if(HOMOTOPATH_CLI_DRIVE_MRPT)
    target_link_libraries(homotopath_cli PRIVATE homotopath::drive)
  else()
    target_link_libraries(homotopath_cli PRIVATE homotopath::drive_kinematic)
  endif()
  target_compile_definitions(homotopath_cli PRIVATE HOMOTOPATH_HAVE_DRIVE=1)
endif()
install(TARGETS homotopath_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
