// path_feasibility() (stub until the implementation lands).
#include "homotopath/drive/drive.hpp"

namespace homotopath::drive {

PathFeasibility path_feasibility(const std::vector<Vec2d>&, const RobotLimits&, double) {
  return {};
}

}  // namespace homotopath::drive
