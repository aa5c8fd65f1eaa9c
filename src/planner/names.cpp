// The names of the planner's enums as the file formats and messages write them, and the
// plan's reason for each way a trace ends.
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath {

const char* to_string(ObstacleShape shape) {
  return shape == ObstacleShape::circle ? "circle" : "rectangle";
}

const char* to_string(RectangleModel model) {
  return model == RectangleModel::contain ? "contain" : "paper";
}

const char* to_string(PlannerMode mode) {
  return mode == PlannerMode::automatic ? "auto" : "paper";
}

const char* to_string(PlanReason reason) {
  switch (reason) {
    case PlanReason::goal_reached: return "goal_reached";
    case PlanReason::corrector_failed: return "corrector_failed";
    case PlanReason::max_steps: return "max_steps";
    case PlanReason::left_workspace: return "left_workspace";
    case PlanReason::closed_curve: return "closed_curve";
    case PlanReason::collision: return "collision";
    case PlanReason::singular_point: return "singular_point";
    case PlanReason::time_limit: return "time_limit";
    case PlanReason::start_inside_model: return "start_inside_model";
    case PlanReason::goal_inside_model: return "goal_inside_model";
    case PlanReason::step_size_too_small: return "step_size_too_small";
    case PlanReason::no_path_exists: return "no_path_exists";
  }
  return "unknown";
}

PlanReason reason_for(TrackStatus status) {
  switch (status) {
    case TrackStatus::success: return PlanReason::goal_reached;
    case TrackStatus::corrector_failed: return PlanReason::corrector_failed;
    case TrackStatus::max_steps: return PlanReason::max_steps;
    case TrackStatus::left_workspace: return PlanReason::left_workspace;
    case TrackStatus::closed_curve: return PlanReason::closed_curve;
    case TrackStatus::collision: return PlanReason::collision;
    case TrackStatus::singular_point: return PlanReason::singular_point;
    case TrackStatus::step_size_too_small: return PlanReason::step_size_too_small;
    case TrackStatus::time_limit:
    case TrackStatus::tracking: break;
  }
  return PlanReason::time_limit;
}

}  // namespace homotopath
