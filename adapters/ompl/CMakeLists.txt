# homotopath_ompl: EHPPM and Bug2 as OMPL planners, the exact world as OMPL's validity
# checker and motion validator, and the homotopath-bench comparison tool. Built only
# when OMPL is found (Debian: libompl-dev).
find_package(ompl QUIET)
if(NOT OMPL_FOUND)
  message(STATUS "homotopath: OMPL not found, the OMPL adapter and homotopath-bench are skipped")
  if(HOMOTOPATH_BUILD_TESTS)
    # A record that the adapter's tests did not run: ctest reports it as skipped, and
    # CI (scripts/check-required-tests.py) fails on it.
    add_test(NAME ompl_adapter_not_built
      COMMAND ${CMAKE_COMMAND} -E echo "HOMOTOPATH_OMPL_SKIP: OMPL not found (libompl-dev)")
    set_tests_properties(ompl_adapter_not_built PROPERTIES LABELS ompl
      SKIP_REGULAR_EXPRESSION HOMOTOPATH_OMPL_SKIP)
  endif()
  return()
endif()
message(STATUS "homotopath: OMPL ${OMPL_VERSION} found, building homotopath_ompl")

# OMPL_LIBRARIES also names Boost's development symlinks and ODE, which a minimal install
# may lack; libompl.so carries its own dependencies, so link the libraries that exist.
set(HOMOTOPATH_OMPL_LIBRARIES "")
foreach(lib IN LISTS OMPL_LIBRARIES)
  if(EXISTS "${lib}")
    list(APPEND HOMOTOPATH_OMPL_LIBRARIES "${lib}")
  endif()
endforeach()

# OMPL as a usage requirement. OMPL 1.5 gives variables, not targets, and their absolute
# paths are this machine's: they stay out of the export, and homotopathConfig.cmake adds
# the OMPL that the consumer finds to the installed homotopath::ompl.
add_library(homotopath_ompl_dependency INTERFACE)
if(TARGET ompl::ompl)
  target_link_libraries(homotopath_ompl_dependency INTERFACE ompl::ompl)
else()
  # SYSTEM: OMPL, Boost and Eigen headers are not ours to keep warning-free.
  target_include_directories(homotopath_ompl_dependency SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(homotopath_ompl_dependency INTERFACE ${HOMOTOPATH_OMPL_LIBRARIES})
endif()

# Bug2Planner wraps homotopath::baselines' bug2().
add_library(homotopath_ompl src/adapter.cpp)
add_library(homotopath::ompl ALIAS homotopath_ompl)
target_include_directories(homotopath_ompl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(homotopath_ompl
  PUBLIC homotopath homotopath_baselines $<BUILD_INTERFACE:homotopath_ompl_dependency>
  PRIVATE $<BUILD_INTERFACE:homotopath_warnings>)
set_target_properties(homotopath_ompl PROPERTIES EXPORT_NAME ompl POSITION_INDEPENDENT_CODE ON)

# Installed as the component "ompl" of find_package(homotopath): its own export set, so
# that the core's consumers need no OMPL (top-level CMakeLists.txt installs the export).
install(DIRECTORY include/homotopath DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS homotopath_ompl EXPORT homotopathOmplTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(HOMOTOPATH_OMPL_EXPORTED 1 PARENT_SCOPE)
set(HOMOTOPATH_OMPL_BUILT_VERSION ${OMPL_VERSION} PARENT_SCOPE)

# The comparison tool needs the map files (homotopath::io) and cairo for the box plots.
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(HOMOTOPATH_OMPL_CAIRO IMPORTED_TARGET cairo)
endif()
if(NOT TARGET homotopath::io OR NOT HOMOTOPATH_OMPL_CAIRO_FOUND)
  message(STATUS "homotopath: homotopath-bench needs homotopath::io and cairo; skipped")
  return()
endif()
add_executable(homotopath_ompl_bench bench/homotopath_bench.cpp bench/box_plot.cpp)
set_target_properties(homotopath_ompl_bench PROPERTIES OUTPUT_NAME homotopath-bench)
target_link_libraries(homotopath_ompl_bench PRIVATE homotopath_ompl homotopath::maps
                      homotopath::io PkgConfig::HOMOTOPATH_OMPL_CAIRO homotopath_warnings)
target_include_directories(homotopath_ompl_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(homotopath_ompl_bench PRIVATE
  HOMOTOPATH_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")

# homotopath-grid-bench: homotopath, an 8-connected A* (bench/grid_astar.hpp) and
# RRTConnect + simplify side by side on the occupancy grids of maps/grids/.
find_package(nlohmann_json 3 REQUIRED)
add_executable(homotopath_grid_bench bench/grid_bench.cpp)
set_target_properties(homotopath_grid_bench PROPERTIES OUTPUT_NAME homotopath-grid-bench)
target_link_libraries(homotopath_grid_bench PRIVATE homotopath_ompl homotopath::io
                      nlohmann_json::nlohmann_json homotopath_warnings)
target_include_directories(homotopath_grid_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(homotopath_grid_bench PRIVATE
  HOMOTOPATH_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")

if(HOMOTOPATH_BUILD_TESTS)
  # The short comparison: every planner on two maps, 3 runs, 1 s; fails when any path
  # of any planner fails the exact check (check_path).
  add_test(NAME ompl_comparison_short
    COMMAND homotopath_ompl_bench --runs 3 --time-limit 1
            --maps ${PROJECT_SOURCE_DIR}/maps/paper-indoor-1.json,${PROJECT_SOURCE_DIR}/maps/random-circles-200.json
            --output ${CMAKE_CURRENT_BINARY_DIR}/comparison-short --check)
  set_tests_properties(ompl_comparison_short PROPERTIES LABELS "ompl;comparison" TIMEOUT 600)
  # The grid comparison, one counted run: fails when a path of homotopath or A* fails the
  # exact check against the cells.
  add_test(NAME grid_comparison_short
    COMMAND homotopath_grid_bench --runs 1 --time-limit 1 --check)
  set_tests_properties(grid_comparison_short PROPERTIES LABELS "ompl;comparison" TIMEOUT 600)
endif()
