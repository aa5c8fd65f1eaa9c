find_package(benchmark REQUIRED)

# Google Benchmark suite: whole plans (worked example, shipped maps, random circles)
# and the per-iteration cost of the Newton corrector (paper Figs. 24a and 34).
option(HOMOTOPATH_BENCH_MAPS "Benchmark every maps/*.json (needs homotopath::io)" ON)

file(GLOB HOMOTOPATH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(FILTER HOMOTOPATH_BENCH_SOURCES EXCLUDE REGEX "/bench_(suites|scaling|cold)\\.cpp$")  # own mains, below
find_package(Threads REQUIRED)
add_executable(homotopath_bench ${HOMOTOPATH_BENCH_SOURCES})
target_link_libraries(homotopath_bench PRIVATE homotopath::homotopath homotopath::maps
                      benchmark::benchmark Threads::Threads homotopath_warnings)
if(HOMOTOPATH_BENCH_MAPS AND TARGET homotopath::io)
  target_link_libraries(homotopath_bench PRIVATE homotopath::io)
  target_compile_definitions(homotopath_bench PRIVATE HOMOTOPATH_BENCH_MAPS=1)
endif()
# Default map directory; the HOMOTOPATH_MAPS_DIR environment variable overrides it.
target_compile_definitions(homotopath_bench PRIVATE
  HOMOTOPATH_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")

# The per-suite table: solvability by the reference, plan(), exact check.
add_executable(homotopath_suite_bench bench_suites.cpp)
target_link_libraries(homotopath_suite_bench PRIVATE homotopath::homotopath homotopath::maps
                      homotopath::io homotopath_warnings)

# Plan time and peak memory against the number of obstacles (1e3 to 1e5), and the wall
# time against the time budget (docs/benchmarks.md, "Scaling and the time budget").
add_executable(homotopath_scaling_bench bench_scaling.cpp)
target_link_libraries(homotopath_scaling_bench PRIVATE homotopath::homotopath homotopath::maps
                      homotopath_warnings)

# The first plan in a fresh process against the warm plans after it (docs/benchmarks.md,
# "Cold start").
find_package(nlohmann_json 3 REQUIRED)
add_executable(homotopath_cold_bench bench_cold.cpp)
target_link_libraries(homotopath_cold_bench PRIVATE homotopath::homotopath homotopath::io
                      nlohmann_json::nlohmann_json homotopath_warnings)
target_compile_definitions(homotopath_cold_bench PRIVATE
  HOMOTOPATH_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
