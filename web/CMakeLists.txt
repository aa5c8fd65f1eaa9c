# The planner as a WebAssembly module for the page (web/site): the core and planner
# sources of cmake/homotopath_sources.cmake, the JSON map reader of adapters/io, and the
# JSON-in/JSON-out API of src/web_api.cpp. Configure with emscripten's toolchain:
#   emcmake cmake -S web -B build-web/wasm -DCMAKE_BUILD_TYPE=Release
# (scripts/build-web.sh does this and assembles the page).
cmake_minimum_required(VERSION 3.16)
project(homotopath_web LANGUAGES CXX)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ builds with emscripten: emcmake cmake -S web -B build-web/wasm")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOMOTOPATH_WEB_SIMD "Compile with WebAssembly SIMD (-msimd128)" ON)
# How C++ exceptions are compiled: "wasm", WebAssembly's own exception handling
# (-fwasm-exceptions: no cost until something throws; Chromium 95+, Firefox 100+,
# Safari 15.2+, Node 17+); "js", emscripten's older JavaScript-based emulation
# (-fexceptions: runs anywhere, but every call that may unwind goes out through a
# JavaScript trampoline); "none", to measure what exceptions cost (a bad map then aborts).
set(HOMOTOPATH_WEB_EXCEPTIONS wasm CACHE STRING "C++ exceptions: wasm, js or none")
set_property(CACHE HOMOTOPATH_WEB_EXCEPTIONS PROPERTY STRINGS wasm js none)
if(HOMOTOPATH_WEB_EXCEPTIONS STREQUAL "wasm")
  set(_eh_flags -fwasm-exceptions)
elseif(HOMOTOPATH_WEB_EXCEPTIONS STREQUAL "js")
  set(_eh_flags -fexceptions)
elseif(HOMOTOPATH_WEB_EXCEPTIONS STREQUAL "none")
  set(_eh_flags "")
else()
  message(FATAL_ERROR "HOMOTOPATH_WEB_EXCEPTIONS: wasm, js or none, not '${HOMOTOPATH_WEB_EXCEPTIONS}'")
endif()
option(HOMOTOPATH_WERROR "Treat warnings as errors" OFF)

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/homotopath_sources.cmake)
get_filename_component(HOMOTOPATH_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

# nlohmann-json is header-only: Debian's headers (nlohmann-json3-dev) serve emscripten
# too. Only that folder is put on the include path, never the host's /usr/include.
find_path(HOMOTOPATH_NLOHMANN_DIR nlohmann/json.hpp PATHS /usr/include /usr/local/include
          NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT HOMOTOPATH_NLOHMANN_DIR)
  message(FATAL_ERROR "nlohmann/json.hpp not found (Debian: nlohmann-json3-dev)")
endif()
set(_nlohmann_include ${CMAKE_BINARY_DIR}/third_party)
file(MAKE_DIRECTORY ${_nlohmann_include})
file(CREATE_LINK ${HOMOTOPATH_NLOHMANN_DIR}/nlohmann ${_nlohmann_include}/nlohmann SYMBOLIC)

# -O3 and SIMD for the field's vectorised loops ('#pragma omp simd', -fopenmp-simd);
# exceptions so that InvalidInput and MapError reach hp_plan()'s catch and a bad map
# becomes a message instead of an abort. Emscripten's clang (14) vectorises the field's
# sums but not its min-reductions written as 'c < m ? c : m' (GCC, the native build,
# does): -Wno-pass-failed keeps that from failing the build, as in the fuzz build.
set(HOMOTOPATH_WEB_COMPILE_OPTIONS ${_eh_flags} -fopenmp-simd -Wall -Wextra -Wpedantic -Wshadow
    -Wno-pass-failed
    $<$<BOOL:${HOMOTOPATH_WERROR}>:-Werror> $<$<BOOL:${HOMOTOPATH_WEB_SIMD}>:-msimd128>)

add_executable(homotopath_web
  ${HOMOTOPATH_CORE_SOURCES} ${HOMOTOPATH_PLANNER_SOURCES}
  ${HOMOTOPATH_ROOT}/adapters/io/src/map_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/web_api.cpp)
set_target_properties(homotopath_web PROPERTIES OUTPUT_NAME homotopath SUFFIX ".js")
target_include_directories(homotopath_web PRIVATE
  ${HOMOTOPATH_ROOT}/include ${HOMOTOPATH_ROOT}/src ${HOMOTOPATH_ROOT}/adapters/io/include
  ${_nlohmann_include})
target_compile_options(homotopath_web PRIVATE ${HOMOTOPATH_WEB_COMPILE_OPTIONS})
# A module the page instantiates itself (createHomotopath({wasmBinary})): the loader's
# own fetch of the .wasm is never used, so it works the same from a page, a file:// URL
# or Node.
target_link_options(homotopath_web PRIVATE
  ${_eh_flags}
  -sMODULARIZE=1 -sEXPORT_NAME=createHomotopath
  -sENVIRONMENT=web,worker,node
  -sALLOW_MEMORY_GROWTH=1
  -sEXPORTED_FUNCTIONS=_hp_plan,_hp_build_info
  -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString)
