// drive() (stub until the implementation lands).
#include "homotopath/drive/drive.hpp"

namespace homotopath::drive {

TrajectoryCheck check_trajectory(const Problem&, const std::vector<Vec2d>&,
                                 const std::vector<double>&, double, const GridModel*) {
  return {};
}
double segment_cross_track_bound(const std::vector<Vec2d>&, Vec2d, Vec2d) {
  return 0;
}
double cross_track_distance(const std::vector<Vec2d>&, Vec2d) {
  return 0;
}
DriveResult drive(const Problem&, const std::vector<Vec2d>&, double, const RobotLimits&, FollowMode,
                  const DriveOptions&) {
  return {};
}
DriveResult drive(const Problem&, const PlanResult&, const RobotLimits&, FollowMode,
                  const DriveOptions&) {
  return {};
}

}  // namespace homotopath::drive
