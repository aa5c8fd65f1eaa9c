// Internal: the obstacle models within a plan's time budget (obstacle_models.cpp).
#pragma once

#include <vector>

#include "homotopath/planner.hpp"
#include "planner/deadline.hpp"

namespace homotopath::detail {

/// The models of a problem's obstacles, or those of its first obstacles when the budget
/// ran out while building them (`complete` = false).
struct ObstacleModels {
  std::vector<ModelObstacle> models;
  bool complete = true;
};

/// obstacle_models(problem, parameters) while `deadline` has not passed.
ObstacleModels obstacle_models_within(const Problem& problem, const PlannerParameters& parameters,
                                      const Deadline& deadline);

}  // namespace homotopath::detail
