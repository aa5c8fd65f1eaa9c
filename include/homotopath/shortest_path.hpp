// The exact Euclidean shortest path of a disc robot among circles and rotated
// rectangles: a tangent visibility graph searched with A*. It is the reference that
// decides whether a map is solvable and the optimum path lengths are measured against.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath {

struct ShortestPathOptions {
  /// Inflate every obstacle by this much more than the robot radius (world units, >= 0).
  double extra_clearance = 0;
  /// Discretisation of the arcs in ShortestPath::polyline (at least one piece per
  /// quarter turn whatever the value).
  std::size_t arc_points_per_radian = 16;
  /// Search among a growing set of obstacles (those the straight segment enters, then
  /// those each round's path enters) instead of all of them at once. The answer is the
  /// same, exactly: a path among some obstacles that none of the others blocks is
  /// shortest among all. false builds the graph over every obstacle (for comparison).
  bool incremental = true;
  /// Pair a disc only with the discs it may see: those met ring by ring about it until
  /// the obstacles met cast shadows over every tangent line that could reach the rest
  /// (a disc held in an obstacle blocks the lines through it), and skip a tangent in such
  /// a shadow without a collision test. The graph is the same, exactly; false pairs
  /// every disc with every other (for comparison).
  bool shadow_pruning = true;
  /// A* weight on the straight-line distance to the goal: 1 gives the shortest path;
  /// w > 1 one at most w times as long, found with fewer nodes expanded.
  double heuristic_weight = 1;
  /// The search gives up once this time has passed (ShortestPath::timed_out); the
  /// default is no limit.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();

  /// Asked with the clock: true ends the search as the deadline does (timed_out).
  std::function<bool()> should_stop;
  bool deadline_passed() const {
    return (deadline != std::chrono::steady_clock::time_point::max() &&
            std::chrono::steady_clock::now() > deadline) ||
           (should_stop && should_stop());
  }
};

struct ShortestPath {
  bool exists = false;
  /// The search ran out of time (ShortestPathOptions::deadline) before it knew: `exists`
  /// is false and says nothing then.
  bool timed_out = false;
  /// Exact length of the path of `vertices` with its arcs; +infinity without a path.
  double length = std::numeric_limits<double>::infinity();
  /// start..goal, for pictures and for seeding planners. Each arc is replaced by the
  /// polygon circumscribed about it, and every point except start and goal is moved
  /// outwards by a safety margin of 4e-9 of the map size: every piece of the polyline
  /// stays outside the inflated obstacles, so check_path() accepts it, except where the
  /// path touches a second obstacle within the tolerance (a gap exactly as wide as the
  /// robot, or a tangent that grazes a third obstacle): the polyline may lie up to the
  /// margin inside that one there. Its vertices lie up to R (1 / cos(d/2) - 1) + margin
  /// outside the exact arcs (d: the angle of one piece).
  std::vector<Vec2d> polyline;
  /// start, the exact turning points (tangent points and arc ends, on the inflated
  /// boundaries), goal.
  std::vector<Vec2d> vertices;
  /// The graph is built as the A* search reaches it: a circle's common tangents and arcs
  /// are made when the search first arrives on that circle, and a tangent segment is
  /// made only if it is free when made. The graph is kept from round to round (points
  /// and segments that a new obstacle covers are dropped, arcs are rebuilt, a segment
  /// is checked against the obstacles added since when the search would improve a node
  /// through it); the counts are of everything all rounds built: tangent points of free
  /// segments, inside the bounds when made...
  std::size_t graph_nodes = 0;
  /// ...and arcs plus tangent segments between such points (checked or not).
  std::size_t graph_edges = 0;
  /// Segment collision checks of all rounds: every tangent segment when made, and again
  /// against the obstacles added since when a later round needs it.
  std::size_t segments_checked = 0;
  /// Searches run (ShortestPathOptions::incremental) and obstacles in the last one. A map
  /// of more than 5000 obstacles is searched in one round over all of them, each disc's
  /// blocked arcs worked out when the search first reaches it (most discs of such a map
  /// lie where the search never goes).
  std::size_t rounds = 0;
  std::size_t obstacles_used = 0;
};

/// The shortest path for the disc robot of problem.robot_radius: obstacles are inflated
/// by robot_radius + extra_clearance (a rectangle becomes a rounded rectangle) and the
/// robot's centre stays inside the bounds. Touching an inflated obstacle is allowed
/// within a tolerance of 1e-9 of the map size (the larger side of the box holding
/// start, goal, bounds and inflated obstacles). `exists` is false when the free space
/// does not connect start and goal, and when start or goal lies inside an inflated
/// obstacle or outside the bounds. Throws InvalidInput for a negative or non-finite
/// extra_clearance or a heuristic_weight below 1. A map far from the origin or far
/// from unit size is searched in plan()'s frame (moved and scaled by powers of two) and
/// the answer mapped back; where the map is smaller than about 10^-7 of its distance
/// from the origin, the polyline's margin is below the coordinates' rounding and
/// check_path() may refuse it by that rounding. Thread-safe. The search's big arrays
/// are kept from one call to the next in a small process-wide pool (4 sets of up to
/// 2^16 graph nodes' and 2^13 built discs' worth; none from a map of more than 5000
/// obstacles), so replanning, on any thread, allocates next to nothing; the first calls
/// pay for them.
ShortestPath shortest_path(const Problem& problem, const ShortestPathOptions& options = {});

}  // namespace homotopath
