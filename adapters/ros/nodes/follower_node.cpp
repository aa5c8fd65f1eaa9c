// homotopath_follower: drives each nav_msgs/Path that arrives on `plan` with
// homotopath::drive's follower (rotate-then-drive or smooth), from the robot's pose on
// `odom`, publishing geometry_msgs/Twist on `cmd_vel`. An empty path stops the robot.
// In smooth mode the follower's tube is the path's clearance against the cells of the
// grid on `map` (check_path_on_grid), less a margin (smooth_cross_track_bound).
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "homotopath/drive/follower.hpp"
#include "homotopath/drive/limits.hpp"
#include "ros_conversions.hpp"

namespace {

using homotopath::Vec2d;
using homotopath::drive::FollowMode;
using homotopath::ros_nodes::PlanarPose;

struct FollowerNodeParameters {
  FollowMode mode = FollowMode::smooth;
  homotopath::drive::RobotLimits limits = homotopath::drive::p3dx();
  homotopath::drive::FollowerOptions options;
  double rate_hz = 20;
  /// Smooth mode without a map: the tube's radius (m); with a map it comes from the path's
  /// clearance on the map's cells.
  double fallback_cross_track_bound = 0.05;
  double transform_timeout_s = 0.5;
  homotopath::GridOptions grid_options;  // as the planner's, for the path's clearance
};

FollowerNodeParameters read_parameters(const ros::NodeHandle& private_node) {
  FollowerNodeParameters p;
  std::string mode = "smooth", robot = "p3dx";
  private_node.param("mode", mode, mode);
  if (mode == "rotate") {
    p.mode = FollowMode::rotate_then_drive;
  } else if (mode != "smooth") {
    ROS_ERROR_STREAM("~mode: '" << mode << "' is neither rotate nor smooth; using smooth");
  }
  private_node.param("robot", robot, robot);
  if (robot != "p3dx") ROS_ERROR_STREAM("~robot: '" << robot << "' is unknown; using p3dx");
  private_node.param("robot_radius", p.limits.robot_radius, p.limits.robot_radius);
  private_node.param("goal_tolerance", p.options.goal_tolerance, 0.05);
  private_node.param("max_tube", p.options.max_tube, p.options.max_tube);
  private_node.param("rate", p.rate_hz, p.rate_hz);
  if (!(p.rate_hz > 0) || !std::isfinite(p.rate_hz)) {
    ROS_ERROR_STREAM("~rate: " << p.rate_hz << " is not a positive number; using 20");
    p.rate_hz = 20;
  }
  private_node.param("cross_track_bound", p.fallback_cross_track_bound,
                     p.fallback_cross_track_bound);
  private_node.param("transform_timeout", p.transform_timeout_s, p.transform_timeout_s);
  private_node.param("unknown_is_free", p.grid_options.unknown_is_free, false);
  int min_cells = 0;
  private_node.param("min_obstacle_cells", min_cells, 0);
  p.grid_options.min_obstacle_cells = static_cast<std::size_t>(std::max(min_cells, 0));
  private_node.param("occupied_threshold", p.grid_options.occupied_threshold, 65);
  return p;
}

class FollowerNode {
 public:
  FollowerNode(ros::NodeHandle& node, ros::NodeHandle& private_node,
               const FollowerNodeParameters& parameters)
      : parameters_(parameters), listener_(tf_buffer_) {
    homotopath::drive::validate_limits(parameters_.limits);
    cmd_publisher_ = node.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    path_subscriber_ = node.subscribe("plan", 1, &FollowerNode::on_path, this);
    odom_subscriber_ = node.subscribe("odom", 1, &FollowerNode::on_odom, this);
    map_subscriber_ = node.subscribe("map", 1, &FollowerNode::on_map, this);
    timer_ = node.createTimer(ros::Duration(1 / parameters_.rate_hz), &FollowerNode::on_tick, this);
    (void)private_node;
    ROS_INFO_STREAM("homotopath_follower: " << homotopath::drive::to_string(parameters_.mode)
                                            << " mode, Pioneer 3-DX limits, " << parameters_.rate_hz
                                            << " Hz");
  }

 private:
  void on_map(const nav_msgs::OccupancyGrid::ConstPtr& message) {
    try {
      map_ = std::make_shared<homotopath::GridModel>(homotopath::model_grid(
          homotopath::ros_nodes::grid_from_message(*message), parameters_.grid_options));
      map_frame_ = message->header.frame_id;
    } catch (const std::exception& e) {
      map_.reset();
      ROS_WARN_STREAM("homotopath_follower: map not used: " << e.what());
    }
  }

  void on_odom(const nav_msgs::Odometry::ConstPtr& message) {
    try {
      odom_pose_ = homotopath::ros_nodes::planar_pose(message->pose.pose, "odom pose");
      odom_frame_ = message->header.frame_id;
    } catch (const std::exception& e) {
      ROS_WARN_STREAM_THROTTLE(5, "homotopath_follower: odometry ignored: " << e.what());
    }
  }

  void stop(const std::string& why) {
    if (follower_) ROS_INFO_STREAM("homotopath_follower: stopping: " << why);
    follower_.reset();
    cmd_publisher_.publish(geometry_msgs::Twist());
  }

  // The path's points in the odometry's frame (the frame the follower steers in).
  std::vector<Vec2d> in_odom_frame(const nav_msgs::Path& path) {
    std::vector<Vec2d> points;
    double c = 1, s = 0, tx = 0, ty = 0;
    const std::string& frame = path.header.frame_id;
    if (!frame.empty() && !odom_frame_.empty() && frame != odom_frame_) {
      const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
          odom_frame_, frame, ros::Time(0), ros::Duration(parameters_.transform_timeout_s));
      const double yaw = homotopath::ros_nodes::yaw_of(t.transform.rotation, "transform");
      c = std::cos(yaw);
      s = std::sin(yaw);
      tx = t.transform.translation.x;
      ty = t.transform.translation.y;
    }
    for (const auto& pose : path.poses) {
      const double x = pose.pose.position.x, y = pose.pose.position.y;
      points.push_back({tx + c * x - s * y, ty + s * x + c * y});
    }
    return points;
  }

  // Smooth mode's tubes, one per segment: the segment's exact clearance on the map's cells
  // for the robot's disc, less the margin (smooth_cross_track_bound), at most max_tube;
  // without a map in the path's frame, ~cross_track_bound for every segment. A path that
  // touches a blocked cell is refused.
  std::vector<double> tubes_for(const nav_msgs::Path& path) {
    const std::size_t segments = path.poses.size() - 1;
    if (!map_ || path.header.frame_id != map_frame_) {
      ROS_WARN_STREAM("homotopath_follower: no map in the path's frame '"
                      << path.header.frame_id << "': smooth mode keeps within ~cross_track_bound = "
                      << parameters_.fallback_cross_track_bound << " m of the path");
      return std::vector<double>(segments, parameters_.fallback_cross_track_bound);
    }
    const double radius = parameters_.limits.robot_radius;
    std::vector<double> tubes(segments);
    for (std::size_t j = 0; j < segments; ++j) {
      const auto& a = path.poses[j].pose.position;
      const auto& b = path.poses[j + 1].pose.position;
      const homotopath::GridPathCheck check =
          homotopath::check_path_on_grid(*map_, {{a.x, a.y}, {b.x, b.y}}, radius);
      if (!check.ok)
        throw homotopath::InvalidInput(
            "plan",
            "segment " + std::to_string(j) + " crosses the map's blocked cells: " + check.message);
      tubes[j] = std::min(parameters_.options.max_tube, homotopath::drive::smooth_cross_track_bound(
                                                            check.min_clearance, radius, radius));
    }
    return tubes;
  }

  void on_path(const nav_msgs::Path::ConstPtr& message) {
    try {
      if (message->poses.size() < 2) {
        stop("an empty plan");
        return;
      }
      if (!odom_pose_) {
        stop("no odometry yet");
        return;
      }
      const std::vector<Vec2d> points = in_odom_frame(*message);
      FollowMode mode = parameters_.mode;
      std::vector<double> tubes;
      if (mode == FollowMode::smooth) {
        tubes = tubes_for(*message);
        if (*std::min_element(tubes.begin(), tubes.end()) <= 0) {
          ROS_WARN_STREAM(
              "homotopath_follower: the path's clearance leaves no tube for smooth "
              "mode; following it with rotate-then-drive");
          mode = FollowMode::rotate_then_drive;
        }
      }
      if (mode == FollowMode::smooth) {
        auto smooth = std::make_unique<homotopath::drive::SmoothFollower>(parameters_.limits,
                                                                          parameters_.options);
        smooth->reset(points, tubes);
        follower_ = std::move(smooth);
      } else {
        follower_ = homotopath::drive::make_follower(mode, parameters_.limits, parameters_.options);
        follower_->reset(points);
      }
      goal_ = points.back();
      last_tick_.reset();
      ROS_INFO_STREAM(
          "homotopath_follower: following a path of "
          << points.size() << " points (" << homotopath::drive::to_string(mode)
          << (mode == FollowMode::smooth
                  ? ", tubes " + std::to_string(*std::min_element(tubes.begin(), tubes.end())) +
                        " .. " + std::to_string(*std::max_element(tubes.begin(), tubes.end())) +
                        " m"
                  : std::string())
          << ")");
    } catch (const std::exception& e) {
      follower_.reset();
      cmd_publisher_.publish(geometry_msgs::Twist());
      ROS_ERROR_STREAM("homotopath_follower: path refused, stopped: " << e.what());
    }
  }

  void on_tick(const ros::TimerEvent& event) {
    if (!follower_ || !odom_pose_) return;
    try {
      double dt = 1 / parameters_.rate_hz;
      if (last_tick_) dt = std::clamp((event.current_real - *last_tick_).toSec(), 1e-3, 0.5);
      last_tick_ = event.current_real;
      const homotopath::drive::Pose pose{odom_pose_->x, odom_pose_->y, odom_pose_->yaw};
      const homotopath::drive::VelocityCommand command = follower_->update(pose, dt);
      geometry_msgs::Twist twist;
      twist.linear.x = command.v;
      twist.angular.z = command.omega;
      cmd_publisher_.publish(twist);
      if (follower_->done()) {
        ROS_INFO_STREAM("homotopath_follower: goal reached, "
                        << std::hypot(pose.x - goal_.x, pose.y - goal_.y) << " m from it");
        follower_.reset();
        cmd_publisher_.publish(geometry_msgs::Twist());
      }
    } catch (const std::exception& e) {
      stop(e.what());
    }
  }

  FollowerNodeParameters parameters_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener listener_;
  ros::Publisher cmd_publisher_;
  ros::Subscriber path_subscriber_, odom_subscriber_, map_subscriber_;
  ros::Timer timer_;
  std::shared_ptr<homotopath::GridModel> map_;
  std::string map_frame_, odom_frame_;
  std::optional<PlanarPose> odom_pose_;
  std::unique_ptr<homotopath::drive::PathFollower> follower_;
  Vec2d goal_{};
  std::optional<ros::Time> last_tick_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "homotopath_follower");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  try {
    const FollowerNodeParameters parameters = read_parameters(private_node);
    FollowerNode follower(node, private_node, parameters);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("homotopath_follower: " << e.what());
    return 2;
  }
  return 0;
}
