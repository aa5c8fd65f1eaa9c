// Internal: the seam between plan()'s entry point (planner.cpp) and the two ways of
// tracing a curve, paper mode (paper_mode.cpp) and auto mode (auto_mode/).
//
// The entry point validates the problem, moves it into its frame (map_frame.hpp),
// builds the obstacle models and the normalisation, and hands a strategy a
// PlanContext. The strategy traces and writes the curve into a PlanResult; the entry
// point then maps the result back to the world and runs the exact check on it.
#pragma once

#include <vector>

#include "homotopath/planner.hpp"
#include "planner/deadline.hpp"

namespace homotopath::detail {

/// What a strategy is given. Everything is read-only and outlives the call.
struct PlanContext {
  const Problem& problem;  ///< validated, in the plan's frame
  const PlannerParameters& parameters;
  const PlanOptions& options;
  const Deadline& deadline;
  const std::vector<ModelObstacle>& model;  ///< obstacle_models(problem, parameters)
  const Normalisation& normalisation;       ///< normalisation_for(problem)
  /// Auto mode: model_protrusion(problem, model); unused by paper mode.
  double model_protrusion = 0;
};

/// The strategies. Each writes the result's path (in the frame, start .. goal when it
/// reaches the goal), lambda, reason, detail and stats (adding its phases to
/// stats.phases); auto mode also attempts, legs and, with no_path_exists, the barrier.
/// Neither touches the result's model, normalisation or parameters, nor checks the path.
void plan_paper_mode(const PlanContext& context, PlanResult& result);
void plan_auto_mode(const PlanContext& context, PlanResult& result);

}  // namespace homotopath::detail
