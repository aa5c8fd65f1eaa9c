// Internal: the last step of plan() on a grid (occupancy_grid.hpp), apart so that a
// test can give it a verdict the planner's own check would not produce.
#pragma once

#include "homotopath/occupancy_grid.hpp"

namespace homotopath::detail {

/// A success whose path failed check_path_on_grid() becomes a collision failure, with
/// the grid check's message as its detail; any other result is left as it is.
inline void reject_unless_grid_clear(PlanResult& result, const GridPathCheck& grid_check) {
  if (!result.success() || grid_check.ok) return;
  result.reason = PlanReason::collision;
  result.detail = "the path fails the exact check against the grid's cells: " + grid_check.message;
}

}  // namespace homotopath::detail
