# The source lists of homotopath's libraries, written once and included by the host build
# (CMakeLists.txt) and by the firmware (embedded/firmware/CMakeLists.txt), which compile
# the same numerical core. Paths are absolute, so that either project can use them.
get_filename_component(_homotopath_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

# homotopath_core: the obstacle field W (eqs. 4-6), the Newton homotopy H (eqs. 9-13) and
# the spherical tracker. No I/O, no heap of its own, no exceptions: it builds for a
# Cortex-M4F as it is.
set(HOMOTOPATH_CORE_SOURCES
  ${_homotopath_root}/src/core/obstacle_field.cpp
  ${_homotopath_root}/src/core/homotopy_system.cpp
  ${_homotopath_root}/src/core/sphere_tracker.cpp)

# homotopath: the host planner on top of the core (normalisation, obstacle models, auto
# mode, the exact check, occupancy grids).
set(HOMOTOPATH_PLANNER_SOURCES
  ${_homotopath_root}/src/planner/validation.cpp
  ${_homotopath_root}/src/geometry/distance.cpp
  ${_homotopath_root}/src/geometry/path_check.cpp
  ${_homotopath_root}/src/planner/planner.cpp
  ${_homotopath_root}/src/planner/obstacle_models.cpp
  ${_homotopath_root}/src/planner/names.cpp
  ${_homotopath_root}/src/planner/paper_mode.cpp
  ${_homotopath_root}/src/geometry/shortest_path.cpp
  ${_homotopath_root}/src/geometry/tangent_graph.cpp
  ${_homotopath_root}/src/geometry/tangent_graph_search.cpp
  ${_homotopath_root}/src/geometry/shadow_pruning.cpp
  ${_homotopath_root}/src/planner/auto_mode/auto_planner.cpp
  ${_homotopath_root}/src/planner/auto_mode/route_tracing.cpp
  ${_homotopath_root}/src/planner/auto_mode/leg.cpp
  ${_homotopath_root}/src/planner/auto_mode/polyline.cpp
  ${_homotopath_root}/src/planner/auto_mode/repulsions.cpp
  ${_homotopath_root}/src/planner/auto_mode/leg_tracking.cpp
  ${_homotopath_root}/src/planner/auto_mode/blends.cpp
  ${_homotopath_root}/src/planner/auto_mode/model_protrusion.cpp
  ${_homotopath_root}/src/planner/auto_mode/route_clearance.cpp
  ${_homotopath_root}/src/geometry/path_check_near.cpp
  ${_homotopath_root}/src/scratch/scratch_memory.cpp
  ${_homotopath_root}/src/geometry/map_frame.cpp
  ${_homotopath_root}/src/geometry/barrier.cpp
  ${_homotopath_root}/src/grid/occupancy_grid.cpp
  ${_homotopath_root}/src/grid/grid_path_check.cpp)

# homotopath_maps: the seeded map generators and the test suites built from them.
set(HOMOTOPATH_MAPS_SOURCES
  ${_homotopath_root}/src/maps/generators.cpp
  ${_homotopath_root}/src/maps/suites.cpp)

# homotopath_baselines: Bug2, the reference planner of the comparisons.
set(HOMOTOPATH_BASELINES_SOURCES
  ${_homotopath_root}/src/baselines/bug2.cpp)

# Adds the core as the static library NAME: its sources, its public headers and the
# flags it is compiled with, the same in both projects. -fopenmp-simd only honours
# '#pragma omp simd' (vectorised reductions); it needs no OpenMP runtime.
function(homotopath_add_core_library name)
  add_library(${name} STATIC ${HOMOTOPATH_CORE_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${_homotopath_root}/include>
                             PRIVATE ${_homotopath_root}/src)
  target_compile_options(${name} PRIVATE -fopenmp-simd)
endfunction()
