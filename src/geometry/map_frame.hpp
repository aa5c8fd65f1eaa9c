// Internal: the frame in which the planner, validation and the exact check compute.
//
// A map far from the origin, or very large or very small, is moved and scaled into a
// frame where its box is at most 2 units wide and starts near the origin: a shift by a
// multiple of a power of two 2^k >= the box's size and a scale by 2^-k. Both are exact
// for the coordinates of the box's points (the scale always; the shift except for
// coordinates far smaller than the box), so the frame's map is the same map, and every
// tolerance the code states relative to the map keeps its meaning whatever the map's
// position and size. A map near the origin and of a size between 2^-20 and 2^20 is left
// as it is (the identity frame): the usual maps plan bit for bit as they always have.
#pragma once

#include <vector>

#include "homotopath/map_frame.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::detail {

/// The map's extent (MapExtent), in one pass.
MapExtent map_extent(const Problem& problem);
/// The box of the extent with the problem's start and goal.
FrameBox box_with_endpoints(const MapExtent& extent, const Problem& problem);

/// The frame for a box of finite points within kLargestMagnitude.
MapFrame frame_for(const FrameBox& box);
/// The frame for a problem: its map box with start and goal.
MapFrame frame_for(const Problem& problem);

/// The problem in the frame (lengths scaled, angles and repulsions kept).
Problem to_frame(const Problem& problem, const MapFrame& frame);
std::vector<Vec2d> to_frame(const std::vector<Vec2d>& path, const MapFrame& frame);

/// Throws InvalidInput for a coordinate or length of the map (bounds, obstacles, robot
/// radius) beyond kLargestMagnitude, a positive length below kSmallestRelativeLength or
/// an obstacle thinner than kThinnestRelativeObstacle of the map's box. The values are already
/// known to be finite. Returns the map's extent.
MapExtent require_supported_range(const Problem& problem);
/// The start and the goal within kLargestMagnitude, and their distance and the map's
/// smallest length at least kSmallestRelativeLength, and its thinnest obstacle at least
/// kThinnestRelativeObstacle, of the box of the map, the start and the goal; returns that
/// box (frame_for() takes it).
FrameBox require_supported_query(const Problem& problem, const MapExtent& extent);

}  // namespace homotopath::detail
