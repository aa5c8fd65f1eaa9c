// homotopath_planner: the GridPlanningService as a ROS 1 node. It models each map that
// arrives on `map`, answers ~make_plan (nav_msgs/GetPlan), and plans from the robot's
// pose to each goal on move_base_simple/goal, publishing the path on ~plan (latched).
// A plan that fails gives an empty path and a log line saying why; no input ends the
// node. Topics, parameters and frames: docs/ros.md.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "homotopath/nav/grid_planning_service.hpp"
#include "ros_conversions.hpp"

namespace {

using homotopath::Vec2d;
using homotopath::nav::GridPlanningService;
using homotopath::nav::ServicePlan;
using homotopath::ros_nodes::PlanarPose;

// The node's parameters (private namespace, ~name), read once at start.
struct PlannerNodeParameters {
  homotopath::nav::GridPlannerSettings settings;
  std::string global_frame = "map";  // a map without a frame_id is taken to be in this frame
  std::string robot_frame = "base_link";
  std::string pose_source = "tf";  // "tf": global_frame -> robot_frame; "odom": the odom topic
  double transform_timeout_s = 0.5;
};

PlannerNodeParameters read_parameters(const ros::NodeHandle& private_node) {
  PlannerNodeParameters p;
  private_node.param("robot_radius", p.settings.robot_radius, p.settings.robot_radius);
  private_node.param("time_limit", p.settings.time_limit_s, p.settings.time_limit_s);
  std::string mode = "auto";
  private_node.param("mode", mode, mode);
  if (mode == "paper") {
    p.settings.parameters = homotopath::PlannerParameters::paper_mode();
  } else if (mode != "auto") {
    ROS_ERROR_STREAM("~mode: '" << mode << "' is neither auto nor paper; using auto");
  }
  private_node.param("unknown_is_free", p.settings.grid_options.unknown_is_free, false);
  int min_cells = 0;
  private_node.param("min_obstacle_cells", min_cells, 0);
  if (min_cells < 0) {
    ROS_ERROR_STREAM("~min_obstacle_cells: " << min_cells << " is negative; using 0");
    min_cells = 0;
  }
  p.settings.grid_options.min_obstacle_cells = static_cast<std::size_t>(min_cells);
  private_node.param("occupied_threshold", p.settings.grid_options.occupied_threshold, 65);
  private_node.param("global_frame", p.global_frame, p.global_frame);
  private_node.param("robot_frame", p.robot_frame, p.robot_frame);
  private_node.param("pose_source", p.pose_source, p.pose_source);
  if (p.pose_source != "tf" && p.pose_source != "odom") {
    ROS_ERROR_STREAM("~pose_source: '" << p.pose_source << "' is neither tf nor odom; using tf");
    p.pose_source = "tf";
  }
  private_node.param("transform_timeout", p.transform_timeout_s, p.transform_timeout_s);
  return p;
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& node, ros::NodeHandle& private_node,
              const PlannerNodeParameters& parameters)
      : parameters_(parameters),
        service_(parameters.settings),
        map_frame_(parameters.global_frame),
        listener_(tf_buffer_) {
    plan_publisher_ = private_node.advertise<nav_msgs::Path>("plan", 1, /*latch=*/true);
    map_subscriber_ = node.subscribe("map", 1, &PlannerNode::on_map, this);
    goal_subscriber_ = node.subscribe("move_base_simple/goal", 1, &PlannerNode::on_goal, this);
    if (parameters_.pose_source == "odom")
      odom_subscriber_ = node.subscribe("odom", 1, &PlannerNode::on_odom, this);
    make_plan_server_ =
        private_node.advertiseService("make_plan", &PlannerNode::on_make_plan, this);
    ROS_INFO_STREAM("homotopath_planner: robot radius "
                    << parameters_.settings.robot_radius << " m, mode "
                    << homotopath::to_string(parameters_.settings.parameters.mode)
                    << ", time limit " << parameters_.settings.time_limit_s << " s, unknown cells "
                    << (parameters_.settings.grid_options.unknown_is_free ? "free" : "blocked")
                    << ", robot pose from "
                    << (parameters_.pose_source == "tf"
                            ? "tf " + parameters_.global_frame + " -> " + parameters_.robot_frame
                            : std::string("odom")));
  }

 private:
  void on_map(const nav_msgs::OccupancyGrid::ConstPtr& message) {
    try {
      const std::string frame =
          message->header.frame_id.empty() ? parameters_.global_frame : message->header.frame_id;
      homotopath::nav::MapUpdate update;
      try {
        update = service_.set_map(homotopath::ros_nodes::grid_from_message(*message));
      } catch (const homotopath::InvalidInput& e) {
        update.ok = false;
        update.message = std::string("map refused: ") + e.what();
        service_.clear_map(update.message);
      }
      if (!update.ok) {
        ROS_ERROR_STREAM("homotopath_planner: " << update.message
                                                << "; no plans until a valid map arrives");
        return;
      }
      map_frame_ = frame;
      if (update.free_cells == 0)
        ROS_WARN_STREAM("homotopath_planner: map in frame " << frame << ": " << update.message);
      else
        ROS_INFO_STREAM("homotopath_planner: map in frame " << frame << ": " << update.message);
    } catch (const std::exception& e) {
      service_.clear_map(std::string("map refused: ") + e.what());
      ROS_ERROR_STREAM("homotopath_planner: map refused: " << e.what());
    }
  }

  void on_odom(const nav_msgs::Odometry::ConstPtr& message) { last_odom_ = *message; }

  // A pose of `frame` in the map's frame: through tf unless the frames are the same
  // (an empty frame_id means the map's).
  std::optional<PlanarPose> in_map_frame(const PlanarPose& pose, const std::string& frame,
                                         const char* what, std::string& why) {
    if (frame.empty() || frame == map_frame_) return pose;
    try {
      const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
          map_frame_, frame, ros::Time(0), ros::Duration(parameters_.transform_timeout_s));
      const double yaw = homotopath::ros_nodes::yaw_of(t.transform.rotation, "transform");
      const double c = std::cos(yaw), s = std::sin(yaw);
      return PlanarPose{t.transform.translation.x + c * pose.x - s * pose.y,
                        t.transform.translation.y + s * pose.x + c * pose.y, pose.yaw + yaw};
    } catch (const std::exception& e) {
      why = std::string(what) + " is in frame '" + frame + "' and there is no transform to the " +
            "map's frame '" + map_frame_ + "': " + e.what();
      return std::nullopt;
    }
  }

  std::optional<PlanarPose> robot_pose(std::string& why) {
    if (parameters_.pose_source == "odom") {
      if (!last_odom_) {
        why = "no odometry received on " + odom_subscriber_.getTopic() + " yet";
        return std::nullopt;
      }
      const PlanarPose pose =
          homotopath::ros_nodes::planar_pose(last_odom_->pose.pose, "odom pose");
      return in_map_frame(pose, last_odom_->header.frame_id, "the odometry", why);
    }
    PlanarPose origin;
    return in_map_frame(origin, parameters_.robot_frame, "the robot", why);
  }

  // Plans between two stamped poses; logs why when there is no path.
  // `tolerance`: GetPlan's (GridPlanningService::plan's goal_tolerance).
  nav_msgs::Path plan_between(const PlanarPose& start, const std::string& start_frame,
                              const geometry_msgs::PoseStamped& goal, const char* request,
                              double tolerance = 0) {
    const ros::Time now = ros::Time::now();
    std::string why;
    try {
      const std::optional<PlanarPose> start_in_map =
          in_map_frame(start, start_frame, "the start", why);
      std::optional<PlanarPose> goal_in_map;
      if (start_in_map) {
        goal_in_map = in_map_frame(homotopath::ros_nodes::planar_pose(goal.pose, "goal.pose"),
                                   goal.header.frame_id, "the goal", why);
      }
      if (start_in_map && goal_in_map) {
        const ServicePlan result = service_.plan({start_in_map->x, start_in_map->y},
                                                 {goal_in_map->x, goal_in_map->y}, tolerance);
        if (result.success()) {
          if (result.goal.x != goal_in_map->x || result.goal.y != goal_in_map->y)
            ROS_INFO_STREAM("homotopath_planner: "
                            << request << ": the goal is not free; planning to (" << result.goal.x
                            << ", " << result.goal.y << "), within the tolerance " << tolerance
                            << " m");
          ROS_INFO_STREAM("homotopath_planner: " << request << ": path of " << result.path.size()
                                                 << " points, " << result.length << " m, clearance "
                                                 << result.min_clearance << " m, " << result.plan_ms
                                                 << " ms");
          return homotopath::ros_nodes::path_message(result.path, map_frame_, now);
        }
        why = std::string(homotopath::nav::to_string(result.failure)) + ": " + result.message;
      }
    } catch (const std::exception& e) {
      why = e.what();
    }
    ROS_WARN_STREAM("homotopath_planner: " << request << ": no path: " << why);
    return homotopath::ros_nodes::path_message({}, map_frame_, now);
  }

  bool on_make_plan(nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response) {
    try {
      const PlanarPose start = homotopath::ros_nodes::planar_pose(request.start.pose, "start.pose");
      response.plan = plan_between(start, request.start.header.frame_id, request.goal, "make_plan",
                                   request.tolerance);
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("homotopath_planner: make_plan: no path: " << e.what());
      response.plan = homotopath::ros_nodes::path_message({}, map_frame_, ros::Time::now());
    }
    return true;  // the call worked; an empty plan says there is no path
  }

  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
    nav_msgs::Path path;
    std::string why;
    try {
      const std::optional<PlanarPose> robot = robot_pose(why);
      if (robot) {
        path = plan_between(*robot, map_frame_, *goal, "goal");
      } else {
        ROS_WARN_STREAM("homotopath_planner: goal: no path: " << why);
        path = homotopath::ros_nodes::path_message({}, map_frame_, ros::Time::now());
      }
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("homotopath_planner: goal: no path: " << e.what());
      path = homotopath::ros_nodes::path_message({}, map_frame_, ros::Time::now());
    }
    // An empty path tells the follower to stop.
    plan_publisher_.publish(path);
  }

  PlannerNodeParameters parameters_;
  GridPlanningService service_;
  std::string map_frame_;
  std::optional<nav_msgs::Odometry> last_odom_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener listener_;
  ros::Publisher plan_publisher_;
  ros::Subscriber map_subscriber_, goal_subscriber_, odom_subscriber_;
  ros::ServiceServer make_plan_server_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "homotopath_planner");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  try {
    const PlannerNodeParameters parameters = read_parameters(private_node);
    PlannerNode planner(node, private_node, parameters);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("homotopath_planner: " << e.what());
    return 2;
  }
  return 0;
}
