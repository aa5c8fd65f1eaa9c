// A certificate that no path exists: a closed chain of inflated obstacles (and of the
// region outside the bounds) that every path from the start to the goal must cross.
#pragma once

#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath {

/// The part of the region outside the bounds that a link of a barrier stands for.
enum class BoundsSide { none, left, bottom, right, top };
const char* to_string(BoundsSide side);

/// One link of a barrier: an inflated obstacle, or one side of the outside of the
/// bounds (x < min.x, y < min.y, x > max.x or y > max.y).
struct BarrierLink {
  long obstacle = -1;  ///< index into Problem::obstacles; -1 for a side of the bounds
  BoundsSide side = BoundsSide::none;
  /// A point strictly inside this link's shape and the next one's (the last link's
  /// next is the first): the shapes overlap there. Between two sides of the bounds it is
  /// their common corner of the bounds, and the sides meet outside it.
  Vec2d witness{};
};

/// The links in order round the cycle. The closed curve through the witnesses, turning
/// at each obstacle's centre (each piece lies inside one shape, which is convex) and
/// passing outside the bounds between sides, crosses the segment from start to goal an
/// odd number of times: it separates them, so every path from start to goal meets an
/// inflated obstacle or leaves the bounds.
using Barrier = std::vector<BarrierLink>;

/// A barrier of the problem's obstacles, inflated by its robot radius, and bounds that
/// separates start from goal, or an empty one when none was found (the free space may
/// then connect them; overlaps are strict: shapes that only touch form no link).
/// Computes in the problem's own coordinates (the planner passes its frame's).
Barrier find_barrier(const Problem& problem);

}  // namespace homotopath
