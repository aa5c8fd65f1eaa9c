find_package(GTest REQUIRED)
include(GoogleTest)

# The independent path verifier (tests/independent/): written from the definitions,
# it uses the core's headers for the data types only and links nothing of the core,
# so that the tests' "no false success" assertions do not echo check_path().
add_library(homotopath_independent_check STATIC independent/independent_check.cpp)
target_include_directories(homotopath_independent_check
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/independent ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(homotopath_independent_check PRIVATE homotopath_warnings)

# One test binary per label, each linking the targets its tests exercise; ctest runs
# every GoogleTest test under its binary's label:
#   unit   the core, the planner, the file formats, the pictures, Bug2 (test_*.cpp not below)
#   suite  the seeded suites and the barriers of their unsolvable maps
#   cli    the homotopath tool, run as a program
#   ompl   the OMPL adapter
#   drive  the drive adapter (followers, simulators, the paper's robot scenarios) and the
#          tool's drive command
# The target homotopath_tests builds them all.
set(suite_sources test_suites.cpp test_barrier.cpp)
set(cli_sources test_cli.cpp)
set(ompl_sources test_ompl.cpp)
file(GLOB drive_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/test_drive*.cpp)
file(GLOB unit_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM unit_sources ${suite_sources} ${cli_sources} ${ompl_sources} ${drive_sources})
list(APPEND unit_sources independent/test_independent_check.cpp)

add_custom_target(homotopath_tests)
function(homotopath_add_tests label)
  set(binary homotopath_${label}_tests)
  add_executable(${binary} ${ARGN})
  target_link_libraries(${binary} PRIVATE homotopath_independent_check GTest::gtest
                        GTest::gtest_main homotopath_warnings)
  target_compile_definitions(${binary} PRIVATE HOMOTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${binary} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
  add_dependencies(homotopath_tests ${binary})
endfunction()

homotopath_add_tests(unit ${unit_sources})
find_package(PNG REQUIRED)
target_link_libraries(homotopath_unit_tests PRIVATE homotopath::homotopath homotopath::maps
                      homotopath::baselines homotopath::io PNG::PNG)
if(TARGET homotopath::render)
  target_link_libraries(homotopath_unit_tests PRIVATE homotopath::render)
  target_compile_definitions(homotopath_unit_tests PRIVATE HOMOTOPATH_HAVE_RENDER=1)
endif()
# Internal parts with tests of their own (tests/test_route_clearance.cpp).
target_include_directories(homotopath_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

homotopath_add_tests(suite ${suite_sources})
target_link_libraries(homotopath_suite_tests PRIVATE homotopath::homotopath homotopath::maps
                      homotopath::io)

if(TARGET homotopath_cli)
  homotopath_add_tests(cli ${cli_sources})
  target_link_libraries(homotopath_cli_tests PRIVATE homotopath::homotopath homotopath::io)
  target_compile_definitions(homotopath_cli_tests PRIVATE
    HOMOTOPATH_CLI="$<TARGET_FILE:homotopath_cli>")
  if(TARGET homotopath::render)
    target_compile_definitions(homotopath_cli_tests PRIVATE HOMOTOPATH_HAVE_RENDER=1)
  endif()
  add_dependencies(homotopath_cli_tests homotopath_cli)  # the tests run the real binary
endif()

# The OMPL adapter's tests when ompl/ built it (without OMPL, ompl/ records a skipped
# test under the label instead).
if(TARGET homotopath_ompl)
  homotopath_add_tests(ompl ${ompl_sources})
  target_link_libraries(homotopath_ompl_tests PRIVATE homotopath_ompl homotopath::baselines
                        homotopath::io)
  target_compile_definitions(homotopath_ompl_tests PRIVATE HOMOTOPATH_HAVE_OMPL=1)
endif()

# The drive adapter's tests when adapters/drive was built; the drive command's tests run
# the real binary when the tool has the command.
if(TARGET homotopath::drive)
  homotopath_add_tests(drive ${drive_sources})
  target_link_libraries(homotopath_drive_tests PRIVATE homotopath::drive homotopath::io)
  if(TARGET homotopath_cli)
    target_compile_definitions(homotopath_drive_tests PRIVATE
      HOMOTOPATH_CLI="$<TARGET_FILE:homotopath_cli>")
    add_dependencies(homotopath_drive_tests homotopath_cli)
    if(TARGET homotopath::render)
      target_compile_definitions(homotopath_drive_tests PRIVATE HOMOTOPATH_HAVE_RENDER=1)
    endif()
  endif()
endif()

# find_package(homotopath) from an installed tree, as a consumer would use it.
add_test(NAME cmake_export
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export
    -DCOMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run.cmake)
set_tests_properties(cmake_export PROPERTIES LABELS export TIMEOUT 600)
# find_package(homotopath COMPONENTS ompl) from an installed tree, and an OMPL user's
# program with its own validity checker (tests/cmake_export_ompl), when ompl/ can build
# the adapter.
find_package(ompl QUIET)
if(OMPL_FOUND)
  add_test(NAME cmake_export_ompl
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export_ompl
      -DCOMPILER=${CMAKE_CXX_COMPILER}
      -DOMPL_CONFIG_DIR=${ompl_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export_ompl/run.cmake)
  set_tests_properties(cmake_export_ompl PROPERTIES LABELS "ompl;export" TIMEOUT 900)
endif()
# The examples run as tests: each exits 0 only when its plans succeeded.
foreach(example example_plan_room example_replan_room)
  if(TARGET ${example})
    add_test(NAME ${example} COMMAND ${example})
    set_tests_properties(${example} PROPERTIES LABELS example)
  endif()
endforeach()
