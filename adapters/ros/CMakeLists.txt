# homotopath_nav: the planner service on an occupancy grid, without ROS (what a ROS node,
# a nav_core or a nav2 plugin wraps). Always built: it needs only homotopath.
add_library(homotopath_nav planning/src/grid_planning_service.cpp)
add_library(homotopath::nav ALIAS homotopath_nav)
target_include_directories(homotopath_nav PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/planning/include>)
target_link_libraries(homotopath_nav PUBLIC homotopath PRIVATE homotopath_warnings)
set_target_properties(homotopath_nav PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(HOMOTOPATH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(homotopath_nav_tests test/test_grid_planning_service.cpp)
  find_package(Threads REQUIRED)
  target_link_libraries(homotopath_nav_tests PRIVATE homotopath_nav homotopath::io GTest::gtest
                        GTest::gtest_main Threads::Threads homotopath_warnings)
  target_compile_definitions(homotopath_nav_tests PRIVATE
    HOMOTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(homotopath_nav_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "ros;unit")
endif()

# The ROS 1 nodes, where Debian's ROS 1 packages are installed: ros-core-dev,
# libroscpp-dev, libnav-msgs-dev, libgeometry-msgs-dev, libtf2-ros-dev (pkg-config).
if(NOT HOMOTOPATH_BUILD_ROS)
  return()
endif()
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(HOMOTOPATH_ROS QUIET IMPORTED_TARGET roscpp nav_msgs geometry_msgs tf2_ros)
endif()
if(NOT HOMOTOPATH_ROS_FOUND)
  message(STATUS "homotopath: ROS 1 (roscpp, nav_msgs, geometry_msgs, tf2_ros) not found, "
                 "the ROS nodes are skipped")
  if(HOMOTOPATH_BUILD_TESTS)
    # A record that the nodes' test did not run: ctest reports it as skipped.
    add_test(NAME ros_nodes_not_built
      COMMAND ${CMAKE_COMMAND} -E echo "HOMOTOPATH_ROS_SKIP: ROS 1 not found (ros-core-dev)")
    set_tests_properties(ros_nodes_not_built PROPERTIES LABELS ros
      SKIP_REGULAR_EXPRESSION HOMOTOPATH_ROS_SKIP)
  endif()
  return()
endif()
message(STATUS "homotopath: ROS 1 roscpp ${HOMOTOPATH_ROS_roscpp_VERSION} found, building the "
               "ROS nodes")

# The nodes go into the build tree's copy of the package (package.xml), so that with
# ROS_PACKAGE_PATH=<build>/adapters/ros roslaunch finds them by pkg="homotopath_ros".
set(HOMOTOPATH_ROS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR})
configure_file(package.xml ${HOMOTOPATH_ROS_PACKAGE_DIR}/package.xml COPYONLY)
# The launch file's default map, found as $(find homotopath_ros)/maps/office.yaml in the
# build tree and once installed.
foreach(file office.yaml office.pgm)
  configure_file(${PROJECT_SOURCE_DIR}/maps/grids/${file} ${HOMOTOPATH_ROS_PACKAGE_DIR}/maps/${file}
                 COPYONLY)
endforeach()

add_library(homotopath_ros_conversions STATIC nodes/ros_conversions.cpp)
target_include_directories(homotopath_ros_conversions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/nodes)
target_link_libraries(homotopath_ros_conversions PUBLIC homotopath PkgConfig::HOMOTOPATH_ROS
                      PRIVATE homotopath_warnings)

function(homotopath_ros_node target name)
  add_executable(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name}
                        RUNTIME_OUTPUT_DIRECTORY ${HOMOTOPATH_ROS_PACKAGE_DIR}/bin)
  target_link_libraries(${target} PRIVATE homotopath_ros_conversions homotopath_warnings)
endfunction()

homotopath_ros_node(homotopath_ros_planner homotopath_planner nodes/planner_node.cpp)
target_link_libraries(homotopath_ros_planner PRIVATE homotopath_nav)
homotopath_ros_node(homotopath_ros_map_publisher homotopath_map_publisher
                    nodes/map_publisher_node.cpp)
target_link_libraries(homotopath_ros_map_publisher PRIVATE homotopath::io)
add_custom_target(homotopath_ros_nodes)
add_dependencies(homotopath_ros_nodes homotopath_ros_planner homotopath_ros_map_publisher)
# The follower and the simulated Pioneer 3-DX wrap homotopath::drive (adapters/drive).
if(TARGET homotopath_drive)
  homotopath_ros_node(homotopath_ros_follower homotopath_follower nodes/follower_node.cpp)
  homotopath_ros_node(homotopath_ros_p3dx_sim homotopath_p3dx_sim nodes/p3dx_sim_node.cpp)
  foreach(target homotopath_ros_follower homotopath_ros_p3dx_sim)
    target_link_libraries(${target} PRIVATE homotopath_drive)
    add_dependencies(homotopath_ros_nodes ${target})
  endforeach()
else()
  message(STATUS "homotopath: homotopath::drive not built, no follower or simulator node")
endif()

# Installed as a ROS package without catkin: <prefix>/share/homotopath_ros holds
# package.xml, the launch file, the default map and the nodes (bin/), as the build tree's
# copy does; ROS_PACKAGE_PATH=<prefix>/share finds it.
set(HOMOTOPATH_ROS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/homotopath_ros)
install(FILES package.xml DESTINATION ${HOMOTOPATH_ROS_INSTALL_DIR})
install(FILES launch/homotopath_world.launch DESTINATION ${HOMOTOPATH_ROS_INSTALL_DIR}/launch)
install(FILES ${PROJECT_SOURCE_DIR}/maps/grids/office.yaml ${PROJECT_SOURCE_DIR}/maps/grids/office.pgm
        DESTINATION ${HOMOTOPATH_ROS_INSTALL_DIR}/maps)
get_property(homotopath_ros_node_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER homotopath_ros_node_targets INCLUDE REGEX "^homotopath_ros_(planner|map_publisher|follower|p3dx_sim)$")
install(TARGETS ${homotopath_ros_node_targets} RUNTIME DESTINATION ${HOMOTOPATH_ROS_INSTALL_DIR}/bin)

if(HOMOTOPATH_BUILD_TESTS)
  add_executable(homotopath_ros_conversion_tests test/test_ros_conversions.cpp)
  target_link_libraries(homotopath_ros_conversion_tests PRIVATE homotopath_ros_conversions
                        GTest::gtest GTest::gtest_main homotopath_warnings)
  gtest_discover_tests(homotopath_ros_conversion_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros)
endif()

# The nodes end to end (test/ros_world_test.py): roscore on a free port, the launch file's
# world, make_plan, bad input and (with the follower and the simulator) a driven goal.
# Needs a Python with rospy: Debian's /usr/bin/python3 (python3-rospy, python3-nav-msgs,
# python3-geometry-msgs), which another python3 on PATH may not be.
if(HOMOTOPATH_BUILD_TESTS AND TARGET homotopath_cli)
  set(HOMOTOPATH_ROS_PYTHON "" CACHE FILEPATH "A Python 3 that imports rospy (for the ros tests)")
  if(NOT HOMOTOPATH_ROS_PYTHON)
    foreach(candidate /usr/bin/python3 python3)
      execute_process(COMMAND ${candidate} -c "import rospy, nav_msgs.srv, geometry_msgs.msg"
                      RESULT_VARIABLE rospy_missing OUTPUT_QUIET ERROR_QUIET)
      if(rospy_missing EQUAL 0)
        set(HOMOTOPATH_ROS_PYTHON ${candidate} CACHE FILEPATH
            "A Python 3 that imports rospy (for the ros tests)" FORCE)
        break()
      endif()
    endforeach()
  endif()
  if(HOMOTOPATH_ROS_PYTHON)
    set(ros_world_robot "")
    if(TARGET homotopath_ros_follower AND TARGET homotopath_ros_p3dx_sim)
      set(ros_world_robot --robot)
    endif()
    set(ros_world_command ${HOMOTOPATH_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/ros_world_test.py
        --source-dir ${PROJECT_SOURCE_DIR} --package-dir ${HOMOTOPATH_ROS_PACKAGE_DIR}
        --cli $<TARGET_FILE:homotopath_cli>)
    # Smooth mode, the planner's robot pose from tf, 14 m out of the room.
    add_test(NAME ros_world COMMAND ${ros_world_command} ${ros_world_robot})
    set_tests_properties(ros_world PROPERTIES LABELS ros TIMEOUT 180)
    if(ros_world_robot)
      # Rotate-then-drive, the robot pose from odom, a short goal (the mode stops at every
      # vertex).
      add_test(NAME ros_world_rotate COMMAND ${ros_world_command} --robot --follower-mode rotate
               --pose-source odom --drive-goal -14.5 -15)
      set_tests_properties(ros_world_rotate PROPERTIES LABELS ros TIMEOUT 180)
    endif()
  else()
    add_test(NAME ros_world_not_run
      COMMAND ${CMAKE_COMMAND} -E echo "HOMOTOPATH_ROS_SKIP: no python3 imports rospy")
    set_tests_properties(ros_world_not_run PROPERTIES LABELS ros
      SKIP_REGULAR_EXPRESSION HOMOTOPATH_ROS_SKIP)
  endif()
endif()
