// The route search's shadow pruning: on a crowded map, the discs a tangent segment from
// a circle may reach free, found by walking the grid ring by ring about the circle until
// the shadows of the obstacles met cover the rest of the map; and the test that a
// segment from that circle lies in such a shadow. Pruning never changes the graph: the
// pairs left out are blocked, and those kept are made in the same order.
#include <algorithm>
#include <cmath>
#include <functional>

#include "geometry/shortest_path_solver.hpp"

namespace homotopath::detail::tangent_graph {

// The tangent lines of a circle in direction theta (unit u) are the two lines
// {centre + s n + t u}, s = +-radius, n = u turned a quarter left, that leave their
// tangent points at t = 0. A disc (c, rho) held in an active inflated obstacle, with
// rho less two tolerances, blocks the line of side s when |(c - centre) . n - s| < rho
// and (c - centre) . u >= 0: a segment along the line from t = 0 to a point farther
// than |c - centre| + rho from the centre passes within rho of c (at the foot of c,
// which it contains), so it enters the obstacle deeper than the tolerance. With
// w = c - centre at angle phi and alpha = phi - theta, that is
// s - rho < |w| sin(alpha) < s + rho, |alpha| <= pi / 2: one range of theta (when
// |w| > |s| + rho), the disc's shadow on that side (ShadowRange).

// reachable_: the discs that a tangent segment from the circle (centre, radius; 0: a
// point) may reach free, a superset of them. The cells of the active grid are visited
// ring by ring about the centre's cell, their obstacles met: their discs listed, their
// shadows kept. After each ring, what is left of the grid (up to four boxes beside the
// square of rings visited) holds every obstacle not met; when, on each side, every line
// from the circle that may meet those boxes lies in the shadows of obstacles that lie
// nearer the centre than the boxes do, every segment to a disc not met is blocked.
// False when that did not happen within `most_cells` cells: any disc may be reached.
bool ShortestPathSolver::reachable_discs(Vec2d center, double radius, double most_cells) {
  start_viewing(center, radius);
  const auto cell_of = [](double t, int count) {
    return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(count - 1)));
  };
  const Vec2d origin = active_grid_.origin();
  const double cell = active_grid_.cell_size();
  const int cx = cell_of((center.x - origin.x) / cell, active_grid_.columns());
  const int cy = cell_of((center.y - origin.y) / cell, active_grid_.rows());
  active_grid_.begin_visits();
  double cells = 0;
  for (int r = 0;; ++r) {
    visit_ring(cx, cy, r);
    cells += 8.0 * r + 1;
    bool every_cell_visited = false;
    if (rest_of_grid_in_shadows(cx, cy, r, every_cell_visited) || every_cell_visited) return true;
    if (cells > most_cells) return false;
  }
}

// No disc listed, no shadow kept: the viewer is the circle (centre, radius).
void ShortestPathSolver::start_viewing(Vec2d center, double radius) {
  reachable_.clear();
  pending_shadows_.clear();
  for (auto& side : shadow_ranges_) side.clear();
  for (auto& side : shadow_buckets_)
    for (auto& bucket : side) bucket.clear();
  viewer_center_ = center;
  viewer_radius_ = radius;
}

// A shadow of the disc (c, rho), less the margin of two tolerances, waiting (by reach)
// until the walk has met everything nearer than it.
void ShortestPathSolver::add_shadow(Vec2d c, double rho) {
  rho -= 2 * tolerance_;
  if (rho > 0) push_shadow(c, c, rho);
}

// The same for the discs of radius rho centred along the segment [a, b].
void ShortestPathSolver::add_stadium_shadow(Vec2d a, Vec2d b, double rho) {
  rho -= 2 * tolerance_;
  if (rho > 0) push_shadow(a, b, rho);
}

// The shadow of radius rho (the margin already taken off) of the discs centred from a
// to b, by its reach.
void ShortestPathSolver::push_shadow(Vec2d a, Vec2d b, double rho) {
  const double near = norm(a - viewer_center_);
  const double reach =
      (a.x == b.x && a.y == b.y ? near : std::max(near, norm(b - viewer_center_))) + rho;
  pending_shadows_.push_back({a, b, rho, reach});
  std::push_heap(pending_shadows_.begin(), pending_shadows_.end(), std::greater<>());
}

// Obstacle k met by the walk: its discs listed, the discs it holds kept as shadows (a
// rectangle's as stadiums along its long axis).
void ShortestPathSolver::meet_obstacle(std::uint32_t k) {
  const double margin = 2 * tolerance_;
  const Obstacle& shape = problem_.obstacles[k];
  const std::uint32_t first = first_disc_[k];
  if (shape.shape == ObstacleShape::circle) {
    if (first != kNoDisc) reachable_.push_back(first);
    add_shadow(shape.center, shape.radius + inflation_);
    return;
  }
  if (first != kNoDisc)
    for (std::uint32_t i = 0; i < 4; ++i) reachable_.push_back(first + i);
  const InflatedObstacle& obstacle = obstacles_[k];
  // A rounded rectangle holds the discs of radius (shorter half side + inflation)
  // centred on its long axis up to (longer - shorter half side) from its centre.
  const RectangleFrame frame = obstacle.frame();
  const bool wide = frame.half_width >= frame.half_height;
  const double shorter = wide ? frame.half_height : frame.half_width;
  const double along = (wide ? frame.half_width : frame.half_height) - shorter;
  const Vec2d axis = wide ? frame.axis_u : frame.axis_v;
  const double rho = shorter + inflation_;
  if (!(rho > margin)) return;
  if (!(along > 0)) {
    add_shadow(frame.center, rho);
    return;
  }
  const int pieces = std::clamp(static_cast<int>(std::ceil(2 * along / (kStadiumLength * rho))), 1,
                                kMostShadowPieces);
  for (int i = 0; i < pieces; ++i)
    add_stadium_shadow(frame.center + (axis * (-along + 2 * along * i / pieces)),
                       frame.center + (axis * (-along + 2 * along * (i + 1) / pieces)), rho);
}

// The ranges of theta of one side's lines that pass within rho of the segment [a, b]
// ahead of the viewer, where both ends are farther than |s| + rho: with t = theta -
// phi_a, end a's disc blocks t in (-high_a, -low_a) (see Shadow), end b's the same
// shifted by delta = phi_b - phi_a, and every t between the two ranges too: there the
// offset (q - centre) . n - s of the points q of the segment, linear in q, is beyond
// -rho at one end and beyond rho at the other (it decreases with theta while the
// angle alpha stays within a quarter turn, which the ranges must then keep), so it
// is 0 at some q. False when the ends or the quarter turns do not allow that.
bool ShortestPathSolver::stadium_range(const Shadow& shadow, double s, double& begin,
                                       double& span) const {
  const Vec2d wa = shadow.center - viewer_center_, wb = shadow.other_end - viewer_center_;
  const double rho = shadow.radius, da = norm(wa), db = norm(wb);
  if (!(da > std::fabs(s) + rho && db > std::fabs(s) + rho)) return false;
  const double phi_a = angle_of(wa);
  double delta = angle_of(wb) - phi_a;
  if (delta > kPi) delta -= kTwoPi;
  if (delta < -kPi) delta += kTwoPi;
  const double low = std::min(-std::asin((s + rho) / da), delta - std::asin((s + rho) / db));
  const double high = std::max(-std::asin((s - rho) / da), delta - std::asin((s - rho) / db));
  if (!(low >= -kPi / 2 && high <= kPi / 2 && low >= delta - kPi / 2 && high <= delta + kPi / 2))
    return false;
  begin = wrapped(phi_a + low);
  span = high - low;
  return true;
}

// The shadows of the obstacles met whose discs lie within `distance`.
void ShortestPathSolver::promote_shadows(double distance) {
  const Vec2d center = viewer_center_;
  const double radius = viewer_radius_;
  while (!pending_shadows_.empty() && pending_shadows_.front().reach <= distance) {
    std::pop_heap(pending_shadows_.begin(), pending_shadows_.end(), std::greater<>());
    const Shadow shadow = pending_shadows_.back();
    pending_shadows_.pop_back();
    if (shadow.other_end.x != shadow.center.x || shadow.other_end.y != shadow.center.y) {
      promote_stadium(shadow);
      continue;
    }
    const Vec2d w = shadow.center - center;
    const double d = norm(w), phi = angle_of(w);
    for (int side = 0; side < viewer_sides(); ++side) {
      const double s = side == 0 ? radius : -radius;
      if (!(d > std::fabs(s) + shadow.radius)) continue;
      const double low = std::asin((s - shadow.radius) / d),
                   high = std::asin((s + shadow.radius) / d);
      add_range(shadow_ranges_[side], wrapped(phi - high), high - low);
      add_to_buckets(side, {wrapped(phi - high), high - low, shadow.reach});
    }
  }
}

// A stadium's shadow on each side; where a side's range cannot be had so (an end near
// the viewer), the discs along the segment instead, a rho apart, each for itself.
void ShortestPathSolver::promote_stadium(const Shadow& shadow) {
  bool every_side = true;
  for (int side = 0; side < viewer_sides(); ++side) {
    double begin = 0, span = 0;
    if (!stadium_range(shadow, side == 0 ? viewer_radius_ : -viewer_radius_, begin, span)) {
      every_side = false;
      continue;
    }
    add_range(shadow_ranges_[side], begin, span);
    add_to_buckets(side, {begin, span, shadow.reach});
  }
  if (every_side) return;
  const Vec2d along = shadow.other_end - shadow.center;
  const int discs = static_cast<int>(std::ceil(norm(along) / shadow.radius));
  for (int i = 0; i <= discs; ++i) {
    const Vec2d c = shadow.center + (along * (static_cast<double>(i) / discs));
    push_shadow(c, c, shadow.radius);
  }
}

// Every line from the circle that may meet the box (at `distance` > radius) is in
// the shadows: the box's angles seen from the centre, widened by asin(radius /
// distance) (a point q on the line of side s in direction theta has
// |angle(q - centre) - theta| <= asin(|s| / |q - centre|)).
bool ShortestPathSolver::box_in_shadows(const Box& box, double distance) const {
  const Vec2d center = viewer_center_;
  const double radius = viewer_radius_;
  if (!(distance > radius) || shadow_ranges_[0].empty()) return false;
  const Vec2d middle{(box.lo.x + box.hi.x) / 2, (box.lo.y + box.hi.y) / 2};
  const double toward = angle_of(middle - center);
  double least = 0, most = 0;
  for (const Vec2d corner :
       {box.lo, box.hi, Vec2d{box.lo.x, box.hi.y}, Vec2d{box.hi.x, box.lo.y}}) {
    double turn = angle_of(corner - center) - toward;
    if (turn > kPi) turn -= kTwoPi;
    if (turn < -kPi) turn += kTwoPi;
    least = std::min(least, turn);
    most = std::max(most, turn);
  }
  const double widen = std::asin(radius / distance) + 1e-12;
  const double begin = toward + least - widen, span = most - least + 2 * widen;
  for (int side = 0; side < viewer_sides(); ++side)
    if (!range_covered(shadow_ranges_[side], wrapped(begin), span)) return false;
  return true;
}

// Cell (x, y) is met unless it is shadowed (as a disc about its middle holding it, a
// test cheaper than the box's corners: tan bounds asin from above).
void ShortestPathSolver::visit_unless_shadowed(int x, int y) {
  BoxGrid& grid = active_grid_;
  if (grid.items_in_cell(x, y) == 0) return;
  const Vec2d center = viewer_center_;
  const double radius = viewer_radius_;
  const double cell = grid.cell_size();
  const Vec2d origin = grid.origin();
  const double half_diagonal = cell * std::sqrt(0.5);
  const Vec2d middle{origin.x + (x + 0.5) * cell, origin.y + (y + 0.5) * cell};
  const Vec2d m = middle - center;
  const double d2 = dot(m, m), h2 = half_diagonal * half_diagonal;
  const double nearest_d = std::sqrt(d2) - half_diagonal;
  if (!shadow_ranges_[0].empty() && d2 > h2 && nearest_d > radius) {
    const double widen = half_diagonal / std::sqrt(d2 - h2) +
                         radius / std::sqrt(nearest_d * nearest_d - radius * radius) + 1e-12;
    if (widen < kPi / 2) {
      const double toward = angle_of(m);
      bool covered = true;
      for (int side = 0; side < viewer_sides() && covered; ++side)
        covered = range_covered(shadow_ranges_[side], wrapped(toward - widen), 2 * widen);
      if (covered) return;
    }
  }
  grid.visit_cell(x, y, [this](std::uint32_t k) { meet_obstacle(k); });
}

double ShortestPathSolver::grid_x(int x) const {
  return active_grid_.origin().x + x * active_grid_.cell_size();
}
double ShortestPathSolver::grid_y(int y) const {
  return active_grid_.origin().y + y * active_grid_.cell_size();
}

Ring ShortestPathSolver::ring_at(int cx, int cy, int r) const {
  Ring ring{};
  ring.x0 = cx - r;
  ring.x1 = cx + r;
  ring.y0 = cy - r;
  ring.y1 = cy + r;
  ring.vx0 = std::max(ring.x0, 0);
  ring.vx1 = std::min(ring.x1, active_grid_.columns() - 1);
  ring.vy0 = std::max(ring.y0, 0);
  ring.vy1 = std::min(ring.y1, active_grid_.rows() - 1);
  return ring;
}

// Ring r about cell (cx, cy): the shadows nearer than every cell of it first, then its
// cells inside the grid.
void ShortestPathSolver::visit_ring(int cx, int cy, int r) {
  if (r == 0) {
    active_grid_.visit_cell(cx, cy, [this](std::uint32_t k) { meet_obstacle(k); });
    return;
  }
  const Ring ring = ring_at(cx, cy, r);
  const Vec2d center = viewer_center_;
  const int columns = active_grid_.columns(), rows = active_grid_.rows();
  promote_shadows(
      std::max(0.0, std::min({center.x - grid_x(ring.x0 + 1), grid_x(ring.x1) - center.x,
                              center.y - grid_y(ring.y0 + 1), grid_y(ring.y1) - center.y})));
  if (ring.y0 >= 0)
    for (int x = ring.vx0; x <= ring.vx1; ++x) visit_unless_shadowed(x, ring.y0);
  if (ring.y1 < rows)
    for (int x = ring.vx0; x <= ring.vx1; ++x) visit_unless_shadowed(x, ring.y1);
  for (int y = std::max(ring.y0 + 1, 0); y <= std::min(ring.y1 - 1, rows - 1); ++y) {
    if (ring.x0 >= 0) visit_unless_shadowed(ring.x0, y);
    if (ring.x1 < columns) visit_unless_shadowed(ring.x1, y);
  }
}

// Whether the grid beyond the square of rings up to r (below and above it, full width;
// left and right of it, the square's height) lies in the shadows, once the shadows
// nearer than it are promoted; `every_cell_visited` when nothing is beyond.
bool ShortestPathSolver::rest_of_grid_in_shadows(int cx, int cy, int r, bool& every_cell_visited) {
  const Ring ring = ring_at(cx, cy, r);
  const int columns = active_grid_.columns(), rows = active_grid_.rows();
  Box rest[4];
  int count = 0;
  const double gx0 = grid_x(0), gx1 = grid_x(columns), gy0 = grid_y(0), gy1 = grid_y(rows);
  const double sx0 = grid_x(ring.vx0), sx1 = grid_x(ring.vx1 + 1), sy0 = grid_y(ring.vy0),
               sy1 = grid_y(ring.vy1 + 1);
  if (ring.y0 > 0) rest[count++] = {{gx0, gy0}, {gx1, sy0}};
  if (ring.y1 < rows - 1) rest[count++] = {{gx0, sy1}, {gx1, gy1}};
  if (ring.x0 > 0) rest[count++] = {{gx0, sy0}, {sx0, sy1}};
  if (ring.x1 < columns - 1) rest[count++] = {{sx1, sy0}, {gx1, sy1}};
  every_cell_visited = count == 0;
  if (every_cell_visited) return false;
  double nearest = kInfinity;
  for (int i = 0; i < count; ++i)
    nearest = std::min(nearest, box_distance(rest[i], viewer_center_));
  promote_shadows(nearest);
  bool all_shadowed = true;
  for (int i = 0; i < count && all_shadowed; ++i)
    all_shadowed = box_in_shadows(rest[i], box_distance(rest[i], viewer_center_));
  return all_shadowed;
}

double ShortestPathSolver::box_distance(const Box& box, Vec2d p) {
  const double dx = std::max({box.lo.x - p.x, 0.0, p.x - box.hi.x});
  const double dy = std::max({box.lo.y - p.y, 0.0, p.y - box.hi.y});
  return std::hypot(dx, dy);
}

// Whether the segment, from or to the viewer of the last reachable_discs(), lies on a line of the
// viewer's circle in a shadow whose obstacle lies nearer the viewer than the segment's far end:
// then it is blocked (see Shadow), as segment_is_blocked() would find, only sooner.
bool ShortestPathSolver::in_a_viewer_shadow(Vec2d a, Vec2d b) const {
  const Vec2d from_a = a - viewer_center_, from_b = b - viewer_center_;
  // The end on the viewer's circle leaves it; the other is the far end.
  const bool a_near = dot(from_a, from_a) <= dot(from_b, from_b);
  const Vec2d near = a_near ? a : b, far = a_near ? b : a;
  const Vec2d u = far - near;
  const double length = norm(u);
  if (!(length > 0)) return false;
  const double theta = wrapped(angle_of(u));
  // The side: the offset of the line from the viewer's centre along u turned left.
  const Vec2d w = near - viewer_center_;
  const double offset = (u.x * w.y - u.y * w.x) / length;
  const int side = viewer_radius_ > 0 && offset < 0 ? 1 : 0;
  const double reach = norm(far - viewer_center_);
  const auto& bucket =
      shadow_buckets_[side]
                     [static_cast<std::size_t>(theta / kTwoPi * kShadowBuckets) % kShadowBuckets];
  for (const ShadowRange& range : bucket) {
    if (range.reach > reach) break;
    if (wrapped(theta - range.begin) <= range.span) return true;
  }
  return false;
}

// A shadow's range [begin, begin + span] of theta on one side, in the buckets it meets
// (in the order the shadows were promoted: by reach).
void ShortestPathSolver::add_to_buckets(int side, const ShadowRange& range) {
  const double width = kTwoPi / kShadowBuckets;
  const auto first = static_cast<std::size_t>(range.begin / width);
  const auto pieces = std::min<std::size_t>(
      kShadowBuckets, static_cast<std::size_t>((range.begin + range.span) / width) - first + 1);
  for (std::size_t i = 0; i < pieces; ++i)
    shadow_buckets_[side][(first + i) % kShadowBuckets].push_back(range);
}

// Disjoint ranges [begin, end] sorted, within [0, 2 pi]: adds [begin, begin + span]
// (wrapped), merging the ranges it meets.
void ShortestPathSolver::add_range(ScratchVector<std::pair<double, double>>& ranges, double begin,
                                   double span) {
  if (begin + span > kTwoPi) {
    add_range(ranges, begin, kTwoPi - begin);
    add_range(ranges, 0, begin + span - kTwoPi);
    return;
  }
  double end = begin + span;
  auto first = std::lower_bound(ranges.begin(), ranges.end(), begin,
                                [](const auto& r, double b) { return r.second < b; });
  auto last = first;
  for (; last != ranges.end() && last->first <= end; ++last) {
    begin = std::min(begin, last->first);
    end = std::max(end, last->second);
  }
  first = ranges.erase(first, last);
  ranges.insert(first, {begin, end});
}

// Whether [begin, begin + span] (wrapped) lies in the ranges.
bool ShortestPathSolver::range_covered(const ScratchVector<std::pair<double, double>>& ranges,
                                       double begin, double span) {
  if (span >= kTwoPi)
    return !ranges.empty() && ranges.front().first <= 0 && ranges.front().second >= kTwoPi;
  if (begin + span > kTwoPi)
    return range_covered(ranges, begin, kTwoPi - begin) &&
           range_covered(ranges, 0, begin + span - kTwoPi);
  auto after = std::upper_bound(ranges.begin(), ranges.end(), begin,
                                [](double b, const auto& r) { return b < r.first; });
  if (after == ranges.begin()) return false;
  --after;
  return after->second >= begin + span;
}

}  // namespace homotopath::detail::tangent_graph
