// The path followers (stub: commands are zero until the implementation lands).
#include "homotopath/drive/follower.hpp"

#include <algorithm>
#include <cmath>

namespace homotopath::drive {

const char* to_string(FollowMode mode) {
  return mode == FollowMode::smooth ? "smooth" : "rotate";
}

std::vector<SegmentDisplacement> segment_displacements(const std::vector<Vec2d>&, double) {
  return {};
}

double smooth_cross_track_bound(double path_min_clearance, double planned_robot_radius,
                                double robot_radius, double margin_fraction, double margin_min) {
  const double clearance = path_min_clearance + planned_robot_radius - robot_radius;
  return clearance - std::max(margin_fraction * clearance, margin_min);
}

RotateThenDriveFollower::RotateThenDriveFollower(const RobotLimits& limits,
                                                 const FollowerOptions& options)
    : limits_(limits), options_(options) {}
void RotateThenDriveFollower::reset(const std::vector<Vec2d>& path) {
  path_ = path;
}
VelocityCommand RotateThenDriveFollower::update(const Pose&, double) {
  return {};
}

SmoothFollower::SmoothFollower(const RobotLimits& limits, const FollowerOptions& options)
    : limits_(limits), options_(options) {}
void SmoothFollower::reset(const std::vector<Vec2d>& path) {
  path_ = path;
}
VelocityCommand SmoothFollower::update(const Pose&, double) {
  return {};
}

std::unique_ptr<PathFollower> make_follower(FollowMode mode, const RobotLimits& limits,
                                            const FollowerOptions& options) {
  if (mode == FollowMode::smooth) return std::make_unique<SmoothFollower>(limits, options);
  return std::make_unique<RotateThenDriveFollower>(limits, options);
}

}  // namespace homotopath::drive
