// Between ROS 1 messages and homotopath's types, for the nodes. Planar: a pose is
// (x, y, yaw), a map's origin a rotation about z.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>

#include <string>
#include <vector>

#include "homotopath/occupancy_grid.hpp"

namespace homotopath::ros_nodes {

/// A pose in the plane.
struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};

/// The yaw of a quaternion that rotates about z alone. Throws InvalidInput (`field`) for
/// a non-finite component or a rotation that tilts the plane; an all-zero quaternion (a
/// default-constructed message) reads as no rotation.
double yaw_of(const geometry_msgs::Quaternion& q, const std::string& field);
geometry_msgs::Quaternion quaternion_of_yaw(double yaw);

/// The planar pose of a message pose (yaw_of for its orientation).
PlanarPose planar_pose(const geometry_msgs::Pose& pose, const std::string& field);

/// A nav_msgs/OccupancyGrid as homotopath's grid. Throws InvalidInput naming the field
/// ("info.width", "info.origin.orientation", ...) where the message cannot be one;
/// width * height != data.size() and bad cell values are left to validate_grid()
/// (model_grid), which names them ("cells", "cells[12]").
OccupancyGrid grid_from_message(const nav_msgs::OccupancyGrid& message);
/// The other way, for the map publisher.
nav_msgs::OccupancyGrid message_from_grid(const OccupancyGrid& grid, const std::string& frame_id,
                                          const ros::Time& stamp);

/// A path as nav_msgs/Path: each pose faces along its segment (the last one the
/// direction of arrival). An empty path gives a message without poses.
nav_msgs::Path path_message(const std::vector<Vec2d>& path, const std::string& frame_id,
                            const ros::Time& stamp);

}  // namespace homotopath::ros_nodes
