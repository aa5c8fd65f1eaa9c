<!-- homotopath's world: the map, the planner, and a simulated Pioneer 3-DX that follows
     each plan. Launch by file path; the nodes are found by pkg="homotopath_ros" when
     ROS_PACKAGE_PATH includes <build>/adapters/ros (docs/ros.md):
       ROS_PACKAGE_PATH=$PWD/build/adapters/ros:$ROS_PACKAGE_PATH \
         roslaunch adapters/ros/launch/homotopath_world.launch
     then send a goal with RViz's 2D Nav Goal (move_base_simple/goal). -->
<launch>
  <arg name="map" default="$(find homotopath_ros)/maps/office.yaml"/>
  <arg name="robot_radius" default="0.25"/>
  <arg name="planner_mode" default="auto"/>
  <arg name="time_limit" default="1.0"/>
  <arg name="unknown_is_free" default="false"/>
  <arg name="min_obstacle_cells" default="0"/>
  <arg name="pose_source" default="tf"/>
  <!-- the simulated robot, its follower and where it starts (map frame) -->
  <arg name="robot" default="true"/>
  <arg name="follower_mode" default="smooth"/>
  <arg name="x" default="-15.975"/>
  <arg name="y" default="-17.475"/>
  <arg name="theta" default="1.5708"/>
  <arg name="wheel_noise" default="0.0"/>

  <node pkg="homotopath_ros" type="homotopath_map_publisher" name="homotopath_map_publisher"
        required="true">
    <param name="map_file" value="$(arg map)"/>
    <param name="frame_id" value="map"/>
  </node>

  <node pkg="homotopath_ros" type="homotopath_planner" name="homotopath_planner" output="screen">
    <param name="robot_radius" value="$(arg robot_radius)"/>
    <param name="mode" value="$(arg planner_mode)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="unknown_is_free" value="$(arg unknown_is_free)"/>
    <param name="min_obstacle_cells" value="$(arg min_obstacle_cells)"/>
    <param name="pose_source" value="$(arg pose_source)"/>
    <param name="global_frame" value="map"/>
    <param name="robot_frame" value="base_link"/>
  </node>

  <group if="$(arg robot)">
    <node pkg="homotopath_ros" type="homotopath_follower" name="homotopath_follower"
          output="screen">
      <remap from="plan" to="homotopath_planner/plan"/>
      <param name="mode" value="$(arg follower_mode)"/>
      <param name="robot" value="p3dx"/>
      <param name="robot_radius" value="$(arg robot_radius)"/>
      <param name="unknown_is_free" value="$(arg unknown_is_free)"/>
      <param name="min_obstacle_cells" value="$(arg min_obstacle_cells)"/>
    </node>
    <node pkg="homotopath_ros" type="homotopath_p3dx_sim" name="homotopath_p3dx_sim"
          output="screen">
      <param name="robot" value="p3dx"/>
      <param name="x" value="$(arg x)"/>
      <param name="y" value="$(arg y)"/>
      <param name="theta" value="$(arg theta)"/>
      <param name="wheel_noise" value="$(arg wheel_noise)"/>
      <param name="map_frame" value="map"/>
    </node>
  </group>
</launch>
