// The paper's Section VII-F scenarios driven by the Pioneer 3-DX in both modes: the 20 m
// indoor room (Fig. 30a, A = (6, 2), B = (19, 13)) and the 200-circle field scaled to
// 20 m (Fig. 30b, A = (0, 0), B = (20, 20)); also the other direction, a mirrored room, an
// occupancy grid, and wheel noise. Each drive must reach the goal within 0.1 m with the
// robot's disc clear of every obstacle along the curved trajectory (the exact check);
// the times and tracking errors are printed as figures.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "homotopath/drive/drive.hpp"
#include "homotopath/io/grid_file.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"

namespace homotopath::drive {
namespace {

std::string map_path(const std::string& name) {
  return std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/" + name;
}

PlanResult plan_map(const io::MapFile& map) {
  PlanOptions o;
  o.time_limit_s = 60;
  PlanResult r = plan(map.problem, map.parameters, o);
  EXPECT_TRUE(r.success()) << map.problem.name << ": " << to_string(r.reason) << " " << r.detail;
  return r;
}

void expect_good_drive(const DriveResult& r, const std::string& what) {
  EXPECT_TRUE(r.reached) << what << ": " << r.detail;
  EXPECT_LE(r.final_distance_to_goal, 0.1) << what;
  EXPECT_TRUE(r.check.collision_free) << what << ": " << r.check.message;
  EXPECT_GT(r.check.min_clearance, 0) << what;
  if (r.mode == FollowMode::smooth) {
    EXPECT_GE(r.min_tube_room, 0) << what;
    EXPECT_LE(r.max_cross_track_error, r.widest_tube) << what;
  } else {
    EXPECT_LT(r.max_cross_track_error, 1e-3) << what;  // straight lines between vertices
  }
  std::cout << "[ drive    ] " << what << " " << to_string(r.mode) << " (" << to_string(r.simulator)
            << "): time to goal " << r.time_to_goal << " s, driven " << r.driven_length
            << " m, max cross-track " << r.max_cross_track_error << " m (tube "
            << r.cross_track_bound << " to " << r.widest_tube << ", room >= " << r.min_tube_room
            << "), min disc clearance " << r.check.min_clearance
            << " m (chord deviation <= " << r.check.max_chord_deviation << ")\n";
}

void drive_both_modes(const Problem& world, const PlanResult& planned, const std::string& what,
                      const DriveOptions& options = {}) {
  ASSERT_TRUE(planned.success());
  const PathFeasibility f = path_feasibility(
      planned.path, p3dx(),
      smooth_cross_track_bound(planned.min_clearance, world.robot_radius, p3dx().robot_radius));
  std::cout << "[ drive    ] " << what << ": path " << planned.path.size() << " points, length "
            << planned.length << " m, clearance " << planned.min_clearance
            << " m, largest curvature " << f.max_curvature << " 1/m, smooth corner speed "
            << f.smooth_corner_speed << " m/s\n";
  for (FollowMode mode : {FollowMode::rotate_then_drive, FollowMode::smooth}) {
    const DriveResult r = drive(world, planned, p3dx(), mode, options);
    expect_good_drive(r, what);
  }
}

TEST(DriveScenario, IndoorRoomFig30a) {
  const io::MapFile map = io::read_map_file(map_path("indoor-room.json"));
  ASSERT_DOUBLE_EQ(map.problem.start.x, 6);
  ASSERT_DOUBLE_EQ(map.problem.goal.y, 13);
  ASSERT_DOUBLE_EQ(map.problem.robot_radius, p3dx().robot_radius);
  drive_both_modes(map.problem, plan_map(map), "indoor-room A->B");
}

TEST(DriveScenario, IndoorRoomBothSimulators) {
  const io::MapFile map = io::read_map_file(map_path("indoor-room.json"));
  const PlanResult planned = plan_map(map);
  for (SimulatorKind kind : {SimulatorKind::kinematic, SimulatorKind::mrpt}) {
    if (!simulator_available(kind)) continue;
    DriveOptions o;
    o.simulator = kind;
    expect_good_drive(drive(map.problem, planned, p3dx(), FollowMode::smooth, o),
                      "indoor-room A->B");
  }
}

TEST(DriveScenario, IndoorRoomGoalToStart) {
  io::MapFile map = io::read_map_file(map_path("indoor-room.json"));
  std::swap(map.problem.start, map.problem.goal);
  map.parameters.mode = PlannerMode::automatic;  // the hand-set repulsions are for A->B
  drive_both_modes(map.problem, plan_map(map), "indoor-room B->A (auto)");
}

TEST(DriveScenario, IndoorRoomMirrored) {
  io::MapFile map = io::read_map_file(map_path("indoor-room.json"));
  const auto mirror = [](Vec2d p) { return Vec2d{20 - p.x, p.y}; };
  map.problem.start = mirror(map.problem.start);
  map.problem.goal = mirror(map.problem.goal);
  for (Obstacle& o : map.problem.obstacles) {
    o.center = mirror(o.center);
    o.angle_deg = -o.angle_deg;
    o.repulsion.reset();
  }
  map.parameters.mode = PlannerMode::automatic;
  drive_both_modes(map.problem, plan_map(map), "indoor-room mirrored (auto)");
}

TEST(DriveScenario, Field200Circles20mFig30b) {
  const io::MapFile map = io::read_map_file(map_path("field-200-20m.json"));
  ASSERT_EQ(map.problem.obstacles.size(), 200u);
  ASSERT_DOUBLE_EQ(map.problem.goal.x, 20);
  drive_both_modes(map.problem, plan_map(map), "field-200-20m (0,0)->(20,20)");
}

TEST(DriveScenario, Field200Circles20mGoalToStart) {
  io::MapFile map = io::read_map_file(map_path("field-200-20m.json"));
  std::swap(map.problem.start, map.problem.goal);
  map.parameters.mode = PlannerMode::automatic;
  drive_both_modes(map.problem, plan_map(map), "field-200-20m (20,20)->(0,0) (auto)");
}

TEST(DriveScenario, OfficeGridQuery) {
  // maps/grids/queries.json's first office query, robot radius 0.25.
  const io::GridFile file = io::read_grid_file(map_path("grids/office.yaml"));
  const GridModel model = model_grid(file.grid);
  const Vec2d start{-15.975, -17.475}, goal{16.025, 17.525};
  const GridPlan planned = plan(model, start, goal, 0.25);
  ASSERT_TRUE(planned.result.success()) << planned.result.detail;
  const Problem world = grid_problem(model, start, goal, 0.25);
  DriveOptions o;
  o.grid = &model;
  drive_both_modes(world, planned.result, "office.yaml query 0", o);
}

TEST(DriveScenario, WheelNoiseIsSeededAndStillSafe) {
  const io::MapFile map = io::read_map_file(map_path("indoor-room.json"));
  const PlanResult planned = plan_map(map);
  DriveOptions o;
  o.simulator_options.wheel_noise = 0.02;
  o.simulator_options.seed = 7;
  for (FollowMode mode : {FollowMode::rotate_then_drive, FollowMode::smooth}) {
    const DriveResult a = drive(map.problem, planned, p3dx(), mode, o);
    const DriveResult b = drive(map.problem, planned, p3dx(), mode, o);
    EXPECT_TRUE(a.reached) << a.detail;
    EXPECT_TRUE(a.check.collision_free) << a.check.message;
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    EXPECT_EQ(a.trajectory.back().x, b.trajectory.back().x);
    std::cout << "[ drive    ] indoor-room with 2% wheel noise " << to_string(mode) << ": time "
              << a.time_to_goal << " s, final error " << a.final_distance_to_goal
              << " m, max cross-track " << a.max_cross_track_error << " m, min clearance "
              << a.check.min_clearance << " m\n";
  }
}

}  // namespace
}  // namespace homotopath::drive
