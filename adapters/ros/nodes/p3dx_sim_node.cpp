// homotopath_p3dx_sim: a simulated Pioneer 3-DX (MobileSim is not available): each tick
// the latest command on `cmd_vel` is held to the robot's speed and acceleration limits
// (homotopath::drive::limit_command with p3dx()) and homotopath::drive's simulator
// (MRPT's CVehicleSimul_DiffDriven where built, else the closed-form one) advances by the
// time elapsed. Publishes `odom` (nav_msgs/Odometry, the encoders' pose),
// `base_pose_ground_truth` (the true pose, which differs with wheel noise), tf odom ->
// base_link, and a static map -> odom identity so that the map frame is the odometry's.
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "homotopath/drive/limits.hpp"
#include "homotopath/drive/simulator.hpp"
#include "ros_conversions.hpp"

namespace {

namespace drive = homotopath::drive;

struct SimulatorNodeParameters {
  drive::SimulatorKind kind = drive::default_simulator();
  drive::SimulatorOptions options;
  drive::Pose start;
  double rate_hz = 50;
  double cmd_timeout_s = 0.5;  // no command for this long: the robot brakes to a stop
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base_link";
};

SimulatorNodeParameters read_parameters(const ros::NodeHandle& private_node) {
  SimulatorNodeParameters p;
  std::string simulator = drive::to_string(p.kind), robot = "p3dx";
  private_node.param("simulator", simulator, simulator);
  if (simulator == "kinematic") {
    p.kind = drive::SimulatorKind::kinematic;
  } else if (simulator == "mrpt") {
    p.kind = drive::SimulatorKind::mrpt;
  } else {
    ROS_ERROR_STREAM("~simulator: '" << simulator << "' is neither mrpt nor kinematic; using "
                                     << drive::to_string(p.kind));
  }
  private_node.param("robot", robot, robot);
  if (robot != "p3dx") ROS_ERROR_STREAM("~robot: '" << robot << "' is unknown; using p3dx");
  p.options.limits = drive::p3dx();
  private_node.param("wheel_noise", p.options.wheel_noise, 0.0);
  int seed = 1;
  private_node.param("seed", seed, seed);
  p.options.seed = static_cast<std::uint64_t>(seed);
  private_node.param("x", p.start.x, 0.0);
  private_node.param("y", p.start.y, 0.0);
  private_node.param("theta", p.start.theta, 0.0);
  private_node.param("rate", p.rate_hz, p.rate_hz);
  if (!(p.rate_hz > 0) || !std::isfinite(p.rate_hz)) {
    ROS_ERROR_STREAM("~rate: " << p.rate_hz << " is not a positive number; using 50");
    p.rate_hz = 50;
  }
  private_node.param("cmd_timeout", p.cmd_timeout_s, p.cmd_timeout_s);
  private_node.param("map_frame", p.map_frame, p.map_frame);
  private_node.param("odom_frame", p.odom_frame, p.odom_frame);
  private_node.param("base_frame", p.base_frame, p.base_frame);
  return p;
}

class SimulatorNode {
 public:
  SimulatorNode(ros::NodeHandle& node, const SimulatorNodeParameters& parameters)
      : parameters_(parameters),
        simulator_(drive::make_simulator(parameters.kind, parameters.options)) {
    simulator_->reset(parameters_.start);
    odom_publisher_ = node.advertise<nav_msgs::Odometry>("odom", 10);
    truth_publisher_ = node.advertise<nav_msgs::Odometry>("base_pose_ground_truth", 10);
    cmd_subscriber_ = node.subscribe("cmd_vel", 1, &SimulatorNode::on_cmd_vel, this);
    if (!parameters_.map_frame.empty()) {
      geometry_msgs::TransformStamped identity;
      identity.header.stamp = ros::Time::now();
      identity.header.frame_id = parameters_.map_frame;
      identity.child_frame_id = parameters_.odom_frame;
      identity.transform.rotation.w = 1;
      static_broadcaster_.sendTransform(identity);
    }
    publish(ros::Time::now());
    timer_ =
        node.createTimer(ros::Duration(1 / parameters_.rate_hz), &SimulatorNode::on_tick, this);
    ROS_INFO_STREAM("homotopath_p3dx_sim: " << drive::to_string(simulator_->kind())
                                            << " simulator, Pioneer 3-DX limits, wheel noise "
                                            << parameters_.options.wheel_noise << ", start ("
                                            << parameters_.start.x << ", " << parameters_.start.y
                                            << ", " << parameters_.start.theta << ")");
  }

 private:
  void on_cmd_vel(const geometry_msgs::Twist::ConstPtr& message) {
    if (!std::isfinite(message->linear.x) || !std::isfinite(message->angular.z)) {
      ROS_WARN_THROTTLE(5, "homotopath_p3dx_sim: cmd_vel with a non-finite value: ignored");
      return;
    }
    desired_ = {message->linear.x, message->angular.z};
    last_command_time_ = ros::Time::now();
  }

  void on_tick(const ros::TimerEvent& event) {
    try {
      double dt = 1 / parameters_.rate_hz;
      if (last_tick_) dt = std::clamp((event.current_real - *last_tick_).toSec(), 1e-4, 0.5);
      last_tick_ = event.current_real;
      drive::VelocityCommand desired = desired_;
      if (!last_command_time_ ||
          (ros::Time::now() - *last_command_time_).toSec() > parameters_.cmd_timeout_s)
        desired = {};
      applied_ = drive::limit_command(desired, applied_, parameters_.options.limits, dt);
      simulator_->set_command(applied_);
      simulator_->advance(dt);
      publish(event.current_real);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM_THROTTLE(5, "homotopath_p3dx_sim: " << e.what());
    }
  }

  nav_msgs::Odometry odometry_message(const drive::Pose& pose, const ros::Time& stamp) const {
    nav_msgs::Odometry odom;
    odom.header.stamp = stamp;
    odom.header.frame_id = parameters_.odom_frame;
    odom.child_frame_id = parameters_.base_frame;
    odom.pose.pose.position.x = pose.x;
    odom.pose.pose.position.y = pose.y;
    odom.pose.pose.orientation = homotopath::ros_nodes::quaternion_of_yaw(pose.theta);
    const drive::VelocityCommand velocity = simulator_->velocity();
    odom.twist.twist.linear.x = velocity.v;
    odom.twist.twist.angular.z = velocity.omega;
    return odom;
  }

  void publish(const ros::Time& stamp) {
    const drive::Pose odometry = simulator_->odometry();
    odom_publisher_.publish(odometry_message(odometry, stamp));
    truth_publisher_.publish(odometry_message(simulator_->pose(), stamp));
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = parameters_.odom_frame;
    t.child_frame_id = parameters_.base_frame;
    t.transform.translation.x = odometry.x;
    t.transform.translation.y = odometry.y;
    t.transform.rotation = homotopath::ros_nodes::quaternion_of_yaw(odometry.theta);
    broadcaster_.sendTransform(t);
  }

  SimulatorNodeParameters parameters_;
  std::unique_ptr<drive::DiffDriveSimulator> simulator_;
  ros::Publisher odom_publisher_, truth_publisher_;
  ros::Subscriber cmd_subscriber_;
  ros::Timer timer_;
  tf2_ros::TransformBroadcaster broadcaster_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  drive::VelocityCommand desired_{}, applied_{};
  std::optional<ros::Time> last_command_time_, last_tick_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "homotopath_p3dx_sim");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  try {
    const SimulatorNodeParameters parameters = read_parameters(private_node);
    SimulatorNode simulator(node, parameters);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("homotopath_p3dx_sim: " << e.what());
    return 2;
  }
  return 0;
}
