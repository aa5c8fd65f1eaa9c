// The nodes' message conversions: a grid message as homotopath's grid, quaternions as
// yaw, a path as nav_msgs/Path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ros_conversions.hpp"

namespace {

using homotopath::InvalidInput;
using namespace homotopath::ros_nodes;

TEST(RosConversions, GridMessageRoundTrip) {
  homotopath::OccupancyGrid grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution = 0.5;
  grid.origin = {-1, 2};
  grid.yaw = 0.3;
  grid.cells = {0, 100, -1, 0, 0, 50};
  const nav_msgs::OccupancyGrid message = message_from_grid(grid, "map", ros::Time(5));
  EXPECT_EQ(message.header.frame_id, "map");
  EXPECT_EQ(message.info.width, 3u);
  EXPECT_EQ(message.info.height, 2u);
  const homotopath::OccupancyGrid back = grid_from_message(message);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_DOUBLE_EQ(back.resolution, 0.5);
  EXPECT_EQ(back.origin.x, -1);
  EXPECT_EQ(back.origin.y, 2);
  EXPECT_NEAR(back.yaw, 0.3, 1e-12);
  EXPECT_EQ(back.cells, grid.cells);
}

TEST(RosConversions, MalformedGridMessages) {
  nav_msgs::OccupancyGrid message;
  message.info.width = 4000000000u;  // beyond int
  message.info.height = 1;
  try {
    grid_from_message(message);
    FAIL() << "accepted a width beyond int";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "info.width");
  }
  message.info.width = 2;
  message.info.origin.orientation.x = 0.7;  // tilts the map out of the plane
  message.info.origin.orientation.w = 0.7;
  try {
    grid_from_message(message);
    FAIL() << "accepted a tilted map";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "info.origin.orientation");
  }
  message.info.origin.orientation.x = 0;
  message.info.origin.position.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(grid_from_message(message), InvalidInput);
}

TEST(RosConversions, YawOfQuaternions) {
  EXPECT_NEAR(yaw_of(quaternion_of_yaw(1.2), "q"), 1.2, 1e-12);
  EXPECT_NEAR(yaw_of(quaternion_of_yaw(-2.5), "q"), -2.5, 1e-12);
  geometry_msgs::Quaternion zero;
  zero.w = 0;
  EXPECT_EQ(yaw_of(zero, "q"), 0);
  geometry_msgs::Quaternion nan_q;
  nan_q.w = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(yaw_of(nan_q, "q"), InvalidInput);
}

TEST(RosConversions, PathMessageFacesAlongItsSegments) {
  const nav_msgs::Path empty = path_message({}, "map", ros::Time(1));
  EXPECT_TRUE(empty.poses.empty());
  EXPECT_EQ(empty.header.frame_id, "map");
  const nav_msgs::Path path = path_message({{0, 0}, {1, 0}, {1, 1}}, "map", ros::Time(1));
  ASSERT_EQ(path.poses.size(), 3u);
  EXPECT_NEAR(yaw_of(path.poses[0].pose.orientation, "q"), 0, 1e-12);
  EXPECT_NEAR(yaw_of(path.poses[1].pose.orientation, "q"), M_PI / 2, 1e-12);
  EXPECT_NEAR(yaw_of(path.poses[2].pose.orientation, "q"), M_PI / 2, 1e-12);
  EXPECT_EQ(path.poses[2].pose.position.y, 1);
}

}  // namespace
