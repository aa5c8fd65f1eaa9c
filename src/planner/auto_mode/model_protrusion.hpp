// Internal: what the entry point (planner.cpp) takes from auto mode besides
// plan_auto_mode() (planner/strategy.hpp): the rectangles' model protrusion, which sets
// the route's room. Defined in model_protrusion.cpp.
#pragma once

#include <vector>

#include "homotopath/planner.hpp"
#include "planner/deadline.hpp"

namespace homotopath {

/// The largest distance by which a rectangle's model sticks out of the inflated
/// rectangle, over all rectangles; 0 without any. Auto mode keeps its route 1.5 times
/// that far from the inflated obstacles.
/// With a deadline that passes, what it found so far.
double model_protrusion(const Problem& problem, const std::vector<ModelObstacle>& model,
                        const detail::Deadline* deadline = nullptr);

}  // namespace homotopath
