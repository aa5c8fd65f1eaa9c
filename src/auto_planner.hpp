// Internal: the auto mode behind plan() (see auto_planner.cpp).
#pragma once

#include "deadline.hpp"
#include "homotopath/planner.hpp"

namespace homotopath {

/// Fills result.path, lambda, stats, attempts, legs, reason and detail. The
/// caller has validated the problem and set result.model and normalisation, and
/// verifies the path afterwards.
/// `protrusion`: model_protrusion(problem, result.model), computed once per map. Every
/// phase stops at the deadline (reason time_limit, the phase named in the detail) and
/// adds its time to result.stats.phases.
void plan_auto(const Problem& problem, const PlannerParameters& parameters,
               const PlanOptions& options, double protrusion, const detail::Deadline& deadline,
               PlanResult& result);

/// The largest distance by which a rectangle's model sticks out of the inflated
/// rectangle, over all rectangles; 0 without any. Auto mode keeps its route 1.5 times
/// that far from the inflated obstacles.
/// With a deadline that passes, what it found so far.
double model_protrusion(const Problem& problem, const std::vector<ModelObstacle>& model,
                        const detail::Deadline* deadline = nullptr);

}  // namespace homotopath
