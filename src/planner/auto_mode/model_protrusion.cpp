// model_protrusion() (model_protrusion.hpp): how far the rectangles' containing
// super-ellipses (eq. 6 with the containing semi-axes) stick out of the inflated
// rectangles, measured at 64 boundary points of each model.
#include "planner/auto_mode/model_protrusion.hpp"

#include <algorithm>
#include <cmath>

#include "homotopath/path_check.hpp"

namespace homotopath {

double model_protrusion(const Problem& problem, const std::vector<ModelObstacle>& model,
                        const detail::Deadline* deadline) {
  const detail::Deadline none;
  detail::DeadlinePoll poll(deadline ? *deadline : none, 64);
  // The 64 boundary points of the unit super-ellipse (for one eta at a time: every
  // rectangle of a plan has the same). The model and the rectangle are both symmetric
  // about the rectangle's axes, so the 17 points of one quadrant (k = 0..16) give the
  // same largest distance as all 64 (up to rounding).
  constexpr int kPoints = 64, kQuadrant = kPoints / 4 + 1;
  double unit_u[kQuadrant], unit_v[kQuadrant];
  int table_eta = 0;
  double most = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const ModelObstacle& m = model[i];
    if (m.shape != ObstacleShape::rectangle) continue;
    if (poll.passed()) break;
    if (m.eta != table_eta) {
      table_eta = m.eta;
      for (int k = 0; k < kQuadrant; ++k) {
        const double t = 2 * kPi * k / kPoints, cos_t = std::cos(t), sin_t = std::sin(t);
        unit_u[k] = std::copysign(std::pow(std::fabs(cos_t), 1.0 / m.eta), cos_t);
        unit_v[k] = std::copysign(std::pow(std::fabs(sin_t), 1.0 / m.eta), sin_t);
      }
    }
    const PreparedObstacle rectangle(problem.obstacles[i]);
    const double psi = m.angle_deg * kPi / 180, cos_psi = std::cos(psi), sin_psi = std::sin(psi);
    for (int k = 0; k < kQuadrant; ++k) {
      const double u = m.alpha * unit_u[k], v = m.beta * unit_v[k];
      const Vec2d q{m.center.x + u * cos_psi - v * sin_psi, m.center.y + u * sin_psi + v * cos_psi};
      most = std::max(most, point_distance(q, rectangle) - problem.robot_radius);
    }
  }
  return most;
}

}  // namespace homotopath
