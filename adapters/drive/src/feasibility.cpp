// path_feasibility(): the path's vertex curvature and what the limits make of it (the
// paper's future work 2: can a real robot follow the path?).
#include <algorithm>
#include <cmath>

#include "homotopath/drive/drive.hpp"

namespace homotopath::drive {

PathFeasibility path_feasibility(const std::vector<Vec2d>& path, const RobotLimits& limits,
                                 double tube) {
  validate_limits(limits);
  if (std::isnan(tube)) throw InvalidInput("tube", "must be a number");
  const std::vector<SegmentDisplacement> segments = segment_displacements(path, 0);
  PathFeasibility result;
  result.min_radius_at_full_speed = limits.max_linear_speed / limits.max_angular_speed;
  result.smooth = tube > 0;
  result.smooth_corner_speed = tube > 0 ? limits.max_linear_speed : 0;
  for (std::size_t i = 1; i < segments.size(); ++i) {
    const double turn = std::abs(segments[i].d_ang);
    const double shorter = std::min(segments[i - 1].d_lin, segments[i].d_lin);
    const double curvature = turn / shorter;
    if (curvature > result.max_curvature) {
      result.max_curvature = curvature;
      result.max_curvature_vertex = segments[i - 1].to_vertex;
    }
    result.max_turning_angle = std::max(result.max_turning_angle, turn);
    if (turn == 0 || !(tube > 0)) continue;
    if (turn >= kPi * (1 - 1e-12)) {  // a reversal: no fillet, only a turn in place
      result.smooth = false;
      result.smooth_corner_speed = 0;
      continue;
    }
    // The largest fillet arc inside the tube, R (1 - cos(turn / 2)) <= tube, whose tangent
    // points, R tan(turn / 2) from the vertex, lie within the halves of both segments.
    const double s = std::sin(0.25 * turn);
    const double by_tube = tube / (2 * s * s);
    const double by_segments = 0.5 * shorter / std::tan(0.5 * turn);
    const double radius = std::min(by_tube, by_segments);
    result.smooth_corner_speed =
        std::min(result.smooth_corner_speed,
                 std::min(limits.max_linear_speed, limits.max_angular_speed * radius));
  }
  return result;
}

}  // namespace homotopath::drive
