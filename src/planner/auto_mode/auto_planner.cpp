// Auto mode: EHPPM without hand-set parameters.
//
// 1. A global route: the exact shortest path among the obstacles inflated by the
//    robot radius (shortest_path.hpp; none means no path exists), its points moved
//    away from the obstacles where there is room (route_clearance.hpp).
// 2. Each leg of the route is traced as one EHPPM homotopy curve in a frame where
//    the leg runs from (0, 0) to (1, 1). The repulsions are chosen so that the
//    curve passes through the route's points next to the obstacles: on the plane
//    H1 = 0 the curve is the zero set of
//      g(x, y) = kappa (x - y) + omega(x, y),   kappa = (m1 - m2) / (1 + m1),
//      omega = W - Q - (1 - lambda(x, y)) (W(A) - Q),
//    (eqs. 12, 13 and 30 with A = 0, 0, B = (1, 1)), and omega is linear in the
//    repulsions p_i, so "the curve passes through P_i" is one linear equation per
//    obstacle. Signs follow the side on which the route passes each obstacle
//    (the paper's future work 1). A rectangle model the route passes through
//    (it sticks out of the rectangle) shrinks for that leg.
// 3. The tracker uses adaptive step control (it never jumps over an obstacle).
// 4. A route that bends is first split at its corner (the vertex farthest from its
//    chord). A leg that fails is split at the middle of its route (an intermediate
//    target) and both halves are traced again, within the time budget.
// 5. If a leg still fails: once more along the shortest route that keeps a
//    clearance everywhere, when that route is not much longer.
#include "planner/auto_mode/auto_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/super_ellipse_math.hpp"
#include "geometry/box_grid.hpp"
#include "geometry/path_check_near.hpp"
#include "homotopath/barrier.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/trace.hpp"
#include "planner/auto_mode/route_clearance.hpp"
#include "planner/strategy.hpp"
#include "scratch/scratch_paths.hpp"

namespace homotopath {

namespace {

// A plan's working containers live in its scratch arena (scratch_memory.hpp).
using detail::ScratchVector;
using Polyline = ScratchVector<Vec2d>;

using Clock = std::chrono::steady_clock;

// The leg frame: a -> (0, 0), b -> (1, 1), a rotation and a uniform scale.
struct LegFrame {
  Vec2d origin{};
  double cos_phi = 1, sin_phi = 0, scale = 1, phi = 0;

  LegFrame(Vec2d a, Vec2d b) : origin(a) {
    const Vec2d d = b - a;
    phi = kPi / 4 - std::atan2(d.y, d.x);
    cos_phi = std::cos(phi);
    sin_phi = std::sin(phi);
    scale = std::sqrt(2.0) / norm(d);
  }
  Vec2d to_leg(Vec2d p) const {
    const Vec2d d = p - origin;
    return {(cos_phi * d.x - sin_phi * d.y) * scale, (sin_phi * d.x + cos_phi * d.y) * scale};
  }
  Vec2d to_world(Vec2d q) const {
    const double x = q.x / scale, y = q.y / scale;
    return {origin.x + cos_phi * x + sin_phi * y, origin.y - sin_phi * x + cos_phi * y};
  }
};

// The nearest point of a polyline to p, and the direction of its segment. Runs of
// kRun segments have bounding boxes: a run whose box is farther than the best point
// so far is skipped (the answer is that of a scan of every segment).
class NearestOnPolyline {
 public:
  explicit NearestOnPolyline(const Polyline& line) : line_(line) {
    for (std::size_t i = 0; i + 1 < line.size(); i += kRun) {
      Vec2d lo = line[i], hi = line[i];
      for (std::size_t k = i + 1; k <= std::min(i + kRun, line.size() - 1); ++k) {
        lo = {std::min(lo.x, line[k].x), std::min(lo.y, line[k].y)};
        hi = {std::max(hi.x, line[k].x), std::max(hi.y, line[k].y)};
      }
      runs_.push_back({lo, hi});
    }
  }

  Vec2d operator()(Vec2d p, Vec2d& direction) const {
    Vec2d best = line_.front();
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const Vec2d lo = runs_[r].first, hi = runs_[r].second;
      const double bx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
      const double by = std::max({lo.y - p.y, 0.0, p.y - hi.y});
      if (bx * bx + by * by > best_d) continue;
      const std::size_t end = std::min(r * kRun + kRun, line_.size() - 1);
      for (std::size_t i = r * kRun; i < end; ++i) {
        const Vec2d a = line_[i], ab = line_[i + 1] - a;
        const double l2 = ab.x * ab.x + ab.y * ab.y;
        double t = l2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / l2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        const Vec2d q{a.x + t * ab.x, a.y + t * ab.y};
        const double d = dot(p - q, p - q);  // squared: the same nearest point, no root
        if (d < best_d) {
          best_d = d;
          best = q;
          direction = ab;
        }
      }
    }
    return best;
  }

 private:
  static constexpr std::size_t kRun = 8;
  const Polyline& line_;
  ScratchVector<std::pair<Vec2d, Vec2d>> runs_;  // bounding boxes (lo, hi)
};

// The point at a fraction of the polyline's arc length, and the index of the
// vertex before it.
Vec2d point_at_fraction(const Polyline& line, double fraction, std::size_t& before) {
  double want = path_length(line) * fraction;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double l = norm(line[i + 1] - line[i]);
    if (want <= l || i + 2 == line.size()) {
      const double t = l > 0 ? std::clamp(want / l, 0.0, 1.0) : 0;
      before = i;
      return {line[i].x + t * (line[i + 1].x - line[i].x),
              line[i].y + t * (line[i + 1].y - line[i].y)};
    }
    want -= l;
  }
  before = 0;
  return line.front();
}

// The index of the polyline's inner vertex farthest from its chord (Douglas-Peucker's
// split point) when that is more than a tenth of the chord from it and within the
// middle 70 % of the polyline's length; else 0.
std::size_t farthest_from_chord(const Polyline& line) {
  const Vec2d a = line.front(), ab = line.back() - a;
  const double chord = norm(ab);
  const double total = path_length(line);
  double farthest = 0.1 * chord, along = 0, farthest_along = 0;
  std::size_t index = 0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    along += norm(line[i] - line[i - 1]);
    const Vec2d ap = line[i] - a;
    const double d = chord > 0 ? std::fabs(ab.x * ap.y - ab.y * ap.x) / chord : norm(ap);
    if (d > farthest) {
      farthest = d;
      index = i;
      farthest_along = along;
    }
  }
  return farthest_along > 0.15 * total && farthest_along < 0.85 * total ? index : 0;
}

// Obstacle models in a leg frame (value of Ob_i and the data to build the field).
struct LegObstacle {
  bool circle = true;
  // The model holds the inflated obstacle (a circle, or a containing super-ellipse
  // not shrunk for the leg): a curve that keeps out of it keeps out of the obstacle.
  bool holds_obstacle = true;
  std::size_t index = 0;  // in Problem::obstacles
  Vec2d c{};
  double radius = 0, alpha = 0, beta = 0;
  // The super-ellipse's rotation in the leg frame (its angle plus the frame's), as a
  // cosine and sine: these run for every route sample.
  double cos_psi = 1, sin_psi = 0;
  int eta = 2;
  double ob(Vec2d p) const {
    if (circle) {
      const double dx = p.x - c.x, dy = p.y - c.y;
      return dx * dx + dy * dy - radius * radius;
    }
    // The rational super-ellipse R = (S - 1) / B, as the leg's field uses it.
    const Vec2d s = scaled(p);
    return RationalSuperEllipse<double>(s.x, s.y, eta).value();
  }
  // N^2 for a super-ellipse, N = S^(1/(2 eta)) its norm of p (1 on the boundary).
  double norm_squared(Vec2d p) const {
    const Vec2d s = scaled(p);
    double u_odd, u_even, v_odd, v_even;
    odd_even_powers(s.x, eta, u_odd, u_even);
    odd_even_powers(s.y, eta, v_odd, v_even);
    return nth_root(u_even + v_even, eta);
  }
  // p in the super-ellipse's frame over its semi-axes: eq. 6's (u/alpha, v/beta).
  Vec2d scaled(Vec2d p) const {
    const double dx = p.x - c.x, dy = p.y - c.y;
    return {(dx * cos_psi + dy * sin_psi) / alpha, (-dx * sin_psi + dy * cos_psi) / beta};
  }
  // The point of the bounding box (super-ellipse) or circle nearest to p.
  Vec2d nearest_point(Vec2d p) const {
    const double dx = p.x - c.x, dy = p.y - c.y;
    if (circle) {
      const double d = std::max(std::hypot(dx, dy), 1e-300);
      return {c.x + dx * radius / d, c.y + dy * radius / d};
    }
    const double cs = cos_psi, sn = sin_psi;
    const double u = std::clamp(dx * cs + dy * sn, -alpha, alpha);
    const double v = std::clamp(-dx * sn + dy * cs, -beta, beta);
    return {c.x + u * cs - v * sn, c.y + u * sn + v * cs};
  }
  // The distance from p to the super-ellipse's bounding box (0 inside).
  double box_distance(Vec2d p) const {
    const double dx = p.x - c.x, dy = p.y - c.y;
    const double u = std::max(std::fabs(dx * cos_psi + dy * sin_psi) - alpha, 0.0);
    const double v = std::max(std::fabs(-dx * sin_psi + dy * cos_psi) - beta, 0.0);
    return std::hypot(u, v);
  }
  // f(|u|, |v|) at each point, u and v its coordinates in the obstacle's frame: a loop
  // without branches over all the points, which vectorises.
  template <class F>
  void at_points(const Polyline& points, ScratchVector<double>& out, F f) const {
    const Vec2d* __restrict q = points.data();
    double* __restrict o = out.data();
    const double cx = c.x, cy = c.y, cs = cos_psi, sn = sin_psi;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double dx = q[k].x - cx, dy = q[k].y - cy;
      o[k] = f(std::fabs(dx * cs + dy * sn), std::fabs(-dx * sn + dy * cs));
    }
  }
  // A lower bound of gap() for super-ellipses at each point, cheap: the larger of the
  // distances beyond the box's two slabs (negative inside them).
  void slab_gaps(const Polyline& points, ScratchVector<double>& out) const {
    at_points(points, out, [a = alpha, b = beta](double u, double v) {
      const double gu = u - a, gv = v - b;
      return gu < gv ? gv : gu;  // std::max(gu, gv)
    });
  }
  // A lower bound of norm_squared() at each point: the squared larger normalised
  // coordinate (the super-ellipse's norm is at least the largest coordinate).
  void norm_squared_bounds(const Polyline& points, ScratchVector<double>& out) const {
    at_points(points, out, [a = alpha, b = beta](double u, double v) {
      const double su = u / a, sv = v / b;
      const double m = su < sv ? sv : su;  // std::max(su, sv)
      return m * m;
    });
  }
  // Distance-like clearance (lower bound for circles, box distance for super-ellipses).
  double gap(Vec2d p) const {
    const double dx = p.x - c.x, dy = p.y - c.y;
    if (circle) return std::hypot(dx, dy) - radius;
    const double u = std::fabs(dx * cos_psi + dy * sin_psi) - alpha;
    const double v = std::fabs(-dx * sin_psi + dy * cos_psi) - beta;
    // The box distance, or where it is too small (inside the box, near a rounded
    // corner) the distance the norm N implies for a circle of the smaller semi-axis.
    const double n2 = norm_squared(p);
    if (n2 <= 1) return std::max(u, v);
    const double box = std::hypot(std::max(u, 0.0), std::max(v, 0.0));
    return std::max(box, std::min(alpha, beta) * (std::sqrt(n2) - 1));
  }
};

// Gaussian elimination with partial pivoting; false when singular.
bool solve_dense(ScratchVector<double>& m, ScratchVector<double>& rhs, std::size_t n) {
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t piv = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::fabs(m[r * n + col]) > std::fabs(m[piv * n + col])) piv = r;
    if (!(std::fabs(m[piv * n + col]) > 1e-300)) return false;
    if (piv != col) {
      for (std::size_t k = 0; k < n; ++k) std::swap(m[col * n + k], m[piv * n + k]);
      std::swap(rhs[col], rhs[piv]);
    }
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = m[r * n + col] / m[col * n + col];
      if (f == 0) continue;
      for (std::size_t k = col; k < n; ++k) m[r * n + k] -= f * m[col * n + k];
      rhs[r] -= f * rhs[col];
    }
  }
  for (std::size_t i = n; i-- > 0;) {
    double s = rhs[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= m[i * n + k] * rhs[k];
    rhs[i] = s / m[i * n + i];
    if (!std::isfinite(rhs[i])) return false;
  }
  return true;
}

// A route sample must lie outside a rectangle's model by this factor of its norm: right
// at the model the 1/R term is near-singular and throws the curve about (1.02 gave
// longer paths on the corridor maps than 1.25; 1.5 and 2 lost held-out maps).
constexpr double kModelRouteMargin = 1.25;

// The leg frame's start and goal.
constexpr Vec2d kLegStart{0, 0}, kLegGoal{1, 1};

// A leg of the route in its frame.
struct Leg {
  Vec2d a, b;  // world
  LegFrame frame;
  Polyline route;  // leg frame, kLegStart .. kLegGoal
  double route_length = 0;
  double length_budget = 0;  // the longest curve traced
  long max_steps = 20000;    // the most tracking steps
  ScratchVector<LegObstacle> obstacles;
  // Route samples at most 0.02 apart and their segments' directions (with rectangles).
  Polyline dense, dense_direction;

  Leg(Vec2d from, Vec2d to) : a(from), b(to), frame(from, to) {}
};

struct LegOutcome {
  TrackStatus status = TrackStatus::tracking;
  Polyline path;  // world units, a .. b
  ScratchVector<double> lambda;
  PlanStats stats;
};

class AutoPlanner {
 public:
  AutoPlanner(const detail::PlanContext& context, PlanResult& r)
      : problem_(context.problem),
        params_(context.parameters),
        options_(context.options),
        model_protrusion_(context.model_protrusion),
        model_(context.model),
        normalisation_(context.normalisation),
        result_(r),
        begin_(Clock::now()),
        deadline_(context.deadline),
        leg_tracker_options_(leg_tracker_options(context.parameters)) {}

  void run();

 private:
  // A second route is tried only when it is at most this much longer than the
  // shortest path.
  static constexpr double kSecondRouteLength = 1.25;
  // A leg with more obstacles than this within its length budget is split before it
  // is traced: such legs often fail (on the suites 3 of 76 legs above 64 obstacles
  // reached their target, 13 of 35 with 41-50), a failed leg costs most of the time
  // on crowded maps, and the fit is cubic in the obstacles. Against 64, 24 took the
  // 181-200-circle maps from 1.47 to 1.41 ms (held-out: 1.50 to 1.08 ms). Against 24,
  // 8 gave shorter paths with smaller turns on every suite, every suite's p95 time
  // down, the same maps solved (held-out too): docs/auto-mode.md, § 5.
  static constexpr std::size_t kMaxLegObstacles = 8;
  // A traced point whose chord turns more than this (degrees) from the last chord is
  // tried again at half the radius (TrackerOptions::max_turn_deg). With the largest
  // radius below, 15 gave smaller turns than 30 with a radius of 0.05 (p95 of each
  // path's largest turn 28.3 -> 14.9 degrees) in fewer steps (docs/auto-mode.md, § 4,
  // "Why 0.2 and 15°").
  static constexpr double kMaxTurnDeg = 15;
  // The largest sphere radius in the leg frame (the leg is sqrt 2 long): the turn
  // limit and the clearance bound shorten the chords where the curve bends or nears
  // an obstacle, so straight stretches take a few long chords.
  static constexpr double kMaxRadius = 0.2;
  // A leg's trace stops after this many steps (most take 15-40) when there is a
  // fallback, a split or for a straight stretch the weak field: a curve that creeps
  // along an obstacle at a tiny radius costs more than the fallback (paper-random-099:
  // a straight leg of 1362 steps; docs/auto-mode.md, § 5, "Step cap").
  static constexpr long kStepsBeforeFallback = 400;
  // A leg whose route is this many times as long as its chord is split before it is
  // traced, as it would be after failing: over the 1280 suite and held-out maps such
  // legs reached their target in 28 of 757 attempts, and their failures took a tenth
  // of all tracking steps (docs/auto-mode.md, § 5).
  static constexpr double kMostRouteDetour = 1.5;

  // Legs on maps of more models than this take them from model_grid_.
  static constexpr std::size_t kScanEveryModel = 256;

  bool out_of_time() const { return deadline_.passed(); }
  // The models a leg's ellipse of foci a and b (world) and length sum `reach` may
  // touch, ascending (model_candidates_), when the map has a grid.
  void leg_candidates(Vec2d a, Vec2d b, double reach) const;
  bool trace_route(const std::vector<Vec2d>& route, const std::string& what);
  LegOutcome trace_leg(const Leg& leg, bool weak) const;
  Leg make_leg(const Polyline& route, double detour,
               std::size_t most_obstacles = std::numeric_limits<std::size_t>::max()) const;
  ScratchVector<double> choose_repulsions(const Leg& leg, bool weak) const;
  void fit_repulsions(const Leg& leg, const Polyline& near, const ScratchVector<double>& gap,
                      const ScratchVector<double>& sign, ScratchVector<char>& active,
                      ScratchVector<double>& p) const;
  // The tracker's options of every leg: adaptive step control with the chord rule.
  static TrackerOptions<double> leg_tracker_options(const PlannerParameters& k);
  LegOutcome track_leg(const Leg& leg, const ScratchVector<double>& p) const;
  void note(const std::string& what, PlanReason reason, const PlanStats& s);
  void smooth_join(LegOutcome& before, LegOutcome& after) const;

  const Problem& problem_;
  const PlannerParameters& params_;
  const PlanOptions& options_;
  const double model_protrusion_;
  const std::vector<ModelObstacle>& model_;
  const Normalisation& normalisation_;
  PlanResult& result_;
  Clock::time_point begin_;
  const detail::Deadline& deadline_;
  const TrackerOptions<double> leg_tracker_options_;
  // The legs' and joins' collision tests among the obstacles near them (a large map).
  detail::NearPathChecks& near_path() const;
  mutable std::optional<detail::NearPathChecks> near_path_;
  mutable BoxGrid model_grid_;
  mutable ScratchVector<AxisBox> model_boxes_;
  mutable ScratchVector<std::uint32_t> model_candidates_;
};

detail::NearPathChecks& AutoPlanner::near_path() const {
  if (!near_path_) near_path_.emplace(problem_);
  return *near_path_;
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

void AutoPlanner::note(const std::string& what, PlanReason reason, const PlanStats& s) {
  PlanAttempt a;
  a.what = what;
  a.reason = reason;
  a.steps = s.steps;
  a.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - begin_).count();
  result_.attempts.push_back(a);
}

// The leg from route.front() to route.back() in its frame, with the models it needs.
// `detour`: the longest curve accepted, as a multiple of the route's length. A leg
// found to have more than `most_obstacles` is returned as soon as that is known,
// unfinished (it is to be split, not traced).
Leg AutoPlanner::make_leg(const Polyline& route, double detour, std::size_t most_obstacles) const {
  Leg leg(route.front(), route.back());
  const LegFrame& frame = leg.frame;
  const int eta = params_.resolved_eta();
  // Route and models in the leg frame.
  Polyline& leg_route = leg.route;
  leg_route.reserve(route.size());
  for (const Vec2d& q : route) leg_route.push_back(frame.to_leg(q));
  leg.route_length = path_length(leg_route);
  // The trace stops once the curve is longer than this, so it stays inside the
  // ellipse |P - A| + |P - B| <= budget: obstacles wholly outside it can neither be
  // hit nor matter much, and are left out of the leg's field (the leg is checked
  // against every obstacle anyway).
  leg.length_budget = detour * leg.route_length + 0.01;
  ScratchVector<LegObstacle>& obs = leg.obstacles;
  const bool contained = params_.rectangle_model == RectangleModel::contain;
  const bool gridded = model_.size() > kScanEveryModel;
  // The ellipse's length sum in world units (with a rounding margin).
  if (gridded) leg_candidates(leg.a, leg.b, leg.length_budget / frame.scale * (1 + 1e-9));
  const std::size_t candidates = gridded ? model_candidates_.size() : model_.size();
  obs.reserve(candidates);
  for (std::size_t candidate = 0; candidate < candidates; ++candidate) {
    const std::size_t i = gridded ? model_candidates_[candidate] : candidate;
    const ModelObstacle& m = model_[i];
    LegObstacle o;
    o.circle = m.shape == ObstacleShape::circle;
    o.index = i;
    o.holds_obstacle = o.circle || contained;
    o.c = frame.to_leg(m.center);
    o.radius = m.radius * frame.scale;
    o.alpha = m.alpha * frame.scale;
    o.beta = m.beta * frame.scale;
    // Every point P of the model has |P - A| + |P - B| >= d(A) + d(B), with d the
    // distance to the model's disc or (super-ellipses) its bounding box: a long wall
    // is left out unless it comes near the leg, not whenever its bounding circle does.
    if (o.circle) {
      if (norm(o.c - kLegStart) + norm(o.c - kLegGoal) - 2 * o.radius > leg.length_budget) continue;
      o.eta = eta;
      obs.push_back(o);
    } else {
      // The box's distance is at least that of its circumscribed circle: most far
      // obstacles are left out by that, before any trigonometry.
      if (norm(o.c - kLegStart) + norm(o.c - kLegGoal) - 2 * std::hypot(o.alpha, o.beta) >
          leg.length_budget)
        continue;
      const double psi = m.angle_deg * kPi / 180 + frame.phi;
      o.cos_psi = std::cos(psi);
      o.sin_psi = std::sin(psi);
      o.eta = eta;
      if (o.box_distance(kLegStart) + o.box_distance(kLegGoal) > leg.length_budget) continue;
      obs.push_back(o);
    }
    if (obs.size() > most_obstacles) return leg;
  }
  // Route samples at most 0.02 apart, for the obstacles that are not circles:
  // for a wall, the route point nearest to its centre is not the one nearest to it.
  Polyline& dense = leg.dense;
  Polyline& dense_dir = leg.dense_direction;
  if (std::any_of(obs.begin(), obs.end(), [](const LegObstacle& o) { return !o.circle; })) {
    for (std::size_t i = 0; i + 1 < leg_route.size(); ++i) {
      const Vec2d u = leg_route[i], d = leg_route[i + 1] - u;
      const int pieces = std::max(1, static_cast<int>(std::ceil(norm(d) / 0.02)));
      for (int k = 0; k <= pieces; ++k) {
        dense.push_back({u.x + d.x * k / pieces, u.y + d.y * k / pieces});
        dense_dir.push_back(d);
      }
    }
    // The route keeps out of the true obstacles, not always out of the models: a
    // super-ellipse's corners stick out of a rounded rectangle, and in a narrow gap
    // its model can close the gap the route takes. Such a model would stop the
    // curve, so the leg shrinks it (both semi-axes by one factor) until every route
    // sample lies outside it by kModelRouteMargin (the exact check still sees the
    // rectangle).
    ScratchVector<double> bound(dense.size());
    for (LegObstacle& o : obs) {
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
      const double s = norm_min / kModelRouteMargin;
      o.alpha *= s;
      o.beta *= s;
      o.holds_obstacle = false;
    }
  }
  return leg;
}

// The repulsions of a leg's obstacles: signs from the side of the route each lies on,
// magnitudes fitted so that the curve passes through the route (weak: all small).
ScratchVector<double> AutoPlanner::choose_repulsions(const Leg& leg, bool weak) const {
  const ScratchVector<LegObstacle>& obs = leg.obstacles;
  const Polyline& leg_route = leg.route;
  const Polyline& dense = leg.dense;
  const Polyline& dense_dir = leg.dense_direction;
  const double route_length = leg.route_length;
  const double m1 = params_.m1, m2 = params_.m2;
  const double kappa = (m1 - m2) / (1 + m1);
  // The route point next to each obstacle.
  const std::size_t n = obs.size();
  ScratchVector<double> sign(n), p(n, 0), gap(n);
  Polyline near(n);
  ScratchVector<char> active(n, 0);
  std::size_t before_unused = 0;
  const NearestOnPolyline nearest_on_route(leg_route);
  ScratchVector<double> slab(dense.size());
  for (std::size_t j = 0; j < n; ++j) {
    double dx = 1, dy = 1;
    Vec2d target = obs[j].c;  // the point of the obstacle the route passes
    if (obs[j].circle) {
      Vec2d direction{dx, dy};
      near[j] = nearest_on_route(obs[j].c, direction);
      dx = direction.x;
      dy = direction.y;
    } else {
      // The first sample of the smallest gap. Starting from the one of the smallest
      // slab gap, gap() >= the slab gap skips nearly all others.
      obs[j].slab_gaps(dense, slab);
      std::size_t nearest =
          static_cast<std::size_t>(std::min_element(slab.begin(), slab.end()) - slab.begin());
      double best = obs[j].gap(dense[nearest]);
      for (std::size_t k = 0; k < dense.size(); ++k) {
        if (k == nearest || slab[k] > best) continue;
        const double g = obs[j].gap(dense[k]);
        if (g < best || (g == best && k < nearest)) {
          best = g;
          nearest = k;
        }
      }
      near[j] = dense[nearest];
      dx = dense_dir[nearest].x;
      dy = dense_dir[nearest].y;
      target = obs[j].nearest_point(near[j]);
    }
    // g vanishes at A and B whatever p is: a route point there says nothing.
    const double end_gap = 0.03;
    if (norm(near[j]) < end_gap)
      near[j] = point_at_fraction(leg_route, end_gap / route_length, before_unused);
    else if (norm(near[j] - kLegGoal) < end_gap)
      near[j] = point_at_fraction(leg_route, 1 - end_gap / route_length, before_unused);
    const double cr = dx * (target.y - near[j].y) - dy * (target.x - near[j].x);
    // Centre on the left of the route: the curve must pass on its right (d < 0).
    const double d_required = cr > 0 ? -1 : 1;
    sign[j] = (kappa > 0 ? 1 : -1) * d_required;
    gap[j] = std::max(obs[j].gap(near[j]), 1e-9);
    // A weak repulsion: it moves the curve at the route by a twentieth of the gap
    // (at most 0.01 of the leg), enough to keep it out of the obstacle.
    const double ob_near = std::max(obs[j].ob(near[j]), 1e-300);
    const double offset = std::min(0.05 * gap[j], 0.01) * (weak ? 0.1 : 1.0);
    p[j] = sign[j] * std::fabs(kappa) * std::sqrt(2.0) * offset * ob_near;
    active[j] = !weak && gap[j] < 0.3;
  }
  if (!weak) fit_repulsions(leg, near, gap, sign, active, p);
  return p;
}

// Repulsions that put the curve through the route point `near` of each active
// obstacle (README.md, "Auto mode", step 3; `gap`: its clearance there); the others
// keep p.
void AutoPlanner::fit_repulsions(const Leg& leg, const Polyline& near,
                                 const ScratchVector<double>& gap,
                                 const ScratchVector<double>& sign, ScratchVector<char>& active,
                                 ScratchVector<double>& p) const {
  const ScratchVector<LegObstacle>& obs = leg.obstacles;
  const std::size_t n = obs.size();
  const double m1 = params_.m1, m2 = params_.m2;
  const double kappa = (m1 - m2) / (1 + m1);
  ScratchVector<double> inv_ob_a(n), inv_ob_b(n);
  for (std::size_t j = 0; j < n; ++j) {
    inv_ob_a[j] = 1 / obs[j].ob(kLegStart);
    inv_ob_b[j] = 1 / obs[j].ob(kLegGoal);
  }
  // omega's coefficient of p_j at q (eqs. 12, 13 with A = (0, 0), B = (1, 1)).
  const auto phi = [&](std::size_t j, Vec2d q) {
    const double lam = (q.y + m1 * q.x) / (1 + m1);
    return 1 / obs[j].ob(q) - inv_ob_b[j] - (1 - lam) * (inv_ob_a[j] - inv_ob_b[j]);
  };
  // The fit below costs O(k^3) in the k active obstacles: keep the nearest ones.
  constexpr std::size_t kMaxActive = 48;
  {
    ScratchVector<std::pair<double, std::size_t>> by_gap;
    for (std::size_t j = 0; j < n; ++j)
      if (active[j]) by_gap.push_back({gap[j], j});
    if (by_gap.size() > kMaxActive) {
      std::nth_element(by_gap.begin(), by_gap.begin() + kMaxActive, by_gap.end());
      for (std::size_t k = kMaxActive; k < by_gap.size(); ++k) active[by_gap[k].second] = 0;
    }
  }
  // Repulsions that put the curve through the route point next to each active
  // obstacle: g(P_i) = 0 is linear in p (least squares, each equation scaled to
  // unit size); the inactive obstacles keep their weak repulsion.
  Polyline samples;
  for (std::size_t j = 0; j < n; ++j)
    if (active[j]) samples.push_back(near[j]);
  // phi of every obstacle at every sample, for all rounds of the fit.
  ScratchVector<double> phi_at(samples.size() * n);
  for (std::size_t s = 0; s < samples.size(); ++s)
    for (std::size_t j = 0; j < n; ++j) phi_at[s * n + j] = phi(j, samples[s]);
  for (int round = 0; round < 6 && !samples.empty(); ++round) {
    ScratchVector<std::size_t> idx;
    for (std::size_t j = 0; j < n; ++j)
      if (active[j]) idx.push_back(j);
    const std::size_t na = idx.size();
    if (na == 0) break;
    ScratchVector<double> ata(na * na, 0), atb(na, 0), row(na);
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const Vec2d q = samples[s];
      const double* phi_q = &phi_at[s * n];
      double rhs = kappa * (q.y - q.x);
      for (std::size_t j = 0; j < n; ++j)
        if (!active[j]) rhs -= p[j] * phi_q[j];
      double size = 0;
      for (std::size_t c = 0; c < na; ++c) {
        row[c] = phi_q[idx[c]];
        size += row[c] * row[c];
      }
      const double w = 1 / std::sqrt(size + 1e-300);
      for (std::size_t r = 0; r < na; ++r) {
        atb[r] += w * w * row[r] * rhs;
        for (std::size_t c = 0; c < na; ++c) ata[r * na + c] += w * w * row[r] * row[c];
      }
    }
    double trace = 0;
    for (std::size_t r = 0; r < na; ++r) trace += ata[r * na + r];
    for (std::size_t r = 0; r < na; ++r) ata[r * na + r] += 1e-9 * trace / na + 1e-300;
    if (!solve_dense(ata, atb, na)) {
      for (std::size_t j : idx) active[j] = 0;
      break;
    }
    bool all_good = true;
    for (std::size_t c = 0; c < na; ++c) {
      const std::size_t j = idx[c];
      if (atb[c] * sign[j] > 0) {
        p[j] = atb[c];
      } else {
        // The wrong side: fix this one at the value it would need alone to put the
        // curve through its route point (never below the weak repulsion).
        active[j] = 0;
        all_good = false;
        const Vec2d q = near[j];
        const double alone = std::fabs(kappa * (q.y - q.x) / phi(j, q));
        if (std::isfinite(alone) && alone > std::fabs(p[j])) p[j] = sign[j] * alone;
      }
    }
    if (all_good) break;
  }
}

// Adaptive steps with the chord rule, the turn limit and a corrector that gives up
// early, at auto mode's own values; of the parameters only r0, theta (eq. 34), the
// reversal angle (eq. 28) and the step budget.
TrackerOptions<double> AutoPlanner::leg_tracker_options(const PlannerParameters& k) {
  TrackerOptions<double> to;
  to.step_control = StepControl::adaptive;
  to.r0 = k.r0;
  to.r_max = kMaxRadius;
  // A curve that needs steps below 1e-4 of the leg hugs an obstacle: splitting
  // the leg is cheaper than following it.
  to.r_min = 1e-4;
  to.clearance_fraction = 0.9;
  // The chord rule: along walls chords of up to 1.8 times the clearance instead of 0.9
  // (1.0 gained nothing, 1.8 no more than 1.4: docs/auto-mode.md, § 4).
  to.chord_reach = 1.4;
  to.max_turn_deg = kMaxTurnDeg;
  // A point within 1e-4 leg lengths of the curve, and within 1 % of its sphere's
  // radius so that chord directions stay true for the turn limit (1e-4 alone let the
  // largest turn reach 61 degrees), is far closer than a path needs; against 1e-6,
  // rooms 0.080 -> 0.074 ms with the chord rule (docs/auto-mode.md, § 4).
  to.tolerance = 1e-4;
  to.relative_tolerance = 1e-2;
  to.max_newton = 8;
  // Give up on a corrector run that stops contracting, and on an iterate whose chord
  // already turns half as much again as the limit allows: with the tracker's bent retry,
  // the rooms' Newton updates 10278 -> 7797 (on the root-form model) with the same paths'
  // quality (docs/auto-mode.md, § 4).
  to.newton_contraction = 0.5;
  to.early_turn_factor = 1.5;
  to.rotation_deg = k.rotation_deg;
  to.reversal_angle_deg = k.reversal_angle_deg;
  to.max_steps = k.max_steps;
  return to;
}

// Traces the leg's homotopy curve with repulsions p.
LegOutcome AutoPlanner::track_leg(const Leg& leg, const ScratchVector<double>& p) const {
  const ScratchVector<LegObstacle>& obs = leg.obstacles;
  const LegFrame& frame = leg.frame;
  const std::size_t n = obs.size();
  std::size_t circles = 0;
  for (const LegObstacle& o : obs) circles += o.circle;
  const int eta = params_.resolved_eta();
  // Build the leg's field and trace.
  ObstacleStore<double> store(circles, n - circles);
  ObstacleField<double> field = store.field(eta);
  field.set_rational_super_ellipses(true);
  for (std::size_t j = 0; j < n; ++j) {
    if (obs[j].circle)
      field.add_circle(obs[j].c.x, obs[j].c.y, obs[j].radius, p[j]);
    else
      field.add_super_ellipse(obs[j].c.x, obs[j].c.y, obs[j].alpha, obs[j].beta, obs[j].cos_psi,
                              obs[j].sin_psi, p[j]);
  }
  const HomotopySystem<double> system(field, kLegStart, kLegGoal, params_.m1, params_.m2);
  Workspace<double> ws;
  if (problem_.bounds) {
    const Bounds& bd = *problem_.bounds;
    const Vec2d corners[4] = {bd.min, {bd.max.x, bd.min.y}, bd.max, {bd.min.x, bd.max.y}};
    ws = {1e300, 1e300, -1e300, -1e300};
    for (const Vec2d& c : corners) {
      const Vec2d q = frame.to_leg(c);
      ws = {std::min(ws.x_min, q.x), std::min(ws.y_min, q.y), std::max(ws.x_max, q.x),
            std::max(ws.y_max, q.y)};
    }
  }
  // The obstacles whose models do not hold them: each chord is checked against their
  // true shapes as it is accepted, so that a curve that cuts one stops there rather
  // than at B (paper-indoor-2: at chord 9 of 55). The others cannot be cut: the
  // chord rule keeps the chords off their models (the whole leg is checked anyway).
  ScratchVector<PreparedObstacle> unheld;
  for (const LegObstacle& o : obs)
    if (!o.holds_obstacle) unheld.emplace_back(problem_.obstacles[o.index]);
  LegOutcome out;
  // Most legs take 15-40 points: room for that many, and more as needed.
  out.path.reserve(64);
  out.lambda.reserve(64);
  SphereTracker<double> tracker(system, leg_tracker_options_, ws);
  out.path.push_back(leg.a);
  out.lambda.push_back(0);
  // A curve that wanders off the route is not wanted: stop it once its polyline is
  // certain to end longer than `detour` times the route (or after leg.max_steps): the
  // rest is at least as long as the straight line to B. The last chord counts too:
  // that gives shorter paths and stops such curves earlier (docs/auto-mode.md, § 5,
  // "Length budget").
  double traced = 0;
  Vec2d last{0, 0};
  const auto over_budget = [&] {
    return traced + norm(kLegGoal - last) > leg.length_budget ||
           tracker.state().steps >= leg.max_steps;
  };
  TrackStatus status = tracker.state().status;
  if (status == TrackStatus::tracking && over_budget()) {
    status = TrackStatus::max_steps;
  } else {
    status = trace(
        tracker, 32, [&] { return out_of_time(); },
        [&](const StepRecord<double>& rec, TrackStatus after) {
          if (options_.on_step) options_.on_step(rec);
          if (rec.accepted) {
            const Point3<double>& q = tracker.state().point;
            traced += norm(Vec2d{q.x, q.y} - last);
            last = {q.x, q.y};
            const Vec2d from = out.path.back(),
                        to_point = after == TrackStatus::success ? leg.b : frame.to_world(last);
            out.path.push_back(to_point);
            out.lambda.push_back(q.lambda);
            for (const PreparedObstacle& u : unheld)
              if (segment_within(from, to_point, u, problem_.robot_radius))
                after = TrackStatus::collision;
          }
          if (after == TrackStatus::tracking && over_budget()) after = TrackStatus::max_steps;
          return after;
        });
  }
  const TrackerState<double>& s = tracker.state();
  out.status = status;
  out.stats.steps = s.steps;
  out.stats.newton_iterations = s.newton_iterations;
  out.stats.reversals = s.reversals;
  out.stats.rotations = s.rotations;
  return out;
}

LegOutcome AutoPlanner::trace_leg(const Leg& leg, bool weak) const {
  return track_leg(leg, choose_repulsions(leg, weak));
}

void AutoPlanner::run() {
  std::vector<PhaseTime>& phases = result_.stats.phases;
  const auto ran_out = [&](const char* phase, const std::string& what) {
    result_.reason = PlanReason::time_limit;
    result_.detail = detail::out_of_time(phase, what);
  };
  ShortestPathOptions exact_options;
  exact_options.deadline = deadline_.at();
  if (deadline_.stop()) exact_options.should_stop = *deadline_.stop();
  // The exact shortest path decides whether a path exists at all.
  auto t_phase = Clock::now();
  const ShortestPath exact = shortest_path(problem_, exact_options);
  t_phase = detail::add_phase_time(phases, "route search", t_phase);
  if (exact.timed_out) {
    ran_out("route search", "before the shortest path was known");
    return;
  }
  if (!exact.exists) {
    result_.reason = PlanReason::no_path_exists;
    result_.barrier = find_barrier(problem_);
    result_.detail = result_.barrier.empty()
                         ? "the free space does not connect start and goal (the shortest path "
                           "search found none, but no barrier of overlapping obstacles was found)"
                         : "the free space does not connect start and goal: " +
                               std::to_string(result_.barrier.size()) +
                               " overlapping shapes wall one off from the other (barrier)";
    return;
  }
  // Its polyline hugs the obstacles; the legs want room, c0 where the free space
  // has it. The route must also keep out of the rectangles' models, which stick
  // out of the inflated rectangles, most at the corners of thin walls: 1.5 times
  // the largest protrusion.
  const double c0 = params_.clearance / normalisation_.scale;  // world units
  const double floor = 1.5 * model_protrusion_;
  const double room = std::max(c0, floor);
  const std::vector<Vec2d> widened = widen_route(problem_, exact.polyline, room, deadline_);
  t_phase = detail::add_phase_time(phases, "widening", t_phase);
  if (out_of_time()) {
    ran_out("widening", "the route was found and widened");
    return;
  }
  const bool traced = trace_route(widened, "exact route, widened");
  t_phase = detail::add_phase_time(phases, "tracking", t_phase);
  if (traced || result_.reason == PlanReason::time_limit) return;

  // Second try: the shortest route that keeps `room` (or a quarter or a twentieth of
  // it, never less than the floor) everywhere, when one exists and is not much
  // longer: it may take another gap, with more room on both sides.
  double last = -1;
  for (const double fraction : {1.0, 0.25, 0.05}) {
    const double clearance = std::max(room * fraction, floor);
    if (out_of_time()) {
      ran_out("route search", "the first route failed");
      return;
    }
    if (clearance == last) break;
    last = clearance;
    ShortestPathOptions so = exact_options;
    so.extra_clearance = clearance;
    t_phase = Clock::now();
    const ShortestPath wide = shortest_path(problem_, so);
    t_phase = detail::add_phase_time(phases, "route search", t_phase);
    if (wide.timed_out) {
      ran_out("route search", "the first route failed; searching a route with clearance");
      return;
    }
    if (!wide.exists || wide.length > kSecondRouteLength * exact.length) continue;
    trace_route(wide.polyline, "route with clearance " + std::to_string(clearance));
    detail::add_phase_time(phases, "tracking", t_phase);
    return;
  }
}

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

// Two legs meet at their shared target with a corner: their curves leave and reach
// the targets in the directions their own fields give. The corner is replaced by a
// cubic Bezier curve from the point `arm` before the target on the first leg to the
// point `arm` after it on the second, tangent to both legs there (G1); it is kept only
// if it passes the exact check, else the arms halve (kBlendTries sizes in all), and
// when none passes the corner stays. The arm starts at a quarter of the shorter leg.
// The blend passes beside the target, not through it; its middle point is where the
// first leg's lambda ends at 1 and the second's begins at 0.
void AutoPlanner::smooth_join(LegOutcome& before, LegOutcome& after) const {
  constexpr int kBlendTries = 6;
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
    const double chord = norm(b - a);
    if (!(chord > 0)) return;
    const Vec2d c1 = a + arrive * (chord / 3), c2 = b - ahead_direction * (chord / 3);
    // Points about as far apart as the legs', and at least one per 5 degrees of the
    // blend's turn, so that no corner is left at its points (the join included).
    const double turn_deg =
        std::acos(std::clamp(dot(arrive, ahead_direction), -1.0, 1.0)) * 180 / kPi;
    const int pieces =
        std::clamp(static_cast<int>(std::ceil(std::max(2 * arm / spacing, turn_deg / 5))), 4, 64);
    Polyline curve;
    curve.reserve(static_cast<std::size_t>(pieces) + 1);
    for (int k = 0; k <= pieces; ++k) {
      const double t = static_cast<double>(k) / pieces, u = 1 - t;
      curve.push_back(a * (u * u * u) + c1 * (3 * u * u * t) + c2 * (3 * u * t * t) +
                      b * (t * t * t));
    }
    if (!near_path().path_is_clear(curve)) continue;
    // The first leg keeps its points up to a, then the blend's first half; the second
    // starts at the blend's middle (the shared target) and goes on after b.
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
    return;
  }
}

// Traces `route` leg by leg; on success fills the result's path. A whole route that
// bends is split first at its corner; legs that fail are split at the middle of their
// route (an intermediate target).
bool AutoPlanner::trace_route(const std::vector<Vec2d>& route, const std::string& what) {
  // Legs to trace, front first.
  struct Pending {
    Polyline route;
    int depth = 0;
  };
  ScratchVector<Pending> todo;
  todo.push_back({Polyline(route.begin(), route.end()), 0});
  // The leg's two halves go first in line: split at route vertex `corner`, or when
  // that is 0 at the middle of the route (an intermediate target).
  const auto split = [&todo](const Pending& leg, std::size_t corner) {
    if (corner > 0) {
      const auto at = leg.route.begin() + static_cast<long>(corner);
      todo.push_back({{at, leg.route.end()}, leg.depth + 1});
      todo.push_back({{leg.route.begin(), at + 1}, leg.depth + 1});
      return;
    }
    std::size_t before = 0;
    const Vec2d mid = point_at_fraction(leg.route, 0.5, before);
    Pending first{{leg.route.begin(), leg.route.begin() + static_cast<long>(before) + 1},
                  leg.depth + 1};
    first.route.push_back(mid);
    Pending second{{mid}, leg.depth + 1};
    second.route.insert(second.route.end(), leg.route.begin() + static_cast<long>(before) + 1,
                        leg.route.end());
    todo.push_back(std::move(second));
    todo.push_back(std::move(first));
  };
  ScratchVector<LegOutcome> done;
  constexpr int kMaxDepth = 8;
  while (!todo.empty()) {
    if (out_of_time()) {
      result_.reason = PlanReason::time_limit;
      result_.detail = detail::out_of_time(
          "tracking", what + ": after " + std::to_string(done.size()) + " legs");
      return false;
    }
    Pending leg = std::move(todo.back());
    todo.pop_back();
    const bool straight = leg.route.size() <= 2;
    // Legs that may still be split must stay close to the route's length; the
    // last ones may wander more.
    const double detour = leg.depth < kMaxDepth ? 1.08 : 3.0;
    // A leg counts when its curve reached the target and passes the exact check.
    const auto passes = [&](LegOutcome& traced) {
      if (traced.status != TrackStatus::success) return false;
      if (near_path().path_is_clear(traced.path)) return true;
      traced.status = TrackStatus::collision;
      return false;
    };
    const bool splittable = leg.depth < kMaxDepth && !straight;
    // A whole route that strays from its chord (by more than a tenth of it, at a
    // vertex in its middle 70 %) is split there before it is traced: one curve seldom
    // follows it, and both halves are nearer straight. Only the whole route: splitting
    // deeper legs so too lost a suite map (docs/auto-mode.md, § 5).
    if (splittable && leg.depth == 0) {
      const std::size_t corner = farthest_from_chord(leg.route);
      if (corner > 0) {
        split(leg, corner);
        continue;
      }
    }
    if (splittable &&
        path_length(leg.route) > kMostRouteDetour * norm(leg.route.back() - leg.route.front())) {
      split(leg, 0);
      continue;
    }
    Leg model = make_leg(leg.route, detour,
                         splittable ? kMaxLegObstacles : std::numeric_limits<std::size_t>::max());
    if (splittable && model.obstacles.size() > kMaxLegObstacles) {
      split(leg, 0);
      continue;
    }
    if (splittable || straight) model.max_steps = kStepsBeforeFallback;
    LegOutcome o = trace_leg(model, false);
    bool ok = passes(o);
    if (!ok && straight) {
      // A straight stretch of the route: a weak field keeps the curve on it.
      o = trace_leg(make_leg(leg.route, 3.0), true);
      ok = passes(o);
    }
    note(what + ": leg " + std::to_string(done.size()) + " depth " + std::to_string(leg.depth),
         ok ? PlanReason::goal_reached : reason_for(o.status), o.stats);
    result_.stats.steps += o.stats.steps;
    result_.stats.newton_iterations += o.stats.newton_iterations;
    result_.stats.reversals += o.stats.reversals;
    result_.stats.rotations += o.stats.rotations;
    if (ok) {
      done.push_back(std::move(o));
      continue;
    }
    if (!splittable) {
      result_.reason = reason_for(o.status);
      result_.detail =
          o.status == TrackStatus::time_limit
              ? detail::out_of_time("tracking", what + ": in leg " + std::to_string(done.size()))
              : what + ": a leg failed after " + std::to_string(leg.depth) + " splits";
      result_.path.assign(o.path.begin(), o.path.end());
      result_.lambda.assign(o.lambda.begin(), o.lambda.end());
      return false;
    }
    split(leg, 0);
  }

  // Join the legs, each corner at a shared target rounded off.
  for (std::size_t i = 1; i < done.size(); ++i) smooth_join(done[i - 1], done[i]);
  result_.path.clear();
  result_.lambda.clear();
  for (std::size_t i = 0; i < done.size(); ++i) {
    const std::size_t skip = i == 0 ? 0 : 1;  // the shared target
    result_.path.insert(result_.path.end(), done[i].path.begin() + static_cast<long>(skip),
                        done[i].path.end());
    result_.lambda.insert(result_.lambda.end(), done[i].lambda.begin() + static_cast<long>(skip),
                          done[i].lambda.end());
  }
  result_.path.front() = problem_.start;
  result_.path.back() = problem_.goal;
  result_.legs = static_cast<long>(done.size());
  result_.reason = PlanReason::goal_reached;
  result_.detail.clear();
  return true;
}

}  // namespace

namespace detail {

void plan_auto_mode(const PlanContext& context, PlanResult& result) {
  AutoPlanner planner(context, result);
  planner.run();
}

}  // namespace detail

// From 64 boundary points of each model.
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
        const double t = 2 * kPi * k / kPoints, c = std::cos(t), sn = std::sin(t);
        unit_u[k] = std::copysign(std::pow(std::fabs(c), 1.0 / m.eta), c);
        unit_v[k] = std::copysign(std::pow(std::fabs(sn), 1.0 / m.eta), sn);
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
