find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary for every tests/test_*.cpp; each file owns its own fixtures.
file(GLOB HOMOTOPATH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT HOMOTOPATH_BUILD_CLI)
  list(FILTER HOMOTOPATH_TEST_SOURCES EXCLUDE REGEX "test_cli\\.cpp$")  # it runs the CLI
endif()
# The independent path verifier (tests/independent/): written from the definitions,
# it uses the core's headers for the data types only and links nothing of the core,
# so that the tests' "no false success" assertions do not echo check_path().
add_library(homotopath_independent_check STATIC independent/independent_check.cpp)
target_include_directories(homotopath_independent_check
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/independent ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(homotopath_independent_check PRIVATE homotopath_warnings)
list(APPEND HOMOTOPATH_TEST_SOURCES
     ${CMAKE_CURRENT_SOURCE_DIR}/independent/test_independent_check.cpp)

add_executable(homotopath_tests ${HOMOTOPATH_TEST_SOURCES})
target_link_libraries(homotopath_tests PRIVATE homotopath::homotopath homotopath::io
                      homotopath_independent_check
                      GTest::gtest GTest::gtest_main homotopath_warnings)
if(TARGET homotopath::render)
  target_link_libraries(homotopath_tests PRIVATE homotopath::render)
  target_compile_definitions(homotopath_tests PRIVATE HOMOTOPATH_HAVE_RENDER=1)
endif()
target_compile_definitions(homotopath_tests PRIVATE
  HOMOTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HOMOTOPATH_CLI="$<$<TARGET_EXISTS:homotopath_cli>:$<TARGET_FILE:homotopath_cli>>")
gtest_discover_tests(homotopath_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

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
if(TARGET homotopath_cli)
  add_dependencies(homotopath_tests homotopath_cli)  # the CLI tests run the real binary
endif()
# The OMPL adapter's tests (tests/test_ompl.cpp) when ompl/ built it. ompl/ is added
# after tests/, so the target is looked up at generate time.
target_link_libraries(homotopath_tests PRIVATE
  $<$<TARGET_EXISTS:homotopath_ompl>:homotopath_ompl>)
target_compile_definitions(homotopath_tests PRIVATE
  $<$<TARGET_EXISTS:homotopath_ompl>:HOMOTOPATH_HAVE_OMPL=1>)
# Internal parts with tests of their own (tests/test_route_clearance.cpp).
target_include_directories(homotopath_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The examples run as tests: each exits 0 only when its plans succeeded.
foreach(example example_plan_room example_replan_room)
  if(TARGET ${example})
    add_test(NAME ${example} COMMAND ${example})
    set_tests_properties(${example} PROPERTIES LABELS example)
  endif()
endforeach()
