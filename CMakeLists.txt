cmake_minimum_required(VERSION 3.16)
project(homotopath VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOMOTOPATH_BUILD_CLI "Build the homotopath command-line tool" ON)
option(HOMOTOPATH_BUILD_TESTS "Build the test suite" ON)
option(HOMOTOPATH_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(HOMOTOPATH_BUILD_EXAMPLES "Build the examples" ON)
option(HOMOTOPATH_BUILD_DRIVE "Build homotopath::drive (path followers, robot simulation)" ON)
option(HOMOTOPATH_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(HOMOTOPATH_BUILD_EMBEDDED_TESTS "Cross-build the firmware and test it under QEMU" ON)
option(HOMOTOPATH_WERROR "Treat warnings as errors" OFF)
option(HOMOTOPATH_BUILD_ROS "Build the ROS 1 nodes (adapters/ros) where ROS 1 is found" ON)
set(HOMOTOPATH_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

add_library(homotopath_warnings INTERFACE)
target_compile_options(homotopath_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${HOMOTOPATH_WERROR}>:-Werror>)
if(HOMOTOPATH_BUILD_FUZZ)
  # Coverage instrumentation for every library the fuzz targets reach.
  # Instrumentation defeats the vectoriser; clang would warn about every simd loop.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -Wno-pass-failed)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HOMOTOPATH_SANITIZE)
  add_compile_options(-fsanitize=${HOMOTOPATH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HOMOTOPATH_SANITIZE})
endif()

# The source lists, shared with the firmware (embedded/firmware/CMakeLists.txt).
include(cmake/homotopath_sources.cmake)

# The numerical core: obstacle field, homotopy, tracker. The firmware builds the same
# library from the same list.
homotopath_add_core_library(homotopath_core)
add_library(homotopath::core ALIAS homotopath_core)
target_include_directories(homotopath_core PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(homotopath_core PRIVATE $<BUILD_INTERFACE:homotopath_warnings>)
set_target_properties(homotopath_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

# The host planner on the core: no I/O, no third-party dependency.
add_library(homotopath ${HOMOTOPATH_PLANNER_SOURCES})
add_library(homotopath::homotopath ALIAS homotopath)
target_include_directories(homotopath PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(homotopath PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(homotopath PRIVATE -fopenmp-simd)
target_link_libraries(homotopath PUBLIC homotopath_core
                      PRIVATE $<BUILD_INTERFACE:homotopath_warnings>)
set_target_properties(homotopath PROPERTIES EXPORT_NAME homotopath POSITION_INDEPENDENT_CODE ON)

# The seeded map generators and suites (tests, benchmarks, the CLI's generate, the OMPL
# comparison) and Bug2 (the OMPL adapter's Bug2Planner, the comparisons): not part of
# planning, so not in homotopath.
add_library(homotopath_maps ${HOMOTOPATH_MAPS_SOURCES})
add_library(homotopath::maps ALIAS homotopath_maps)
add_library(homotopath_baselines ${HOMOTOPATH_BASELINES_SOURCES})
add_library(homotopath::baselines ALIAS homotopath_baselines)
foreach(lib maps baselines)
  target_include_directories(homotopath_${lib} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(homotopath_${lib} PRIVATE -fopenmp-simd)
  target_link_libraries(homotopath_${lib} PUBLIC homotopath
                        PRIVATE $<BUILD_INTERFACE:homotopath_warnings>)
  set_target_properties(homotopath_${lib} PROPERTIES EXPORT_NAME ${lib}
                        POSITION_INDEPENDENT_CODE ON)
endforeach()

set(HOMOTOPATH_EXPORT_TARGETS homotopath_core homotopath homotopath_maps homotopath_baselines)

add_subdirectory(adapters/io)
if(HOMOTOPATH_BUILD_DRIVE)
  add_subdirectory(adapters/drive)
endif()
if(HOMOTOPATH_BUILD_CLI)
  add_subdirectory(adapters/render)
  add_subdirectory(adapters/cli)
endif()
if(HOMOTOPATH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HOMOTOPATH_BUILD_TESTS)
  enable_testing()
endif()
# The OMPL adapter and homotopath-bench, when Debian's libompl-dev is present.
add_subdirectory(adapters/ompl)
# The grid planner service, and the ROS 1 nodes when Debian's ROS 1 packages are present.
add_subdirectory(adapters/ros)
if(HOMOTOPATH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(python)  # the Python module: HOMOTOPATH_BUILD_PYTHON, ON with pybind11 and numpy
if(HOMOTOPATH_BUILD_EMBEDDED_TESTS)
  add_subdirectory(embedded)
endif()
if(HOMOTOPATH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HOMOTOPATH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation and find_package(homotopath).
include(CMakePackageConfigHelpers)
install(DIRECTORY include/homotopath DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${HOMOTOPATH_EXPORT_TARGETS} EXPORT homotopathTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT homotopathTargets NAMESPACE homotopath::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homotopath)
# The OMPL adapter, the component "ompl" (adapters/ompl/CMakeLists.txt), when OMPL was found.
if(HOMOTOPATH_OMPL_EXPORTED)
  install(EXPORT homotopathOmplTargets NAMESPACE homotopath:: FILE homotopath-omplTargets.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homotopath)
else()
  set(HOMOTOPATH_OMPL_EXPORTED 0)
endif()
configure_package_config_file(cmake/homotopathConfig.cmake.in
  ${PROJECT_BINARY_DIR}/homotopathConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homotopath)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/homotopathConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/homotopathConfig.cmake
  ${PROJECT_BINARY_DIR}/homotopathConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homotopath)
