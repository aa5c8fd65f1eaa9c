// Building a leg (leg.hpp): its route in the leg frame, its length budget, the obstacle
// models a curve within the budget may reach (Ob_i of eqs. 4 and 6 in the leg frame),
// and for rectangles the route samples and the models shrunk off the route.
#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/scratch_paths.hpp"
#include "planner/auto_mode/auto_planner.hpp"

namespace homotopath::auto_mode {

namespace {

// Legs on maps of more models than this take them from model_grid_.
constexpr std::size_t kScanEveryModel = 256;

// A route sample must lie outside a rectangle's model by this factor of its norm: right
// at the model the 1/R term is near-singular and throws the curve about. Smaller
// margins give longer corridor paths, larger ones lose held-out maps (docs/auto-mode.md,
// § 2).
constexpr double kModelRouteMargin = 1.25;

// Model `m` (index `index` in Problem::obstacles) in the leg's frame, or nothing when
// no curve within the leg's length budget can reach it. Every point P of the model has
// |P - A| + |P - B| >= d(A) + d(B), with d the distance to the model's disc or
// (super-ellipses) its bounding box: a long wall is left out unless it comes near the
// leg, not whenever its bounding circle does.
std::optional<LegObstacle> reachable_model(const Leg& leg, const ModelObstacle& m,
                                           std::size_t index, int eta, bool contained) {
  const LegFrame& frame = leg.frame;
  LegObstacle o;
  o.circle = m.shape == ObstacleShape::circle;
  o.index = index;
  o.holds_obstacle = o.circle || contained;
  o.center = frame.to_leg(m.center);
  o.radius = m.radius * frame.scale;
  o.alpha = m.alpha * frame.scale;
  o.beta = m.beta * frame.scale;
  const double centre_sum = norm(o.center - kLegStart) + norm(o.center - kLegGoal);
  if (o.circle) {
    if (centre_sum - 2 * o.radius > leg.length_budget) return std::nullopt;
    o.eta = eta;
    return o;
  }
  // The box's distance is at least that of its circumscribed circle: most far
  // obstacles are left out by that, before any trigonometry.
  if (centre_sum - 2 * std::hypot(o.alpha, o.beta) > leg.length_budget) return std::nullopt;
  const double psi = m.angle_deg * kPi / 180 + frame.phi;
  o.cos_psi = std::cos(psi);
  o.sin_psi = std::sin(psi);
  o.eta = eta;
  if (o.box_distance(kLegStart) + o.box_distance(kLegGoal) > leg.length_budget) return std::nullopt;
  return o;
}

// Route samples at most 0.02 apart, for the obstacles that are not circles: for a wall,
// the route point nearest to its centre is not the one nearest to it.
void sample_route_densely(Leg& leg) {
  const Polyline& route = leg.route;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const Vec2d u = route[i], d = route[i + 1] - u;
    const int pieces = std::max(1, static_cast<int>(std::ceil(norm(d) / 0.02)));
    for (int k = 0; k <= pieces; ++k) {
      leg.dense.push_back({u.x + d.x * k / pieces, u.y + d.y * k / pieces});
      leg.dense_direction.push_back(d);
    }
  }
}

// The route keeps out of the true obstacles, not always out of the models: a
// super-ellipse's corners stick out of a rounded rectangle, and in a narrow gap its
// model can close the gap the route takes. Such a model would stop the curve, so the
// leg shrinks it (both semi-axes by one factor) until every route sample lies outside
// it by kModelRouteMargin (the exact check still sees the rectangle).
void shrink_models_on_route(Leg& leg) {
  const Polyline& dense = leg.dense;
  ScratchVector<double> bound(dense.size());
  for (LegObstacle& o : leg.obstacles) {
    if (o.circle) continue;
    // N, the super-ellipse's norm of the point: scaling the semi-axes by s divides N
    // by s. Starting from the sample of the smallest bound, the bound skips nearly all
    // others.
    o.norm_squared_bounds(dense, bound);
    const std::size_t first =
        static_cast<std::size_t>(std::min_element(bound.begin(), bound.end()) - bound.begin());
    double smallest = o.norm_squared(dense[first]);
    for (std::size_t k = 0; k < dense.size(); ++k)
      if (bound[k] < smallest) smallest = std::min(smallest, o.norm_squared(dense[k]));
    const double norm_min = std::sqrt(std::max(smallest, 0.0));
    if (norm_min > kModelRouteMargin) continue;
    const double shrink = norm_min / kModelRouteMargin;
    o.alpha *= shrink;
    o.beta *= shrink;
    o.holds_obstacle = false;
  }
}

}  // namespace

// The leg from route.front() to route.back() in its frame, with the models it needs.
// `detour`: the longest curve accepted, as a multiple of the route's length. A leg
// found to have more than `most_obstacles` is returned as soon as that is known,
// unfinished (it is to be split, not traced).
Leg AutoPlanner::make_leg(const Polyline& route, double detour, std::size_t most_obstacles) const {
  Leg leg(route.front(), route.back());
  leg.route.reserve(route.size());
  for (const Vec2d& q : route) leg.route.push_back(leg.frame.to_leg(q));
  leg.route_length = path_length(leg.route);
  // The trace stops once the curve is longer than this, so it stays inside the
  // ellipse |P - A| + |P - B| <= budget: obstacles wholly outside it can neither be
  // hit nor matter much, and are left out of the leg's field (the leg is checked
  // against every obstacle anyway).
  leg.length_budget = detour * leg.route_length + 0.01;
  if (!add_leg_obstacles(leg, most_obstacles)) return leg;
  const ScratchVector<LegObstacle>& obstacles = leg.obstacles;
  if (std::any_of(obstacles.begin(), obstacles.end(),
                  [](const LegObstacle& o) { return !o.circle; })) {
    sample_route_densely(leg);
    shrink_models_on_route(leg);
  }
  return leg;
}

bool AutoPlanner::add_leg_obstacles(Leg& leg, std::size_t most_obstacles) const {
  const int eta = parameters_.resolved_eta();
  const bool contained = parameters_.rectangle_model == RectangleModel::contain;
  const bool gridded = model_.size() > kScanEveryModel;
  // The ellipse's length sum in world units (with a rounding margin).
  if (gridded) leg_candidates(leg.a, leg.b, leg.length_budget / leg.frame.scale * (1 + 1e-9));
  const std::size_t candidates = gridded ? model_candidates_.size() : model_.size();
  leg.obstacles.reserve(candidates);
  for (std::size_t candidate = 0; candidate < candidates; ++candidate) {
    const std::size_t i = gridded ? model_candidates_[candidate] : candidate;
    const std::optional<LegObstacle> o = reachable_model(leg, model_[i], i, eta, contained);
    if (!o) continue;
    leg.obstacles.push_back(*o);
    if (leg.obstacles.size() > most_obstacles) return false;
  }
  return true;
}

void AutoPlanner::leg_candidates(Vec2d a, Vec2d b, double reach) const {
  // On a large map a leg takes its obstacles from a grid of the models' holding boxes
  // (world units), made for the first leg, rather than from a scan of them all.
  if (model_boxes_.empty()) {
    model_boxes_.reserve(model_.size());
    AxisBox extent;
    for (const ModelObstacle& m : model_) {
      const double r = m.shape == ObstacleShape::circle ? m.radius : std::hypot(m.alpha, m.beta);
      model_boxes_.push_back({{m.center.x - r, m.center.y - r}, {m.center.x + r, m.center.y + r}});
      extent.include(model_boxes_.back());
    }
    model_grid_ = BoxGrid(model_boxes_, extent, 1.0, 1024);
  }
  model_candidates_.clear();
  // A point P with |P - a| + |P - b| <= reach is within reach / 2 of the midpoint; a
  // model whose holding disc (c, r) the leg keeps passes |c - a| + |c - b| - 2 r <= reach,
  // so it lies within reach / 2 + r of it and its box meets the query box.
  const Vec2d middle = (a + b) * 0.5;
  const double half = 0.5 * reach;
  const AxisBox query{{middle.x - half, middle.y - half}, {middle.x + half, middle.y + half}};
  model_grid_.for_each_in_box(query, [&](std::uint32_t k) {
    const AxisBox& box = model_boxes_[k];
    if (!(box.hi.x < query.lo.x || query.hi.x < box.lo.x || box.hi.y < query.lo.y ||
          query.hi.y < box.lo.y))
      model_candidates_.push_back(k);
  });
  std::sort(model_candidates_.begin(), model_candidates_.end());
}

}  // namespace homotopath::auto_mode
