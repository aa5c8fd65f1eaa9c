// homotopath_map_publisher: reads a map_server YAML grid (homotopath::io::read_grid_file)
// and publishes it on `map` (nav_msgs/OccupancyGrid, latched) and by the `static_map`
// service (nav_msgs/GetMap), as map_server does (map_server is not packaged in Debian).
#include <nav_msgs/GetMap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <exception>
#include <string>

#include "homotopath/io/grid_file.hpp"
#include "ros_conversions.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "homotopath_map_publisher");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  std::string map_file, frame_id = "map";
  private_node.param("map_file", map_file, map_file);
  private_node.param("frame_id", frame_id, frame_id);
  if (map_file.empty() && argc > 1) map_file = argv[1];  // rosrun ... MAP.yaml
  if (map_file.empty()) {
    ROS_FATAL("homotopath_map_publisher: no map: set ~map_file or give MAP.yaml as argument");
    return 2;
  }
  nav_msgs::GetMap::Response map;
  try {
    const homotopath::io::GridFile file = homotopath::io::read_grid_file(map_file);
    map.map = homotopath::ros_nodes::message_from_grid(file.grid, frame_id, ros::Time::now());
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("homotopath_map_publisher: " << e.what());
    return 2;
  }
  ros::Publisher publisher = node.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
  publisher.publish(map.map);
  ROS_INFO_STREAM("homotopath_map_publisher: "
                  << map_file << ": " << map.map.info.width << " x " << map.map.info.height
                  << " cells of " << map.map.info.resolution << " m in frame " << frame_id);
  const boost::function<bool(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response&)> serve =
      [&map](nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& response) {
        response = map;
        return true;
      };
  ros::ServiceServer server = node.advertiseService("static_map", serve);
  ros::spin();
  return 0;
}
