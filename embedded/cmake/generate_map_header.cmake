# Turns a circle map (the JSON map format) into a C++ header for the firmware:
#   cmake -DMAP_JSON=map.json -DOUTPUT=map.hpp -DSYMBOL=kName -DPLAN_NAME=name
#         -DCAPACITY=200 -P generate_map_header.cmake
# The firmware plans in the map's own coordinates, so the map must already be
# normalised: bounds exactly [0, 1] x [0, 1] (the planner's normalisation is then
# the identity) and robot radius 0 (no inflation). Anything else fails loudly,
# as does every key the firmware would not honour.
cmake_minimum_required(VERSION 3.19)  # string(JSON)

foreach(var MAP_JSON OUTPUT SYMBOL PLAN_NAME CAPACITY)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "generate_map_header: -D${var}=... is required")
  endif()
endforeach()
file(READ "${MAP_JSON}" json)

function(fail what)
  message(FATAL_ERROR "generate_map_header: ${MAP_JSON}: ${what}")
endfunction()

# get(<out> <TYPE> <path...>): the value at path, which must exist and have that type.
function(get out type)
  string(JSON actual ERROR_VARIABLE err TYPE "${json}" ${ARGN})
  if(err)
    fail("${err}")
  endif()
  if(NOT actual STREQUAL type)
    string(JOIN "." where ${ARGN})
    fail("${where} is ${actual}, expected ${type}")
  endif()
  string(JSON value GET "${json}" ${ARGN})
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(has out)
  string(JSON ignored ERROR_VARIABLE err TYPE "${json}" ${ARGN})
  if(err)
    set(${out} FALSE PARENT_SCOPE)
  else()
    set(${out} TRUE PARENT_SCOPE)
  endif()
endfunction()

# Every key of an object must be in the allowed list.
function(check_keys allowed)
  string(JSON n LENGTH "${json}" ${ARGN})
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON key MEMBER "${json}" ${ARGN} ${i})
      if(NOT key IN_LIST allowed)
        string(JOIN "." where ${ARGN} ${key})
        fail("'${where}' is not supported by the firmware")
      endif()
    endforeach()
  endif()
endfunction()

check_keys("name;start;goal;robot_radius;bounds;obstacles;planner")

set(radius 0)
has(present robot_radius)
if(present)
  get(radius NUMBER robot_radius)
endif()
if(NOT radius EQUAL 0)
  fail("robot_radius is ${radius}: the firmware does not inflate obstacles, it must be 0")
endif()

has(present bounds)
if(NOT present)
  fail("bounds are required: without them the planner normalises by the map's box")
endif()
set(box "")
foreach(corner min max)
  foreach(axis 0 1)
    get(v NUMBER bounds ${corner} ${axis})
    list(APPEND box "${v}")
  endforeach()
endforeach()
list(GET box 0 x_min)
list(GET box 1 y_min)
list(GET box 2 x_max)
list(GET box 3 y_max)
if(NOT (x_min EQUAL 0 AND y_min EQUAL 0 AND x_max EQUAL 1 AND y_max EQUAL 1))
  fail("bounds are [${x_min}, ${y_min}] - [${x_max}, ${y_max}]: the firmware needs the unit "
       "square, where normalisation is the identity")
endif()
get(start_x NUMBER start 0)
get(start_y NUMBER start 1)
get(goal_x NUMBER goal 0)
get(goal_y NUMBER goal 1)

# The planner keys and their defaults (PlannerParameters in include/homotopath/problem.hpp).
set(m1 1)
set(m2 4)
set(r0 0.01)
set(delta 2)
set(variable_radius true)
set(tolerance 1e-6)
set(max_newton 40)
set(rotation_deg 45)
set(reversal_angle_deg 60)
set(max_steps 100000)
has(present planner)
if(present)
  # eta and rectangle_model only concern rectangles; workspace_margin only maps without bounds.
  check_keys("mode;m1;m2;r0;delta;variable_radius;tolerance;max_newton;rotation_deg;\
reversal_angle_deg;max_steps;eta;rectangle_model;workspace_margin" planner)
  has(present planner mode)
  if(present)
    get(mode STRING planner mode)
    if(NOT mode STREQUAL "paper")
      fail("planner.mode '${mode}' is not supported by the firmware")
    endif()
  endif()
  foreach(key m1 m2 r0 delta tolerance max_newton rotation_deg reversal_angle_deg max_steps)
    has(present planner ${key})
    if(present)
      get(${key} NUMBER planner ${key})
    endif()
  endforeach()
  foreach(key max_newton max_steps)
    if(NOT ${key} MATCHES "^[0-9]+$")
      fail("planner.${key} must be a non-negative integer, not ${${key}}")
    endif()
  endforeach()
  has(present planner variable_radius)
  if(present)
    get(flag BOOLEAN planner variable_radius)
    if(flag)
      set(variable_radius true)
    else()
      set(variable_radius false)
    endif()
  endif()
endif()

get(count ARRAY obstacles)
string(JSON count LENGTH "${json}" obstacles)
if(count EQUAL 0)
  fail("no obstacles")
elseif(count GREATER CAPACITY)
  fail("${count} obstacles, more than the firmware's capacity of ${CAPACITY}")
endif()
set(rows "")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  check_keys("type;center;radius;repulsion" obstacles ${i})
  get(type STRING obstacles ${i} type)
  if(NOT type STREQUAL "circle")
    fail("obstacles.${i} is a ${type}: the firmware map holds circles only")
  endif()
  get(cx NUMBER obstacles ${i} center 0)
  get(cy NUMBER obstacles ${i} center 1)
  get(r NUMBER obstacles ${i} radius)
  if(NOT r GREATER 0)
    fail("obstacles.${i}.radius must be > 0")
  endif()
  set(p 1e-4)  # the circles' default repulsion (README, Map file)
  has(present obstacles ${i} repulsion)
  if(present)
    get(p NUMBER obstacles ${i} repulsion)
  endif()
  string(APPEND rows "    {${cx}, ${cy}, ${r}, ${p}},\n")
endforeach()

get_filename_component(root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
get_filename_component(map_path "${MAP_JSON}" ABSOLUTE)
file(RELATIVE_PATH source_name "${root}" "${map_path}")
set(header "// Generated from ${source_name} by embedded/cmake/generate_map_header.cmake.
// Do not edit. Circles (cx, cy, radius, repulsion) in normalised coordinates.
#pragma once

#include \"map_spec.hpp\"

namespace homotopath::fw {

inline constexpr CircleSpec ${SYMBOL}Circles[] = {
${rows}};

inline constexpr MapSpec ${SYMBOL} = {
    \"${PLAN_NAME}\", ${start_x}, ${start_y}, ${goal_x}, ${goal_y},
    ${x_min}, ${y_min}, ${x_max}, ${y_max}, ${m1}, ${m2}, ${r0}, ${delta}, ${variable_radius},
    ${tolerance}, ${max_newton}, ${rotation_deg}, ${reversal_angle_deg}, ${max_steps},
    ${SYMBOL}Circles, ${count}};

}  // namespace homotopath::fw
")
# Only touch the file when it changes, so that builds stay incremental.
file(CONFIGURE OUTPUT "${OUTPUT}" CONTENT "${header}" @ONLY)
