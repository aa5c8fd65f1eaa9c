// GridPlanningService without ROS: plans on a grid, refuses bad queries and bad grids
// with the reason, and re-models when the grid changes.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "homotopath/io/grid_file.hpp"
#include "homotopath/nav/grid_planning_service.hpp"

namespace {

using homotopath::OccupancyGrid;
using homotopath::Vec2d;
using homotopath::nav::GridPlannerSettings;
using homotopath::nav::GridPlanningService;
using homotopath::nav::PlanFailure;
using homotopath::nav::ServicePlan;

// A 4 m x 2 m room of 0.1 m cells (40 x 20), origin (1, 2), with a wall one cell thick
// at x = 2.5 .. 2.6 m (column 15) that leaves a gap of 0.8 m at the top (rows 12..19)
// unless `closed`. `unknown_gap` marks the gap unknown (-1) instead of free.
OccupancyGrid room(bool closed = false, bool unknown_gap = false) {
  OccupancyGrid grid;
  grid.width = 40;
  grid.height = 20;
  grid.resolution = 0.1;
  grid.origin = {1, 2};
  grid.cells.assign(40 * 20, 0);
  for (int y = 0; y < 20; ++y) {
    const bool in_gap = y >= 12;
    if (!in_gap || closed)
      grid.cells[static_cast<std::size_t>(y * 40 + 15)] = 100;
    else if (unknown_gap)
      grid.cells[static_cast<std::size_t>(y * 40 + 15)] = -1;
  }
  return grid;
}

GridPlannerSettings settings(double radius = 0.2) {
  GridPlannerSettings s;
  s.robot_radius = radius;
  s.time_limit_s = 5;
  return s;
}

const Vec2d kLeft{1.6, 2.6}, kRight{4.4, 2.6};

TEST(GridPlanningService, PlansThroughTheGapAndTheCellsConfirmIt) {
  GridPlanningService service(settings());
  const auto update = service.set_map(room());
  ASSERT_TRUE(update.ok) << update.message;
  EXPECT_EQ(update.blocked_cells, 12u);
  EXPECT_EQ(update.free_cells, 40u * 20u - 12u);
  const ServicePlan p = service.plan(kLeft, kRight);
  ASSERT_TRUE(p.success()) << to_string(p.failure) << ": " << p.message;
  ASSERT_GE(p.path.size(), 2u);
  EXPECT_EQ(p.path.front().x, kLeft.x);
  EXPECT_EQ(p.path.front().y, kLeft.y);
  EXPECT_EQ(p.path.back().x, kRight.x);
  EXPECT_EQ(p.path.back().y, kRight.y);
  // The wall blocks y < 3.2: the path crosses x = 2.55 above it, disc included.
  bool crossed = false;
  for (std::size_t i = 0; i + 1 < p.path.size(); ++i) {
    const Vec2d a = p.path[i], b = p.path[i + 1];
    if ((a.x - 2.55) * (b.x - 2.55) <= 0 && a.x != b.x) {
      const double y = a.y + (b.y - a.y) * (2.55 - a.x) / (b.x - a.x);
      EXPECT_GT(y, 3.2 + 0.2);
      crossed = true;
    }
  }
  EXPECT_TRUE(crossed);
  const auto check = homotopath::check_path_on_grid(room(), {}, p.path, 0.2);
  EXPECT_TRUE(check.ok) << check.message;
  EXPECT_GT(p.min_clearance, 0);
  EXPECT_NEAR(p.min_clearance, check.min_clearance, 1e-12);
}

TEST(GridPlanningService, ReModelsWhenANewMapArrives) {
  GridPlanningService service(settings());
  ASSERT_TRUE(service.set_map(room()).ok);
  ASSERT_TRUE(service.plan(kLeft, kRight).success());
  ASSERT_TRUE(service.set_map(room(/*closed=*/true)).ok);
  const ServicePlan closed = service.plan(kLeft, kRight);
  EXPECT_EQ(closed.failure, PlanFailure::planner_failed) << closed.message;
  EXPECT_TRUE(closed.path.empty());
  EXPECT_EQ(closed.reason, homotopath::PlanReason::no_path_exists) << closed.message;
  ASSERT_TRUE(service.set_map(room()).ok);
  EXPECT_TRUE(service.plan(kLeft, kRight).success());
}

TEST(GridPlanningService, UnknownCellsAreBlockedUnlessSetFree) {
  GridPlanningService blocked(settings());
  ASSERT_TRUE(blocked.set_map(room(false, /*unknown_gap=*/true)).ok);
  EXPECT_EQ(blocked.plan(kLeft, kRight).failure, PlanFailure::planner_failed);
  GridPlannerSettings free_settings = settings();
  free_settings.grid_options.unknown_is_free = true;
  GridPlanningService free_unknown(free_settings);
  ASSERT_TRUE(free_unknown.set_map(room(false, true)).ok);
  EXPECT_TRUE(free_unknown.plan(kLeft, kRight).success());
}

TEST(GridPlanningService, GoalOrStartOutsideTheMap) {
  GridPlanningService service(settings());
  ASSERT_TRUE(service.set_map(room()).ok);
  const ServicePlan goal_out = service.plan(kLeft, {5.5, 2.6});
  EXPECT_EQ(goal_out.failure, PlanFailure::goal_outside);
  EXPECT_NE(goal_out.message.find("outside the map"), std::string::npos) << goal_out.message;
  EXPECT_NE(goal_out.message.find("x in [1, 5]"), std::string::npos) << goal_out.message;
  EXPECT_TRUE(goal_out.path.empty());
  EXPECT_EQ(service.plan({0.5, 2.6}, kRight).failure, PlanFailure::start_outside);
  EXPECT_EQ(service.plan(kLeft, {3, -100}).failure, PlanFailure::goal_outside);
}

TEST(GridPlanningService, GoalOrStartInAnObstacleOrTooCloseToIt) {
  GridPlanningService service(settings());
  ASSERT_TRUE(service.set_map(room()).ok);
  const ServicePlan in_wall = service.plan(kLeft, {2.55, 2.5});
  EXPECT_EQ(in_wall.failure, PlanFailure::goal_blocked);
  EXPECT_NE(in_wall.message.find("cell"), std::string::npos) << in_wall.message;
  // Free cell, but the disc of 0.2 m reaches the wall (0.15 m away).
  EXPECT_EQ(service.plan(kLeft, {2.75, 2.5}).failure, PlanFailure::goal_blocked);
  // Within the radius of the grid's edge.
  EXPECT_EQ(service.plan(kLeft, {4.9, 2.6}).failure, PlanFailure::goal_blocked);
  EXPECT_EQ(service.plan({2.5, 2.5}, kRight).failure, PlanFailure::start_blocked);
}

// GetPlan's tolerance: a goal the disc does not fit at (or off the grid) is replaced by
// the nearest cell centre within the tolerance where it fits.
TEST(GridPlanningService, GoalToleranceFindsTheNearestFreePoint) {
  GridPlanningService service(settings());
  ASSERT_TRUE(service.set_map(room()).ok);
  const Vec2d in_wall{2.55, 2.5};
  // The disc of 0.2 m fits from 0.2 m off the wall: the cell centres at x = 2.25 and
  // 2.85, y = 2.45 or 2.55, all hypot(0.3, 0.05) from the goal.
  const ServicePlan too_tight = service.plan(kLeft, in_wall, 0.25);
  EXPECT_EQ(too_tight.failure, PlanFailure::goal_blocked);
  EXPECT_NE(too_tight.message.find("tolerance 0.25"), std::string::npos) << too_tight.message;
  const ServicePlan relaxed = service.plan(kLeft, in_wall, 0.5);
  ASSERT_TRUE(relaxed.success()) << relaxed.message;
  EXPECT_NEAR(std::hypot(relaxed.goal.x - in_wall.x, relaxed.goal.y - in_wall.y),
              std::hypot(0.3, 0.05), 1e-9);
  ASSERT_FALSE(relaxed.path.empty());
  EXPECT_EQ(relaxed.path.back().x, relaxed.goal.x);
  EXPECT_EQ(relaxed.path.back().y, relaxed.goal.y);
  EXPECT_TRUE(homotopath::check_path_on_grid(*service.model(), relaxed.path, 0.2).ok);
  // A free goal is kept as it is, whatever the tolerance.
  const ServicePlan kept = service.plan(kLeft, kRight, 1);
  ASSERT_TRUE(kept.success()) << kept.message;
  EXPECT_EQ(kept.goal.x, kRight.x);
  EXPECT_EQ(kept.goal.y, kRight.y);
  // Off the grid: the nearest centre the disc fits at inside it (x = 4.75, 0.2 m off the
  // edge at 5).
  const ServicePlan outside = service.plan(kLeft, {5.5, 2.6}, 1);
  ASSERT_TRUE(outside.success()) << outside.message;
  EXPECT_NEAR(outside.goal.x, 4.75, 1e-9);
  for (const double bad : {-1.0, double(NAN), double(INFINITY)})
    EXPECT_EQ(service.plan(kLeft, in_wall, bad).failure, PlanFailure::invalid_query) << bad;
}

TEST(GridPlanningService, InvalidQueries) {
  GridPlanningService service(settings());
  ASSERT_TRUE(service.set_map(room()).ok);
  EXPECT_EQ(service.plan({NAN, 2.6}, kRight).failure, PlanFailure::invalid_query);
  EXPECT_EQ(service.plan(kLeft, {INFINITY, 2.6}).failure, PlanFailure::invalid_query);
  const ServicePlan same = service.plan(kLeft, kLeft);
  EXPECT_EQ(same.failure, PlanFailure::invalid_query);
  EXPECT_FALSE(same.message.empty());
}

TEST(GridPlanningService, MalformedGridIsRefusedAndTheOldMapDropped) {
  GridPlanningService service(settings());
  EXPECT_EQ(service.plan(kLeft, kRight).failure, PlanFailure::no_map);
  ASSERT_TRUE(service.set_map(room()).ok);
  OccupancyGrid bad = room();
  bad.cells.pop_back();  // width * height != cells
  const auto update = service.set_map(bad);
  EXPECT_FALSE(update.ok);
  EXPECT_NE(update.message.find("cells"), std::string::npos) << update.message;
  EXPECT_FALSE(service.has_map());
  const ServicePlan p = service.plan(kLeft, kRight);
  EXPECT_EQ(p.failure, PlanFailure::no_map);
  EXPECT_EQ(p.message, update.message);

  OccupancyGrid bad_value = room();
  bad_value.cells[7] = 101;
  EXPECT_NE(service.set_map(bad_value).message.find("cells[7]"), std::string::npos);
  OccupancyGrid bad_resolution = room();
  bad_resolution.resolution = 0;
  EXPECT_NE(service.set_map(bad_resolution).message.find("resolution"), std::string::npos);
  OccupancyGrid empty;
  EXPECT_FALSE(service.set_map(empty).ok);
  ASSERT_TRUE(service.set_map(room()).ok);
  EXPECT_TRUE(service.plan(kLeft, kRight).success());
}

TEST(GridPlanningService, MapWithoutAFreeCell) {
  GridPlanningService service(settings());
  OccupancyGrid full = room();
  full.cells.assign(full.cells.size(), 100);
  const auto update = service.set_map(full);
  ASSERT_TRUE(update.ok) << update.message;
  EXPECT_EQ(update.free_cells, 0u);
  const ServicePlan p = service.plan(kLeft, kRight);
  EXPECT_EQ(p.failure, PlanFailure::no_free_cell);
  EXPECT_NE(p.message.find("no free cell"), std::string::npos);
}

// Plans on two threads while a third swaps the map: each plan runs on the world it began
// with, so each answer is that of one of the two maps (run under ASan/TSan to see more).
TEST(GridPlanningService, PlansWhileTheMapChanges) {
  GridPlanningService service(settings());
  ASSERT_TRUE(service.set_map(room()).ok);
  std::atomic<bool> stop{false};
  std::atomic<int> paths{0}, no_paths{0}, others{0};
  const auto planner = [&] {
    while (!stop) {
      const ServicePlan p = service.plan(kLeft, kRight);
      if (p.success())
        ++paths;
      else if (p.failure == PlanFailure::planner_failed)
        ++no_paths;
      else
        ++others;
    }
  };
  std::thread a(planner), b(planner);
  // Swap until both maps have answered plans (at most 10 s).
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (int i = 0; (paths < 20 || no_paths < 20) && std::chrono::steady_clock::now() < end; ++i) {
    if (!service.set_map(room(/*closed=*/i % 2 == 0)).ok) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  stop = true;
  a.join();
  b.join();
  EXPECT_EQ(others, 0);
  EXPECT_GE(paths, 20);
  EXPECT_GE(no_paths, 20);
}

TEST(GridPlanningService, RefusesABadRobotRadius) {
  EXPECT_THROW(GridPlanningService(settings(-1)), homotopath::InvalidInput);
  EXPECT_THROW(GridPlanningService(settings(NAN)), homotopath::InvalidInput);
}

// The office floor of maps/grids/ (1000 x 1000 cells): the first query of
// maps/grids/queries.json, planned on the model prepared once, and checked on the cells.
TEST(GridPlanningService, OfficeFloor) {
  const auto file = homotopath::io::read_grid_file(std::string(HOMOTOPATH_SOURCE_DIR) +
                                                   "/maps/grids/office.yaml");
  GridPlannerSettings s = settings(0.25);
  s.time_limit_s = 10;
  GridPlanningService service(s);
  const auto update = service.set_map(file.grid);
  ASSERT_TRUE(update.ok) << update.message;
  const Vec2d start{-15.975, -17.475}, goal{16.025, 17.525};
  const ServicePlan p = service.plan(start, goal);
  ASSERT_TRUE(p.success()) << to_string(p.failure) << ": " << p.message;
  const auto check = homotopath::check_path_on_grid(file.grid, {}, p.path, 0.25);
  EXPECT_TRUE(check.ok) << check.message;
  // The same plan on the same world twice: the service holds its model.
  const ServicePlan again = service.plan(start, goal);
  ASSERT_TRUE(again.success());
  EXPECT_EQ(again.path.size(), p.path.size());
  std::printf("office: %s; plan %.1f ms, %zu points, %.2f m\n", update.message.c_str(), p.plan_ms,
              p.path.size(), p.length);
}

}  // namespace
