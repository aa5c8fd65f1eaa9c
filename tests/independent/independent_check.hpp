// An independent verifier of paths for the tests, written from the definitions and
// sharing no code with src/: it uses problem.hpp and point.hpp for the data types only.
//
// Definitions it checks:
//  - a circle obstacle (centre c, radius R) blocks every point closer than R + r to c,
//    r the robot radius;
//  - a rectangle of full size (w, h) rotated counter-clockwise by angle_deg about its
//    centre blocks every point closer than r to it (a rounded rectangle);
//  - a path begins at start and ends at goal (exactly, unless a tolerance is given),
//    every vertex is finite and, when the problem has bounds, inside them.
//
// Arithmetic: long double, in coordinates relative to the obstacle's centre, scaled by
// a power of two (exact) so that the largest length of a segment-obstacle pair is
// about 1: nothing squares a huge coordinate. Each margin (distance minus r) comes
// with an error bound, kRelativeErrorBound times that largest length M; a margin
// within the bound of 0 is `too_close_to_call`.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath::independent {

/// The error bound of a computed margin, relative to the pair's largest length M
/// (the distance of a segment end from the obstacle's centre, its radius or half
/// sizes, the robot radius). The computation takes a few dozen roundings of relative
/// size LDBL_EPSILON / 2 on quantities of size at most about 2 M, and the angle's
/// conversion to radians costs a few more (times at most pi); 256 LDBL_EPSILON
/// covers them with a wide factor (2.8e-17 with x87 long double, 5.7e-14 where
/// long double is double).
long double relative_error_bound();

enum class Verdict {
  clear,              ///< the margin exceeds its error bound: certainly free
  collides,           ///< the margin is below minus its error bound: certainly blocked
  too_close_to_call,  ///< |margin| within the error bound
};
const char* to_string(Verdict verdict);

/// One segment against one obstacle.
struct SegmentMargin {
  /// Signed distance from the segment to the true (uninflated) shape: the distance
  /// when they are apart, minus the depth of the segment's deepest point when it
  /// enters the shape. World units.
  long double signed_distance = 0;
  long double margin = 0;       ///< signed_distance - robot radius
  long double error_bound = 0;  ///< |computed margin - true margin| <= error_bound
  Verdict verdict = Verdict::too_close_to_call;
};

/// Segment [a, b] (a == b: a point) against `obstacle` for a robot of `robot_radius`.
SegmentMargin segment_margin(Vec2d a, Vec2d b, const Obstacle& obstacle, double robot_radius);

struct PathVerdict {
  bool nonempty = false;
  bool finite = false;           ///< every vertex finite
  bool starts_at_start = false;  ///< within the tolerance given
  bool ends_at_goal = false;
  bool inside_bounds = false;             ///< every vertex (or no bounds)
  Verdict obstacles = Verdict::collides;  ///< the worst verdict over all pairs
  long double min_margin = 0;             ///< smallest margin found (+inf: none)
  std::size_t worst_segment = 0;          ///< where min_margin is
  long worst_obstacle = -1;               ///< -1 without obstacles
  std::size_t pairs_checked = 0;          ///< pairs not culled
  std::string message;                    ///< the first thing that failed
  /// Every condition holds and every segment-obstacle pair is certainly clear.
  bool valid() const {
    return nonempty && finite && starts_at_start && ends_at_goal && inside_bounds &&
           obstacles == Verdict::clear;
  }
};

struct VerifyOptions {
  /// World units; 0: the path's ends must equal start and goal exactly.
  double endpoint_tolerance = 0;
  /// Skip pairs whose bounding boxes are far apart (they are certainly clear); off,
  /// every pair is computed and min_margin is the true minimum over the whole path.
  bool cull = true;
};

/// The verdict on `path` for `problem`.
PathVerdict verify_path(const Problem& problem, const std::vector<Vec2d>& path,
                        const VerifyOptions& options = {});

}  // namespace homotopath::independent
