// Blends where two legs meet. Each leg's curve leaves and reaches its targets in the
// direction its own field gives, so consecutive legs meet at their shared target with a
// corner. smooth_join() replaces it with a cubic Bezier curve tangent to both legs (G1),
// kept only when it passes the exact check (docs/auto-mode.md, § 6).
#include <algorithm>
#include <cmath>

#include "geometry/scratch_paths.hpp"
#include "planner/auto_mode/auto_planner.hpp"

namespace homotopath::auto_mode {

namespace {

// The blend's sizes tried, each arm half the last.
constexpr int kBlendTries = 6;

// The point at arc length `along` from the start of a polyline (clamped to its length),
// the index of the vertex before it and the unit direction of its segment.
Vec2d point_along(const Polyline& line, double along, std::size_t& before, Vec2d& direction) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2d d = line[i + 1] - line[i];
    const double l = norm(d);
    if (!(l > 0)) continue;
    direction = d * (1 / l);
    before = i;
    if (along <= l || i + 2 == line.size()) return line[i] + d * (std::min(along, l) / l);
    along -= l;
  }
  before = 0;
  return line.front();
}

// The cubic Bezier curve from a, arriving there in the unit direction `arrive`, to b,
// leaving in `leave`, with its inner control points a third of the chord along those
// tangents. Its points are about `spacing` apart (the legs' own spacing; `arm` is the
// distance of a and b from the target), and at least one per 5 degrees of the blend's
// turn, so that no corner is left at its points (the join included). Empty when a and
// b coincide.
Polyline cubic_blend(Vec2d a, Vec2d arrive, Vec2d b, Vec2d leave, double arm, double spacing) {
  Polyline curve;
  const double chord = norm(b - a);
  if (!(chord > 0)) return curve;
  const Vec2d c1 = a + arrive * (chord / 3), c2 = b - leave * (chord / 3);
  const double turn_deg = std::acos(std::clamp(dot(arrive, leave), -1.0, 1.0)) * 180 / kPi;
  const int pieces =
      std::clamp(static_cast<int>(std::ceil(std::max(2 * arm / spacing, turn_deg / 5))), 4, 64);
  curve.reserve(static_cast<std::size_t>(pieces) + 1);
  for (int k = 0; k <= pieces; ++k) {
    const double t = static_cast<double>(k) / pieces, u = 1 - t;
    curve.push_back(a * (u * u * u) + c1 * (3 * u * u * t) + c2 * (3 * u * t * t) +
                    b * (t * t * t));
  }
  return curve;
}

// Puts the blend in place of the corner. The first leg keeps its points before a (the
// `back_index`-th segment from its end), then the blend's first half, with lambda rising
// to 1 at the blend's middle; the second starts there at lambda 0, and goes on after b
// (in its `ahead_index`-th segment).
void splice_blend(LegOutcome& before, LegOutcome& after, const Polyline& curve,
                  std::size_t back_index, std::size_t ahead_index) {
  const std::size_t keep_before = before.path.size() - 1 - back_index;  // points before a
  const std::size_t middle = curve.size() / 2;
  const double lambda_a = before.lambda[keep_before - 1];
  const double lambda_b = after.lambda[ahead_index + 1];
  before.path.resize(keep_before);
  before.lambda.resize(keep_before);
  for (std::size_t k = 0; k <= middle; ++k) {
    before.path.push_back(curve[k]);
    before.lambda.push_back(lambda_a + (1 - lambda_a) * static_cast<double>(k) / middle);
  }
  const std::size_t rest_size = curve.size() - middle + after.path.size() - ahead_index - 1;
  Polyline rest;
  rest.reserve(rest_size);
  rest.insert(rest.end(), curve.begin() + static_cast<long>(middle), curve.end());
  ScratchVector<double> rest_lambda;
  rest_lambda.reserve(rest_size);
  for (std::size_t k = middle; k < curve.size(); ++k)
    rest_lambda.push_back(lambda_b * static_cast<double>(k - middle) /
                          static_cast<double>(curve.size() - 1 - middle));
  rest.insert(rest.end(), after.path.begin() + static_cast<long>(ahead_index) + 1,
              after.path.end());
  rest_lambda.insert(rest_lambda.end(), after.lambda.begin() + static_cast<long>(ahead_index) + 1,
                     after.lambda.end());
  after.path = std::move(rest);
  after.lambda = std::move(rest_lambda);
}

}  // namespace

// The blend runs from the point `arm` before the shared target on the first leg to the
// point `arm` after it on the second; the arm starts at a quarter of the shorter leg and
// halves while the blend fails the exact check (kBlendTries sizes in all); when none
// passes, the corner stays. The blend passes beside the target, not through it; its
// middle point is where the first leg's lambda ends at 1 and the second's begins at 0.
void AutoPlanner::smooth_join(LegOutcome& before, LegOutcome& after) const {
  Polyline reversed(before.path.rbegin(), before.path.rend());
  const double before_length = path_length(before.path);
  double arm = 0.25 * std::min(before_length, path_length(after.path));
  if (!(arm > 0)) return;
  // The legs' own spacing: the blend gets points about as far apart.
  const double spacing = std::max(before_length / static_cast<double>(before.path.size()), 1e-12);
  for (int attempt = 0; attempt < kBlendTries; ++attempt, arm /= 2) {
    std::size_t back_index = 0, ahead_index = 0;
    Vec2d back_direction{}, ahead_direction{};
    const Vec2d a = point_along(reversed, arm, back_index, back_direction);
    const Vec2d b = point_along(after.path, arm, ahead_index, ahead_direction);
    const Vec2d arrive = back_direction * -1.0;  // the first leg's direction at a
    const Polyline curve = cubic_blend(a, arrive, b, ahead_direction, arm, spacing);
    if (curve.empty()) return;
    if (!near_path().path_is_clear(curve)) continue;
    splice_blend(before, after, curve, back_index, ahead_index);
    return;
  }
}

}  // namespace homotopath::auto_mode
