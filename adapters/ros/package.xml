<?xml version="1.0"?>
<package format="2">
  <name>homotopath_ros</name>
  <version>0.1.0</version>
  <description>
    homotopath's planner as a ROS 1 service (homotopath_planner), a path follower and a
    kinematic Pioneer 3-DX simulator, and a map_server YAML publisher. Built by homotopath's
    CMake (not catkin); see docs/ros.md.
  </description>
  <maintainer email="homotopath@example.invalid">homotopath</maintainer>
  <license>unspecified</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <exec_depend>rospy</exec_depend>
</package>
