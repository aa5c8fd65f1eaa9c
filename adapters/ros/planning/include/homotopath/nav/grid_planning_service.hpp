// A planner service on an occupancy grid, without ROS: it holds the grid's model and a
// PreparedWorld built on it, answers plan(start, goal) with a path checked against the
// cells or the reason there is none, and re-models when a new grid arrives. The ROS node
// (adapters/ros/nodes/planner_node.cpp) is a thin wrapper around it; a nav_core
// BaseGlobalPlanner or a nav2 GlobalPlanner plugin would wrap it the same way (setMap on
// the costmap's or map's grid, makePlan -> plan()).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "homotopath/occupancy_grid.hpp"
#include "homotopath/planner.hpp"

namespace homotopath::nav {

/// How the service reads grids and plans on them.
struct GridPlannerSettings {
  double robot_radius = 0.25;    ///< metres: the disc that must keep off every blocked cell
  PlannerParameters parameters;  ///< mode (auto or paper) and the planner's keys
  GridOptions grid_options;      ///< unknown cells, occupied threshold, speckle
  double time_limit_s = 1;       ///< PlanOptions::time_limit_s of each plan
};

/// What set_map() did.
struct MapUpdate {
  bool ok = false;
  /// On success a summary (cells, blocked cells, rectangles, time); otherwise why the grid
  /// was refused, naming the field (e.g. "cells: has 10 values, width * height is 12").
  std::string message;
  std::size_t blocked_cells = 0, free_cells = 0, rectangles = 0;
  double model_ms = 0;  ///< model_grid() and the PreparedWorld's construction
};

/// Why a plan() has no path (ServicePlan::failure).
enum class PlanFailure {
  none,            ///< a path
  no_map,          ///< no grid yet, or the last one was refused
  no_free_cell,    ///< every cell of the grid is blocked
  start_outside,   ///< the start is not on the grid
  goal_outside,    ///< the goal is not on the grid
  start_blocked,   ///< the robot's disc at the start touches a blocked cell or the edge
  goal_blocked,    ///< the same at the goal
  invalid_query,   ///< a non-finite coordinate, start == goal, or another InvalidInput
  planner_failed,  ///< the planner ran and found no path (PlanReason in `reason`)
};
const char* to_string(PlanFailure failure);

/// The answer of plan().
struct ServicePlan {
  PlanFailure failure = PlanFailure::no_map;
  /// What went wrong in words (empty on success): the field, the coordinates, the cell.
  std::string message;
  std::vector<Vec2d> path;  ///< world units, start to goal; empty unless success()
  /// The goal the path ends at: the requested one, or with a goal tolerance the free
  /// point nearest to it (plan()).
  Vec2d goal{};
  PlanReason reason = PlanReason::corrector_failed;  ///< the planner's, when it ran
  double length = 0;
  /// The path's smallest distance to a blocked cell or the grid's edge, minus the robot
  /// radius (check_path_on_grid), on success.
  double min_clearance = 0;
  double plan_ms = 0;  ///< the planner and the exact check against the cells

  bool success() const { return failure == PlanFailure::none; }
};

/// Holds one grid's model and a PreparedWorld on it. set_map() replaces both; plan() may
/// run on other threads meanwhile (each plan keeps the world it started on).
class GridPlanningService {
 public:
  /// Throws InvalidInput for a robot radius that is not finite or < 0, or a time limit
  /// that is not a number.
  explicit GridPlanningService(const GridPlannerSettings& settings = {});

  /// Models the grid (model_grid) and prepares the planner's world on it. A grid that is
  /// invalid (validate_grid) or cannot be planned on is refused, and the service then
  /// holds no map: plans fail with no_map rather than use a map the robot no longer has.
  MapUpdate set_map(const OccupancyGrid& grid);
  /// Forgets the map; plans fail with no_map and this reason.
  void clear_map(const std::string& reason);

  bool has_map() const;
  /// The current grid's model, or null.
  std::shared_ptr<const GridModel> model() const;
  const GridPlannerSettings& settings() const { return settings_; }

  /// A path from start to goal (world units, the grid's frame) whose robot disc keeps off
  /// every blocked cell (check_path_on_grid, exact), or the failure and its message.
  /// Never throws for any start or goal.
  ///
  /// goal_tolerance (metres, nav_msgs/GetPlan's `tolerance`): when the robot's disc does
  /// not fit at the goal, or the goal is off the grid, the plan goes to the nearest point
  /// within goal_tolerance of it where the disc fits, taken among the centres of the
  /// cells (ServicePlan::goal says which); 0 takes the goal as it is. A tolerance that is
  /// not finite or < 0 is an invalid_query.
  ServicePlan plan(Vec2d start, Vec2d goal, double goal_tolerance = 0) const;

 private:
  struct World;
  std::shared_ptr<const World> world() const;

  GridPlannerSettings settings_;
  mutable std::mutex mutex_;  // guards world_ and no_map_reason_
  std::shared_ptr<const World> world_;
  std::string no_map_reason_ = "no map received yet";
};

}  // namespace homotopath::nav
