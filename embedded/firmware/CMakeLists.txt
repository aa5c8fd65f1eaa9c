# The firmware for QEMU's mps2-an386 (Cortex-M4F), a project of its own for the
# cross compiler:
#   cmake -S embedded/firmware -B build-embedded/firmware \
#     -DCMAKE_TOOLCHAIN_FILE=embedded/cmake/arm-none-eabi.cmake
#   cmake --build build-embedded/firmware
# builds fw-float.elf and fw-double.elf from the core library (homotopath_core, the
# source list in cmake/homotopath_sources.cmake that the host build uses too) and the
# application that the host build also compiles (embedded/app/).
cmake_minimum_required(VERSION 3.19)
project(homotopath_firmware LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(HOMOTOPATH_WERROR "Treat warnings as errors" OFF)
set(HOMOTOPATH_FW_STACK_SIZE 4096 CACHE STRING "Bytes of stack reserved in RAM")
set(HOMOTOPATH_FW_EXTRA_FLAGS "" CACHE STRING "Extra compile flags, e.g. -ffp-contract=off")
separate_arguments(extra_flags UNIX_COMMAND "${HOMOTOPATH_FW_EXTRA_FLAGS}")
add_compile_options(${extra_flags})

get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(embedded ${root}/embedded)

add_library(fw_warnings INTERFACE)
target_compile_options(fw_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${HOMOTOPATH_WERROR}>:-Werror>)

# The numerical core, unchanged: float and double are both instantiated in it;
# --gc-sections drops the one a firmware does not use.
include(${root}/cmake/homotopath_sources.cmake)
homotopath_add_core_library(homotopath_core)
target_link_libraries(homotopath_core PRIVATE fw_warnings)

include(${embedded}/cmake/map_header.cmake)
homotopath_fw_map_header(${CMAKE_CURRENT_BINARY_DIR}/generated fw_map_header)

foreach(scalar float double)
  set(fw fw-${scalar})
  add_executable(${fw}
    ${embedded}/app/plan_app.cpp
    ${embedded}/app/decimal_format.cpp
    ${embedded}/target/startup.cpp)
  add_dependencies(${fw} fw_map_header)
  set_target_properties(${fw} PROPERTIES SUFFIX .elf)
  target_compile_definitions(${fw} PRIVATE HOMOTOPATH_FW_SCALAR=${scalar})
  target_include_directories(${fw} PRIVATE ${embedded}/app ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_compile_options(${fw} PRIVATE -fopenmp-simd)
  target_link_libraries(${fw} PRIVATE homotopath_core fw_warnings)
  target_link_options(${fw} PRIVATE
    -T${embedded}/target/mps2_an386.ld
    -Wl,--defsym=__stack_size=${HOMOTOPATH_FW_STACK_SIZE}
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${fw}.map
    --specs=nano.specs)
  set_property(TARGET ${fw} APPEND PROPERTY LINK_DEPENDS ${embedded}/target/mps2_an386.ld)
  # No heap: fail the build if malloc (or anything that would call _sbrk) got linked,
  # then print flash and RAM use.
  add_custom_command(TARGET ${fw} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:${fw}>
            -P ${embedded}/cmake/check_no_heap.cmake
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${fw}>
    VERBATIM)
endforeach()
