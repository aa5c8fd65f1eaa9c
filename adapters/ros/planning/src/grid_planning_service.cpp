#include "homotopath/nav/grid_planning_service.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

namespace homotopath::nav {

const char* to_string(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::none: return "none";
    case PlanFailure::no_map: return "no map";
    case PlanFailure::no_free_cell: return "no free cell";
    case PlanFailure::start_outside: return "start outside the map";
    case PlanFailure::goal_outside: return "goal outside the map";
    case PlanFailure::start_blocked: return "start blocked";
    case PlanFailure::goal_blocked: return "goal blocked";
    case PlanFailure::invalid_query: return "invalid query";
    case PlanFailure::planner_failed: return "planner failed";
  }
  return "unknown";
}

// One grid as the planner sees it: the cells' model and the world prepared on its
// rectangles (grid_problem), built once per map.
struct GridPlanningService::World {
  std::shared_ptr<const GridModel> model;
  PreparedWorld prepared;
  std::size_t free_cells = 0;
};

namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string point_text(Vec2d p) {
  std::ostringstream text;
  text << "(" << p.x << ", " << p.y << ")";
  return text.str();
}

// Whether a world point lies on the grid: its grid coordinates (in cells) within
// [0, width] x [0, height].
bool on_grid(const GridModel& model, Vec2d world_point) {
  const Vec2d g = model.to_grid(world_point);
  return g.x >= 0 && g.y >= 0 && g.x <= model.width && g.y <= model.height;
}

std::string extent_text(const GridModel& model) {
  std::ostringstream text;
  if (model.yaw == 0) {
    const Vec2d far =
        model.to_world({static_cast<double>(model.width), static_cast<double>(model.height)});
    text << "the grid covers x in [" << model.origin.x << ", " << far.x << "], y in ["
         << model.origin.y << ", " << far.y << "]";
  } else {
    text << "the grid covers " << model.width << " x " << model.height << " cells of "
         << model.resolution << " m from " << point_text(model.origin) << " rotated by "
         << model.yaw << " rad";
  }
  return text.str();
}

}  // namespace

GridPlanningService::GridPlanningService(const GridPlannerSettings& settings)
    : settings_(settings) {
  if (!std::isfinite(settings_.robot_radius) || settings_.robot_radius < 0)
    throw InvalidInput("robot_radius", "must be a finite number >= 0");
  if (std::isnan(settings_.time_limit_s)) throw InvalidInput("time_limit", "must be a number");
}

MapUpdate GridPlanningService::set_map(const OccupancyGrid& grid) {
  const auto t = std::chrono::steady_clock::now();
  MapUpdate update;
  try {
    auto model = std::make_shared<const GridModel>(model_grid(grid, settings_.grid_options));
    // PreparedWorld uses the map alone; the start and goal given here are never planned.
    const Vec2d centre = model->to_world({model->width / 2.0, model->height / 2.0});
    Problem problem = grid_problem(*model, centre, centre, settings_.robot_radius);
    auto world = std::make_shared<World>(
        World{model, PreparedWorld(std::move(problem), settings_.parameters), 0});
    world->free_cells =
        static_cast<std::size_t>(model->width) * static_cast<std::size_t>(model->height) -
        model->blocked_cells;
    update.ok = true;
    update.blocked_cells = model->blocked_cells;
    update.free_cells = world->free_cells;
    update.rectangles = model->rectangles.size();
    update.model_ms = ms_since(t);
    std::ostringstream text;
    text << model->width << " x " << model->height << " cells of " << model->resolution << " m, "
         << update.blocked_cells << " blocked, " << update.free_cells << " free, "
         << update.rectangles << " rectangles";
    if (model->removed_blobs > 0)
      text << ", " << model->removed_blobs << " speckle blobs (" << model->removed_cells
           << " cells) freed";
    text << ", modelled in " << update.model_ms << " ms";
    if (update.free_cells == 0) text << "; no free cell: every plan will fail";
    update.message = text.str();
    const std::lock_guard<std::mutex> lock(mutex_);
    world_ = std::move(world);
  } catch (const InvalidInput& e) {
    update.ok = false;
    update.message = std::string("map refused: ") + e.what();
    clear_map(update.message);
  }
  return update;
}

void GridPlanningService::clear_map(const std::string& reason) {
  const std::lock_guard<std::mutex> lock(mutex_);
  world_.reset();
  no_map_reason_ = reason;
}

bool GridPlanningService::has_map() const {
  return world() != nullptr;
}

std::shared_ptr<const GridModel> GridPlanningService::model() const {
  const auto w = world();
  return w ? w->model : nullptr;
}

std::shared_ptr<const GridPlanningService::World> GridPlanningService::world() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return world_;
}

namespace {

// The centres of the cells within `tolerance` of `goal` where the robot's disc fits, the
// nearest first; the first found, or nothing.
std::optional<Vec2d> nearest_free_goal(const GridModel& model, Vec2d goal, double tolerance,
                                       double radius) {
  const Vec2d g = model.to_grid(goal);
  const double reach = tolerance / model.resolution + 1;
  const auto first = [](double v, int size) {
    return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(size)));
  };
  const int x0 = first(g.x - reach, model.width), x1 = first(g.x + reach, model.width);
  const int y0 = first(g.y - reach, model.height), y1 = first(g.y + reach, model.height);
  std::vector<std::pair<double, Vec2d>> candidates;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      if (model.is_blocked(x, y)) continue;
      const Vec2d centre = model.to_world({x + 0.5, y + 0.5});
      const double d = std::hypot(centre.x - goal.x, centre.y - goal.y);
      if (d <= tolerance) candidates.emplace_back(d, centre);
    }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, centre] : candidates)
    if (check_path_on_grid(model, {centre}, radius).ok) return centre;
  return std::nullopt;
}

}  // namespace

ServicePlan GridPlanningService::plan(Vec2d start, Vec2d goal, double goal_tolerance) const {
  ServicePlan out;
  std::shared_ptr<const World> w;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    w = world_;
    if (!w) {
      out.failure = PlanFailure::no_map;
      out.message = no_map_reason_;
      return out;
    }
  }
  const GridModel& model = *w->model;
  const double radius = settings_.robot_radius;
  const auto fail = [&out](PlanFailure failure, std::string message) {
    out.failure = failure;
    out.message = std::move(message);
    return out;
  };
  if (!std::isfinite(start.x) || !std::isfinite(start.y))
    return fail(PlanFailure::invalid_query, "start: the coordinates must be finite numbers");
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y))
    return fail(PlanFailure::invalid_query, "goal: the coordinates must be finite numbers");
  if (!std::isfinite(goal_tolerance) || goal_tolerance < 0)
    return fail(PlanFailure::invalid_query, "tolerance: must be a finite number >= 0 (got " +
                                                number_text(goal_tolerance) + ")");
  if (w->free_cells == 0)
    return fail(PlanFailure::no_free_cell, "the map has no free cell (all " +
                                               std::to_string(model.blocked_cells) +
                                               " cells are blocked)");
  if (!on_grid(model, start))
    return fail(PlanFailure::start_outside,
                "start " + point_text(start) + " is outside the map: " + extent_text(model));
  const GridPathCheck start_check = check_path_on_grid(model, {start}, radius);
  if (!start_check.ok)
    return fail(PlanFailure::start_blocked,
                "start " + point_text(start) + ": the robot's disc (radius " + number_text(radius) +
                    " m) is not free: " + start_check.message);
  const bool goal_on_grid = on_grid(model, goal);
  const GridPathCheck goal_check =
      goal_on_grid ? check_path_on_grid(model, {goal}, radius) : GridPathCheck{};
  if (!goal_check.ok && goal_tolerance > 0) {
    if (const std::optional<Vec2d> relaxed =
            nearest_free_goal(model, goal, goal_tolerance, radius)) {
      goal = *relaxed;
    } else {
      return fail(goal_on_grid ? PlanFailure::goal_blocked : PlanFailure::goal_outside,
                  "goal " + point_text(goal) + ": no point within the tolerance " +
                      number_text(goal_tolerance) + " m where the robot's disc (radius " +
                      number_text(radius) + " m) is free");
    }
  } else if (!goal_on_grid) {
    return fail(PlanFailure::goal_outside,
                "goal " + point_text(goal) + " is outside the map: " + extent_text(model));
  } else if (!goal_check.ok) {
    return fail(PlanFailure::goal_blocked, "goal " + point_text(goal) +
                                               ": the robot's disc (radius " + number_text(radius) +
                                               " m) is not free: " + goal_check.message);
  }
  out.goal = goal;

  const auto t = std::chrono::steady_clock::now();
  PlanOptions options;
  options.time_limit_s = settings_.time_limit_s;
  PlanResult result;
  try {
    result = w->prepared.plan(start, goal, options);
  } catch (const InvalidInput& e) {
    out.plan_ms = ms_since(t);
    return fail(PlanFailure::invalid_query, e.what());
  }
  out.reason = result.reason;
  if (!result.success()) {
    out.plan_ms = ms_since(t);
    return fail(PlanFailure::planner_failed,
                std::string(homotopath::to_string(result.reason)) + ": " + result.detail);
  }
  // The planner checked the path against its rectangles; the cells are the map.
  const GridPathCheck check = check_path_on_grid(model, result.path, radius);
  out.plan_ms = ms_since(t);
  if (!check.ok) {
    out.reason = PlanReason::collision;
    return fail(PlanFailure::planner_failed,
                "the path fails the exact check against the grid's cells: " + check.message);
  }
  out.failure = PlanFailure::none;
  out.path = std::move(result.path);
  out.length = result.length;
  out.min_clearance = check.min_clearance;
  return out;
}

}  // namespace homotopath::nav
