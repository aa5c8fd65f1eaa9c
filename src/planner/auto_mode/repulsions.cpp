// The repulsions p_i of a leg (docs/auto-mode.md, § 3). On the plane H1 = 0, eq. 30
// gives lambda = (y + m1 x) / (1 + m1), and with eqs. 12 and 13 the curve is the zero
// set of
//   g(x, y) = kappa (x - y) + omega(x, y),   kappa = (m1 - m2) / (1 + m1),
//   omega = W - Q - (1 - lambda) (W(A) - Q),
// which is linear in the p_i: "the curve passes through the route point P_i next to
// obstacle i" is one linear equation. Signs follow the side of the route each obstacle
// lies on (the paper's future work 1); the nearest obstacles' magnitudes are fitted by
// least squares, the others get a weak repulsion.
#include <algorithm>
#include <cmath>
#include <utility>

#include "planner/auto_mode/auto_planner.hpp"
#include "planner/auto_mode/dense_solver.hpp"

namespace homotopath::auto_mode {

namespace {

// The fit costs O(k^3) in the k active obstacles: it keeps the nearest ones.
constexpr std::size_t kMaxActive = 48;

// Where the route passes an obstacle: the route point next to it, the direction of the
// route's segment there, and the point of the obstacle it passes.
struct PassingPoint {
  Vec2d near;
  Vec2d direction;
  Vec2d target;
};

PassingPoint passing_point(const Leg& leg, const LegObstacle& o,
                           const NearestOnPolyline& nearest_on_route, ScratchVector<double>& slab) {
  PassingPoint at{{}, {1, 1}, o.center};
  if (o.circle) {
    at.near = nearest_on_route(o.center, at.direction);
    return at;
  }
  // The first sample of the smallest gap. Starting from the one of the smallest slab
  // gap, gap() >= the slab gap skips nearly all others.
  const Polyline& dense = leg.dense;
  o.slab_gaps(dense, slab);
  std::size_t nearest =
      static_cast<std::size_t>(std::min_element(slab.begin(), slab.end()) - slab.begin());
  double best = o.gap(dense[nearest]);
  for (std::size_t k = 0; k < dense.size(); ++k) {
    if (k == nearest || slab[k] > best) continue;
    const double g = o.gap(dense[k]);
    if (g < best || (g == best && k < nearest)) {
      best = g;
      nearest = k;
    }
  }
  at.near = dense[nearest];
  at.direction = leg.dense_direction[nearest];
  at.target = o.nearest_point(at.near);
  return at;
}

// g vanishes at A and B whatever p is: a route point there says nothing, so one within
// 0.03 of an end is replaced by the route point 0.03 along the route from it.
Vec2d away_from_leg_ends(const Leg& leg, Vec2d near) {
  const double end_gap = 0.03;
  std::size_t before_unused = 0;
  if (norm(near) < end_gap)
    return point_at_fraction(leg.route, end_gap / leg.route_length, before_unused);
  if (norm(near - kLegGoal) < end_gap)
    return point_at_fraction(leg.route, 1 - end_gap / leg.route_length, before_unused);
  return near;
}

// omega's coefficient of p_j at q (eqs. 12, 13 with A = (0, 0), B = (1, 1)):
//   1/Ob_j(q) - 1/Ob_j(B) - (1 - lambda(q)) (1/Ob_j(A) - 1/Ob_j(B)).
class OmegaCoefficients {
 public:
  OmegaCoefficients(const ScratchVector<LegObstacle>& obstacles, double m1)
      : obstacles_(obstacles), m1_(m1), inv_ob_a_(obstacles.size()), inv_ob_b_(obstacles.size()) {
    for (std::size_t j = 0; j < obstacles.size(); ++j) {
      inv_ob_a_[j] = 1 / obstacles[j].ob(kLegStart);
      inv_ob_b_[j] = 1 / obstacles[j].ob(kLegGoal);
    }
  }
  double operator()(std::size_t j, Vec2d q) const {
    const double lambda = (q.y + m1_ * q.x) / (1 + m1_);  // eq. 30
    return 1 / obstacles_[j].ob(q) - inv_ob_b_[j] - (1 - lambda) * (inv_ob_a_[j] - inv_ob_b_[j]);
  }

 private:
  const ScratchVector<LegObstacle>& obstacles_;
  const double m1_;
  ScratchVector<double> inv_ob_a_, inv_ob_b_;
};

// What every round of the fit reads.
struct RepulsionFit {
  const OmegaCoefficients& omega;
  const Polyline& samples;  // the route points of the obstacles active at the start
  // omega's coefficient of every obstacle j at every sample s, at [s * n + j].
  const ScratchVector<double>& coefficients;
  const Polyline& near;  // each obstacle's route point
  const ScratchVector<double>& sign;
  double kappa;
  std::size_t n;  // obstacles
};

// Leaves only the kMaxActive active obstacles of the smallest gaps active.
void keep_nearest_active(const ScratchVector<double>& gap, ScratchVector<char>& active) {
  ScratchVector<std::pair<double, std::size_t>> by_gap;
  for (std::size_t j = 0; j < gap.size(); ++j)
    if (active[j]) by_gap.push_back({gap[j], j});
  if (by_gap.size() > kMaxActive) {
    std::nth_element(by_gap.begin(), by_gap.begin() + kMaxActive, by_gap.end());
    for (std::size_t k = kMaxActive; k < by_gap.size(); ++k) active[by_gap[k].second] = 0;
  }
}

// The normal equations of the least squares g(P_s) = 0 over the samples, each equation
// scaled to unit size, in the repulsions of the obstacles `fitted`; the inactive
// obstacles' repulsions are known terms.
void add_normal_equations(const RepulsionFit& fit, const ScratchVector<std::size_t>& fitted,
                          const ScratchVector<char>& active,
                          const ScratchVector<double>& repulsions,
                          ScratchVector<double>& normal_matrix, ScratchVector<double>& normal_rhs,
                          ScratchVector<double>& row) {
  const std::size_t unknowns = fitted.size(), n = fit.n;
  for (std::size_t s = 0; s < fit.samples.size(); ++s) {
    const Vec2d q = fit.samples[s];
    const double* coefficients_at_q = &fit.coefficients[s * n];
    double rhs = fit.kappa * (q.y - q.x);
    for (std::size_t j = 0; j < n; ++j)
      if (!active[j]) rhs -= repulsions[j] * coefficients_at_q[j];
    double row_norm_squared = 0;
    for (std::size_t c = 0; c < unknowns; ++c) {
      row[c] = coefficients_at_q[fitted[c]];
      row_norm_squared += row[c] * row[c];
    }
    const double weight = 1 / std::sqrt(row_norm_squared + 1e-300);
    for (std::size_t r = 0; r < unknowns; ++r) {
      normal_rhs[r] += weight * weight * row[r] * rhs;
      for (std::size_t c = 0; c < unknowns; ++c)
        normal_matrix[r * unknowns + c] += weight * weight * row[r] * row[c];
    }
  }
}

// Takes the fitted repulsions of the right sign; an obstacle whose repulsion comes out
// on the wrong side is fixed at the value it would need alone to put the curve through
// its route point (never below the weak repulsion) and leaves the fit. True when all
// came out right.
bool take_fitted(const RepulsionFit& fit, const ScratchVector<std::size_t>& fitted,
                 const ScratchVector<double>& solution, ScratchVector<char>& active,
                 ScratchVector<double>& repulsions) {
  bool all_good = true;
  for (std::size_t c = 0; c < fitted.size(); ++c) {
    const std::size_t j = fitted[c];
    if (solution[c] * fit.sign[j] > 0) {
      repulsions[j] = solution[c];
      continue;
    }
    active[j] = 0;
    all_good = false;
    const Vec2d q = fit.near[j];
    const double alone = std::fabs(fit.kappa * (q.y - q.x) / fit.omega(j, q));
    if (std::isfinite(alone) && alone > std::fabs(repulsions[j]))
      repulsions[j] = fit.sign[j] * alone;
  }
  return all_good;
}

// One round of the fit over the obstacles still active, with a ridge of 1e-9 of the
// mean diagonal. True when another round is needed (a repulsion had the wrong sign).
bool fit_round(const RepulsionFit& fit, ScratchVector<char>& active,
               ScratchVector<double>& repulsions) {
  ScratchVector<std::size_t> fitted;
  for (std::size_t j = 0; j < fit.n; ++j)
    if (active[j]) fitted.push_back(j);
  const std::size_t unknowns = fitted.size();
  if (unknowns == 0) return false;
  ScratchVector<double> normal_matrix(unknowns * unknowns, 0), normal_rhs(unknowns, 0),
      row(unknowns);
  add_normal_equations(fit, fitted, active, repulsions, normal_matrix, normal_rhs, row);
  double trace = 0;
  for (std::size_t r = 0; r < unknowns; ++r) trace += normal_matrix[r * unknowns + r];
  for (std::size_t r = 0; r < unknowns; ++r)
    normal_matrix[r * unknowns + r] += 1e-9 * trace / unknowns + 1e-300;
  if (!solve_dense(normal_matrix, normal_rhs, unknowns)) {
    for (std::size_t j : fitted) active[j] = 0;
    return false;
  }
  return !take_fitted(fit, fitted, normal_rhs, active, repulsions);
}

}  // namespace

// The repulsions of a leg's obstacles: signs from the side of the route each lies on,
// magnitudes fitted so that the curve passes through the route (weak: all small).
ScratchVector<double> AutoPlanner::choose_repulsions(const Leg& leg, bool weak) const {
  const ScratchVector<LegObstacle>& obstacles = leg.obstacles;
  const double m1 = parameters_.m1, m2 = parameters_.m2;
  const double kappa = (m1 - m2) / (1 + m1);
  // The route point next to each obstacle.
  const std::size_t n = obstacles.size();
  ScratchVector<double> sign(n), repulsions(n, 0), gap(n);
  Polyline near(n);
  ScratchVector<char> active(n, 0);
  const NearestOnPolyline nearest_on_route(leg.route);
  ScratchVector<double> slab(leg.dense.size());
  for (std::size_t j = 0; j < n; ++j) {
    const LegObstacle& o = obstacles[j];
    const PassingPoint at = passing_point(leg, o, nearest_on_route, slab);
    near[j] = away_from_leg_ends(leg, at.near);
    const Vec2d along = at.direction, target = at.target;
    const double side = along.x * (target.y - near[j].y) - along.y * (target.x - near[j].x);
    // Centre on the left of the route: the curve must pass on its right (d < 0).
    const double d_required = side > 0 ? -1 : 1;
    sign[j] = (kappa > 0 ? 1 : -1) * d_required;
    gap[j] = std::max(o.gap(near[j]), 1e-9);
    // A weak repulsion: it moves the curve at the route by a twentieth of the gap
    // (at most 0.01 of the leg), enough to keep it out of the obstacle.
    const double ob_near = std::max(o.ob(near[j]), 1e-300);
    const double offset = std::min(0.05 * gap[j], 0.01) * (weak ? 0.1 : 1.0);
    repulsions[j] = sign[j] * std::fabs(kappa) * std::sqrt(2.0) * offset * ob_near;
    active[j] = !weak && gap[j] < 0.3;
  }
  if (!weak) fit_repulsions(leg, near, gap, sign, active, repulsions);
  return repulsions;
}

// Repulsions that put the curve through the route point `near` of each active obstacle
// (within 0.3 of the route, the kMaxActive nearest; `gap`: its clearance there):
// g(P_i) = 0 is linear in p, solved by least squares for at most 6 rounds. The inactive
// obstacles keep their weak repulsion.
void AutoPlanner::fit_repulsions(const Leg& leg, const Polyline& near,
                                 const ScratchVector<double>& gap,
                                 const ScratchVector<double>& sign, ScratchVector<char>& active,
                                 ScratchVector<double>& repulsions) const {
  const std::size_t n = leg.obstacles.size();
  const double m1 = parameters_.m1, m2 = parameters_.m2;
  const double kappa = (m1 - m2) / (1 + m1);
  const OmegaCoefficients omega(leg.obstacles, m1);
  keep_nearest_active(gap, active);
  Polyline samples;
  for (std::size_t j = 0; j < n; ++j)
    if (active[j]) samples.push_back(near[j]);
  // omega's coefficients of every obstacle at every sample, for all rounds of the fit.
  ScratchVector<double> coefficients(samples.size() * n);
  for (std::size_t s = 0; s < samples.size(); ++s)
    for (std::size_t j = 0; j < n; ++j) coefficients[s * n + j] = omega(j, samples[s]);
  const RepulsionFit fit{omega, samples, coefficients, near, sign, kappa, n};
  for (int round = 0; round < 6 && !samples.empty(); ++round)
    if (!fit_round(fit, active, repulsions)) break;
}

}  // namespace homotopath::auto_mode
