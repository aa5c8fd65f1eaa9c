# Installs homotopath with the OMPL adapter into a scratch prefix, builds and runs the
# consumer program against it, then checks how find_package(homotopath) reports the
# component ompl when it is missing: not installed, OMPL not found, another OMPL
# release, or no such component.
file(REMOVE_RECURSE ${BUILD_DIR})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
# probe(<name> <expect: ok|fail> <pattern the output must match> <cmake arguments>...)
function(probe name expect pattern)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/cmake_export_ompl/probe
                          -B ${BUILD_DIR}/probe-${name} -DCMAKE_CXX_COMPILER=${COMPILER} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps its messages: match across the line breaks.
  string(REGEX REPLACE "[ \t\r\n]+" " " all "${out}${err}")
  if((expect STREQUAL "ok" AND NOT rc EQUAL 0) OR (expect STREQUAL "fail" AND rc EQUAL 0))
    message(FATAL_ERROR "probe ${name}: expected ${expect}, exit code ${rc}:\n${all}")
  endif()
  if(NOT all MATCHES "${pattern}")
    message(FATAL_ERROR "probe ${name}: the output does not match '${pattern}':\n${all}")
  endif()
  message(STATUS "probe ${name}: ${expect} as expected")
endfunction()

set(prefix ${BUILD_DIR}/prefix)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR}/lib -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${COMPILER} -DHOMOTOPATH_BUILD_TESTS=OFF -DHOMOTOPATH_BUILD_BENCH=OFF
    -DHOMOTOPATH_BUILD_CLI=OFF -DHOMOTOPATH_BUILD_EXAMPLES=OFF
    -DHOMOTOPATH_BUILD_EMBEDDED_TESTS=OFF -DHOMOTOPATH_BUILD_ROS=OFF -DHOMOTOPATH_BUILD_PYTHON=OFF
    -DHOMOTOPATH_BUILD_DRIVE=OFF -DCMAKE_INSTALL_PREFIX=${prefix})
# The installed libraries only (not homotopath-bench).
run(${CMAKE_COMMAND} --build ${BUILD_DIR}/lib -j2 --target homotopath_core homotopath
    homotopath_maps homotopath_baselines homotopath_io homotopath_ompl)
run(${CMAKE_COMMAND} --install ${BUILD_DIR}/lib)
file(GLOB_RECURSE ompl_targets ${prefix}/*/homotopath-omplTargets.cmake)
foreach(installed include/homotopath/ompl/adapter.hpp include/homotopath/planner.hpp)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
if(NOT ompl_targets)
  message(FATAL_ERROR "not installed: homotopath-omplTargets.cmake")
endif()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/cmake_export_ompl -B ${BUILD_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${COMPILER})
run(${CMAKE_COMMAND} --build ${BUILD_DIR}/consumer)
run(${BUILD_DIR}/consumer/ompl_consumer)

# The component as asked for, and a core consumer that needs no OMPL (CMAKE_IGNORE_PATH
# hides the OMPL installed on this machine).
# OMPL_CONFIG_DIR: where the build found omplConfig.cmake.
set(hide_ompl ${OMPL_CONFIG_DIR})
probe(required ok "homotopath_ompl_FOUND=TRUE target=1" -DCMAKE_PREFIX_PATH=${prefix}
      -DPROBE_REQUIRED=ompl)
probe(core-without-ompl ok "target=0" -DCMAKE_PREFIX_PATH=${prefix}
      "-DCMAKE_IGNORE_PATH=${hide_ompl}")
# OMPL missing on the consumer's side.
probe(ompl-not-found fail "provided by \"ompl\"" -DCMAKE_PREFIX_PATH=${prefix}
      -DPROBE_REQUIRED=ompl "-DCMAKE_IGNORE_PATH=${hide_ompl}")
probe(ompl-not-found-optional ok "homotopath_ompl_FOUND=FALSE target=0"
      -DCMAKE_PREFIX_PATH=${prefix} -DPROBE_OPTIONAL=ompl "-DCMAKE_IGNORE_PATH=${hide_ompl}")
# Another OMPL minor release than the adapter was built against.
set(other_ompl ${BUILD_DIR}/ompl-1.99)
file(WRITE ${other_ompl}/omplConfig.cmake "set(OMPL_VERSION 1.99.0)\nset(OMPL_FOUND TRUE)\n")
file(WRITE ${other_ompl}/omplConfigVersion.cmake
     "set(PACKAGE_VERSION 1.99.0)\nset(PACKAGE_VERSION_COMPATIBLE TRUE)\n")
probe(other-ompl-release fail "built against OMPL [0-9.]+, found 1.99.0"
      -DCMAKE_PREFIX_PATH=${prefix} -DPROBE_REQUIRED=ompl "-DCMAKE_IGNORE_PATH=${hide_ompl}"
      -Dompl_DIR=${other_ompl})
# A component that does not exist.
probe(unknown fail "no such component" -DCMAKE_PREFIX_PATH=${prefix} -DPROBE_REQUIRED=nosuch)
# An install without the adapter (as when OMPL was not found at build time): the prefix
# without its ompl export.
set(bare ${BUILD_DIR}/prefix-without-ompl)
file(COPY ${prefix}/ DESTINATION ${bare})
file(GLOB_RECURSE bare_ompl ${bare}/*/homotopath-omplTargets*.cmake)
file(REMOVE ${bare_ompl})
probe(not-installed fail "ompl \\(homotopath was built without OMPL" -DCMAKE_PREFIX_PATH=${bare}
      -DPROBE_REQUIRED=ompl)
probe(not-installed-optional ok "homotopath_ompl_FOUND=FALSE target=0"
      -DCMAKE_PREFIX_PATH=${bare} -DPROBE_OPTIONAL=ompl)
