// Auto mode: EHPPM without hand-set parameters.
//
// 1. A global route: the exact shortest path among the obstacles inflated by the
//    robot radius (shortest_path.hpp; none means no path exists), its points moved
//    away from the obstacles where there is room (route_clearance.hpp).
// 2. Each leg of the route is traced as one EHPPM homotopy curve in a frame where
//    the leg runs from (0, 0) to (1, 1) (leg.hpp). The repulsions are chosen so that
//    the curve passes through the route's points next to the obstacles: on the plane
//    H1 = 0 the curve is the zero set of
//      g(x, y) = kappa (x - y) + omega(x, y),   kappa = (m1 - m2) / (1 + m1),
//      omega = W - Q - (1 - lambda(x, y)) (W(A) - Q),
//    (eqs. 12, 13 and 30 with A = 0, 0, B = (1, 1)), and omega is linear in the
//    repulsions p_i, so "the curve passes through P_i" is one linear equation per
//    obstacle (repulsions.cpp). Signs follow the side on which the route passes each
//    obstacle (the paper's future work 1). A rectangle model the route passes through
//    (it sticks out of the rectangle) shrinks for that leg.
// 3. The tracker uses adaptive step control (it never jumps over an obstacle;
//    leg_tracking.cpp).
// 4. A route that bends is first split at its corner (the vertex farthest from its
//    chord). A leg that fails is split at the middle of its route (an intermediate
//    target) and both halves are traced again, within the time budget
//    (route_tracing.cpp). Where two legs meet, a Bezier blend replaces the corner
//    (blends.cpp).
// 5. If a leg still fails: once more along the shortest route that keeps a
//    clearance everywhere, when that route is not much longer.
//
// This file holds the planner's construction and the strategy's entry point; the
// member functions are in the files of their job (auto_planner.hpp).
#include "planner/auto_mode/auto_planner.hpp"

#include "planner/strategy.hpp"

namespace homotopath {

namespace auto_mode {

AutoPlanner::AutoPlanner(const detail::PlanContext& context, PlanResult& result)
    : problem_(context.problem),
      parameters_(context.parameters),
      options_(context.options),
      model_protrusion_(context.model_protrusion),
      model_(context.model),
      normalisation_(context.normalisation),
      result_(result),
      begin_(Clock::now()),
      deadline_(context.deadline),
      leg_tracker_options_(leg_tracker_options(context.parameters)) {}

detail::NearPathChecks& AutoPlanner::near_path() const {
  if (!near_path_) near_path_.emplace(problem_);
  return *near_path_;
}

}  // namespace auto_mode

namespace detail {

void plan_auto_mode(const PlanContext& context, PlanResult& result) {
  auto_mode::AutoPlanner planner(context, result);
  planner.run();
}

}  // namespace detail

}  // namespace homotopath
