#include "ros_conversions.hpp"

#include <cmath>
#include <limits>

namespace homotopath::ros_nodes {

double yaw_of(const geometry_msgs::Quaternion& q, const std::string& field) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
    throw InvalidInput(field, "has a component that is not a finite number");
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (norm == 0) return 0;
  // A rotation about z is (0, 0, sin(yaw/2), cos(yaw/2)): x and y tilt the plane.
  if (std::hypot(q.x, q.y) > 1e-6 * norm)
    throw InvalidInput(field, "is not a rotation about z (x = " + std::to_string(q.x) +
                                  ", y = " + std::to_string(q.y) + ")");
  return 2 * std::atan2(q.z, q.w);
}

geometry_msgs::Quaternion quaternion_of_yaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.x = 0;
  q.y = 0;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
  return q;
}

PlanarPose planar_pose(const geometry_msgs::Pose& pose, const std::string& field) {
  if (!std::isfinite(pose.position.x) || !std::isfinite(pose.position.y))
    throw InvalidInput(field + ".position", "has a coordinate that is not a finite number");
  return {pose.position.x, pose.position.y, yaw_of(pose.orientation, field + ".orientation")};
}

OccupancyGrid grid_from_message(const nav_msgs::OccupancyGrid& message) {
  constexpr auto int_max = static_cast<std::uint32_t>(std::numeric_limits<int>::max());
  if (message.info.width > int_max)
    throw InvalidInput("info.width", std::to_string(message.info.width) + " is too large");
  if (message.info.height > int_max)
    throw InvalidInput("info.height", std::to_string(message.info.height) + " is too large");
  OccupancyGrid grid;
  grid.width = static_cast<int>(message.info.width);
  grid.height = static_cast<int>(message.info.height);
  grid.resolution = message.info.resolution;
  const PlanarPose origin = planar_pose(message.info.origin, "info.origin");
  grid.origin = {origin.x, origin.y};
  grid.yaw = origin.yaw;
  grid.cells = message.data;
  return grid;
}

nav_msgs::OccupancyGrid message_from_grid(const OccupancyGrid& grid, const std::string& frame_id,
                                          const ros::Time& stamp) {
  nav_msgs::OccupancyGrid message;
  message.header.frame_id = frame_id;
  message.header.stamp = stamp;
  message.info.map_load_time = stamp;
  message.info.resolution = static_cast<float>(grid.resolution);
  message.info.width = static_cast<std::uint32_t>(grid.width);
  message.info.height = static_cast<std::uint32_t>(grid.height);
  message.info.origin.position.x = grid.origin.x;
  message.info.origin.position.y = grid.origin.y;
  message.info.origin.orientation = quaternion_of_yaw(grid.yaw);
  message.data = grid.cells;
  return message;
}

nav_msgs::Path path_message(const std::vector<Vec2d>& path, const std::string& frame_id,
                            const ros::Time& stamp) {
  nav_msgs::Path message;
  message.header.frame_id = frame_id;
  message.header.stamp = stamp;
  double heading = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i + 1 < path.size())
      heading = std::atan2(path[i + 1].y - path[i].y, path[i + 1].x - path[i].x);
    geometry_msgs::PoseStamped pose;
    pose.header = message.header;
    pose.pose.position.x = path[i].x;
    pose.pose.position.y = path[i].y;
    pose.pose.orientation = quaternion_of_yaw(heading);
    message.poses.push_back(pose);
  }
  return message;
}

}  // namespace homotopath::ros_nodes
