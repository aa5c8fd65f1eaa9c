// Internal: the auto mode behind plan() (see auto_planner.cpp).
#pragma once

#include "homotopath/planner.hpp"

namespace homotopath {

/// Fills result.path, lambda, stats, attempts, legs, reason and detail. The
/// caller has validated the problem and set result.model and normalisation, and
/// verifies the path afterwards.
void plan_auto(const Problem& problem, const PlannerParameters& parameters,
               const PlanOptions& options, PlanResult& result);

}  // namespace homotopath
