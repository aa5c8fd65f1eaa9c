// Internal: the auto mode behind plan() (see auto_planner.cpp).
#pragma once

#include "homotopath/planner.hpp"

namespace homotopath {

/// Fills result.path, lambda, stats, attempts, legs, reason and detail. The
/// caller has validated the problem and set result.model and normalisation, and
/// verifies the path afterwards.
/// `protrusion`: model_protrusion(problem, result.model), computed once per map.
void plan_auto(const Problem& problem, const PlannerParameters& parameters,
               const PlanOptions& options, double protrusion, PlanResult& result);

/// The largest distance by which a rectangle's model sticks out of the inflated
/// rectangle, over all rectangles; 0 without any. Auto mode keeps its route 1.5 times
/// that far from the inflated obstacles.
double model_protrusion(const Problem& problem, const std::vector<ModelObstacle>& model);

}  // namespace homotopath
