// The route search's tangent graph: the discs of the active obstacles (a circle, or a
// rectangle's four corner circles) with their blocked ranges, the tangent segments from
// start and goal and between discs (made only when free), and the arcs between a disc's
// tangent points. The graph grows as the search reaches discs (expand()) and is brought
// up to date when a round adds obstacles (update_graph()).
#include <algorithm>
#include <cmath>

#include "geometry/shortest_path_solver.hpp"

namespace homotopath::detail::tangent_graph {

namespace {

void add_line_crossings(Vec2d center, double radius, Vec2d point, Vec2d direction,
                        ScratchVector<double>& angles) {
  const Vec2d w = point - center;
  const double half_b = dot(w, direction);
  const double discriminant = half_b * half_b - (dot(w, w) - radius * radius);
  if (discriminant < 0) return;
  const double root = std::sqrt(discriminant);
  for (const double t : {-half_b - root, -half_b + root})
    angles.push_back(wrapped(angle_of(w + (direction * t))));
}

void add_circle_crossings(Vec2d center, double radius, Vec2d other_center, double other_radius,
                          ScratchVector<double>& angles) {
  const Vec2d offset = other_center - center;
  const double d = norm(offset);
  if (!(d > 0) || d > radius + other_radius || d < std::fabs(radius - other_radius)) return;
  const double cosine = (radius * radius + d * d - other_radius * other_radius) / (2 * radius * d);
  const double half_angle = std::acos(std::clamp(cosine, -1.0, 1.0));
  const double direction = angle_of(offset);
  angles.push_back(wrapped(direction - half_angle));
  angles.push_back(wrapped(direction + half_angle));
}

}  // namespace

// The graph of this round's obstacles: the last round's graph, with the tangent
// points and blocked ranges that the obstacles new in this round change, plus their
// discs and the tangents from start and goal to them. Common tangents and arcs are
// added as the search reaches the discs (expand()).
void ShortestPathSolver::update_graph() {
  if (nodes_.empty()) {
    add_hub(problem_.start, -1);
    add_hub(problem_.goal, -1);
  }
  activated_upto_.resize(rounds_ + 1, 0);
  activated_upto_[rounds_] = activation_order_.size();
  active_grid_.select(grid_, active_);
  const std::size_t old_discs = discs_.size();
  for (std::size_t d = 0; d < old_discs; ++d) {
    if (d % kDiscsPerClockRead == 0 && options_.deadline_passed()) {
      timed_out_ = true;
      return;
    }
    block_by_new_obstacles(d);
  }
  build_discs();
  if (timed_out_) return;
  // Tangents from start and goal to the new discs (to those they may reach, on a
  // crowded map: the same tangents in the same order).
  for (const std::uint32_t endpoint : {kStart, kGoal}) {
    const std::size_t added = discs_.size() - old_discs;
    if (options_.shadow_pruning && added > kPairWithEveryDisc &&
        reachable_discs(nodes_[endpoint].position, 0, 4.0 * added)) {
      std::sort(reachable_.begin(), reachable_.end());
      viewing_ = true;
      for (const std::uint32_t j : reachable_)
        if (j >= old_discs) add_tangents(endpoint, j);
      viewing_ = false;
    } else {
      for (std::size_t j = old_discs; j < discs_.size(); ++j) {
        if ((j - old_discs) % kDiscsPerClockRead == 0 && options_.deadline_passed()) {
          timed_out_ = true;
          return;
        }
        add_tangents(endpoint, j);
      }
    }
  }
  distance_.assign(2 * nodes_.size(), kInfinity);
  via_edge_.assign(2 * nodes_.size(), kNoEdge);
  via_state_.assign(2 * nodes_.size(), 0);
  settled_.assign(2 * nodes_.size(), 0);
}

// Disc d of an earlier round: the parts of its circle that this round's obstacles
// cover, and its tangent points inside them (they die).
void ShortestPathSolver::block_by_new_obstacles(std::size_t d) {
  Disc& disc = discs_[d];
  if (disc.fully_blocked || !disc.built) return;
  ScratchVector<std::uint32_t>& near = cluster_near_;
  near.clear();
  for_each_near(
      disc,
      [&](std::uint32_t k) {
        if (new_this_round(k)) near.push_back(k);
      },
      true);
  if (near.empty()) return;
  if (disc.radius == 0) {
    for (const std::uint32_t k : near)
      if (point_in_obstacle(disc.center, k, tolerance_)) {
        nodes_[disc.point_node].dead = true;
        disc.point_node = kNoNode;
        disc.fully_blocked = true;
        return;
      }
    return;
  }
  for (const std::uint32_t k : near) add_blocker(disc, k);
  index_blocked(disc);
  disc.arcs_stale = true;
  for (const std::uint32_t n : on_disc_[disc.ranges]) {
    Node& node = nodes_[n];
    if (disc.fully_blocked) node.dead = true;
    for (std::size_t i = 0; i < near.size() && !node.dead; ++i)
      node.dead = point_in_obstacle(node.position, near[i], tolerance_);
  }
}

// The discs of the obstacles new in this round.
void ShortestPathSolver::build_discs() {
  const std::size_t first = discs_.size();
  ScratchVector<std::uint32_t>& added = cluster_stack_;
  added.assign(activation_order_.begin() + static_cast<long>(activated_upto_[rounds_ - 1]),
               activation_order_.end());
  std::sort(added.begin(), added.end());
  if (lazy_discs_) {
    std::size_t more = 0, more_corners = 0;
    for (const std::uint32_t k : added) {
      more += discs_of(k);
      if (problem_.obstacles[k].shape != ObstacleShape::circle) more_corners += 4;
    }
    discs_.reserve(discs_.size() + more);
    corners_.reserve(corners_.size() + more_corners);
  }
  for (const std::uint32_t k : added) {
    if (discs_.size() % kObstaclesPerClockRead == 0 && options_.deadline_passed()) {
      timed_out_ = true;
      return;
    }
    const Obstacle& obstacle = problem_.obstacles[k];
    first_disc_[k] = static_cast<std::uint32_t>(discs_.size());
    if (obstacle.shape == ObstacleShape::circle) {
      Disc disc;
      disc.center = obstacle.center;
      disc.radius = obstacle.radius + inflation_;
      disc.obstacle = k;
      discs_.push_back(disc);
      continue;
    }
    const RectangleFrame frame = obstacles_[k].frame();
    const double frame_angle = obstacle.angle_deg * kPi / 180;
    // Corners ccw from (+u, +v); each one's outer quarter starts a quarter turn later.
    const int signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    for (int c = 0; c < 4; ++c) {
      Disc disc;
      disc.center = frame.corner(signs[c][0], signs[c][1]);
      disc.radius = inflation_;
      disc.obstacle = k;
      CornerQuarter quarter;
      quarter.arc_begin = wrapped(frame_angle + c * kPi / 2);
      quarter.first = unit_at(quarter.arc_begin);
      disc.corner = static_cast<std::uint32_t>(corners_.size());
      corners_.push_back(quarter);
      discs_.push_back(disc);
    }
  }
  // Reserved whole even on a large map: the pages of the discs never built are never
  // touched, and a vector that grew instead would hold its old and new blocks at once.
  disc_ranges_.reserve(discs_.size());
  for (std::size_t i = first; i < discs_.size(); ++i) {
    if ((i - first) % kDiscsPerClockRead == 0 && options_.deadline_passed()) {
      timed_out_ = true;
      return;
    }
    if (!lazy_discs_) ensure_built(i);
  }
}

// Disc i's blocked ranges (or, for a point, its node): made when the disc is built, or
// on a large map (lazy_discs_) when the search first needs them, as most discs of such
// a map lie where the search never goes. A disc's nodes come after it is built.
void ShortestPathSolver::ensure_built(std::size_t i) {
  Disc& disc = discs_[i];
  if (disc.built) return;
  disc.built = true;
  if (disc.radius > 0) {
    disc.ranges = static_cast<std::uint32_t>(disc_ranges_.size());
    disc_ranges_.emplace_back();
    if (on_disc_.size() < disc_ranges_.size()) {
      on_disc_.resize(std::max(disc_ranges_.size(), std::min(discs_.size(), 2 * on_disc_.size())));
      disc_order_.resize(on_disc_.size());
    }
    find_blocked_arcs(disc);
  } else if (point_is_free(disc.center)) {
    disc.point_node = add_hub(disc.center, static_cast<std::int32_t>(i));
  } else {
    disc.fully_blocked = true;
  }
}

// The parts of the disc's circle inside other active inflated obstacles.
void ShortestPathSolver::find_blocked_arcs(Disc& disc) {
  for_each_near(
      disc, [&](std::uint32_t k) { add_blocker(disc, k); }, true);
  index_blocked(disc);
}

// The disc's ranges inside active obstacle k, if it reaches into the circle.
void ShortestPathSolver::add_blocker(Disc& disc, std::uint32_t k) {
  if (disc.fully_blocked) return;
  DiscRanges& ranges = disc_ranges_[disc.ranges];
  const std::size_t before = ranges.blocked.size();
  disc.fully_blocked = add_blocked_ranges(disc, k, ranges.blocked);
  if (ranges.blocked.size() > before) ranges.neighbours.push_back(k);
}

// Disc::deep_blocked for the ranges not yet in it. The slack, 1e-6 rad plus the
// tolerance's angle, is above arc_overlaps()'s (an arc into a range by more is
// blocked) and far above the rounding of the ranges' ends.
void ShortestPathSolver::index_blocked(Disc& disc) {
  const double slack = 1e-6 + tolerance_ / disc.radius;
  DiscRanges& ranges = disc_ranges_[disc.ranges];
  for (; ranges.ranges_indexed < ranges.blocked.size(); ++ranges.ranges_indexed) {
    const auto [begin, span] = ranges.blocked[ranges.ranges_indexed];
    const double deep_span = span - 2 * slack;
    if (deep_span > 0)
      ranges.deep_blocked.push_back(
          {unit_at(begin + slack), unit_at(begin + span - slack), deep_span > kPi});
  }
}

// Whether the direction lies in one of the disc's shrunk blocked ranges.
bool ShortestPathSolver::deep_in_a_blocked_range(const DiscRanges& ranges, Vec2d normal) {
  const auto cross = [](Vec2d a, Vec2d b) { return a.x * b.y - a.y * b.x; };
  for (const DiscRanges::Sector& sector : ranges.deep_blocked) {
    const bool inside = sector.wide
                            ? !(cross(sector.last, normal) >= 0 && cross(normal, sector.first) >= 0)
                            : cross(sector.first, normal) > 0 && cross(normal, sector.last) > 0;
    if (inside) return true;
  }
  return false;
}

// The disc's circle inside the inflated obstacle k: cut the circle where it crosses
// k's boundary and test the middle of every piece. True when all of it is inside.
bool ShortestPathSolver::add_blocked_ranges(const Disc& disc, std::size_t k,
                                            ScratchVector<std::pair<double, double>>& ranges) {
  const Obstacle& obstacle = problem_.obstacles[k];
  const double inflation = inflation_;
  if (point_distance(disc.center, obstacles_[k].prepared) >= disc.radius + inflation - tolerance_)
    return false;
  ScratchVector<double>& cuts = cuts_;
  cuts.clear();
  if (obstacle.shape == ObstacleShape::circle) {
    add_circle_crossings(disc.center, disc.radius, obstacle.center, obstacle.radius + inflation,
                         cuts);
  } else {
    const RectangleFrame frame = obstacles_[k].frame();
    const double side_u = frame.half_width + inflation, side_v = frame.half_height + inflation;
    for (int s = -1; s <= 1; s += 2) {
      add_line_crossings(disc.center, disc.radius, (frame.center + (frame.axis_u * (s * side_u))),
                         frame.axis_v, cuts);
      add_line_crossings(disc.center, disc.radius, (frame.center + (frame.axis_v * (s * side_v))),
                         frame.axis_u, cuts);
      for (int t = -1; t <= 1; t += 2)
        if (inflation > 0)
          add_circle_crossings(disc.center, disc.radius, frame.corner(s, t), inflation, cuts);
    }
  }
  const auto inside_at = [&](double angle) {
    return point_in_obstacle((disc.center + (unit_at(angle) * disc.radius)), k, tolerance_);
  };
  if (cuts.empty()) return inside_at(0);
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const double begin = cuts[i];
    const double end = i + 1 < cuts.size() ? cuts[i + 1] : cuts[0] + kTwoPi;
    if (end > begin && inside_at((begin + end) / 2)) ranges.push_back({begin, end - begin});
  }
  return false;
}

std::uint32_t ShortestPathSolver::add_node(const Node& node) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(node);
  for (int sense = 0; sense < 2; ++sense) {
    distance_.push_back(kInfinity);
    via_edge_.push_back(kNoEdge);
    via_state_.push_back(0);
    settled_.push_back(0);
  }
  if (node.disc >= 0 && node.hub < 0)
    on_disc_[discs_[static_cast<std::size_t>(node.disc)].ranges].push_back(index);
  return index;
}

// Start, goal and corner points: nodes with any number of segments.
std::uint32_t ShortestPathSolver::add_hub(Vec2d position, std::int32_t disc) {
  Node node;
  node.position = position;
  node.disc = disc;
  node.hub = static_cast<std::int32_t>(hubs_++);
  if (hub_segments_.size() < hubs_) hub_segments_.emplace_back();
  return add_node(node);
}

// Whether a tangent touching disc j in the unit direction `normal` from its centre, on
// its quarter (on_its_quarter(), which the callers test first), may touch it on the free
// boundary: inside the bounds, not deep in a blocked range (segment_is_free_now() does
// the rest).
bool ShortestPathSolver::tangent_point_is_free(std::size_t j, Vec2d normal) const {
  const Disc& disc = discs_[j];
  if (disc.radius == 0) return disc.point_node != kNoNode;
  return !deep_in_a_blocked_range(ranges_of(disc), normal) &&
         inside_bounds(disc.center + (normal * disc.radius));
}

std::uint32_t ShortestPathSolver::tangent_node(std::size_t j, Vec2d normal) {
  const Disc& disc = discs_[j];
  if (disc.radius == 0) return disc.point_node;
  Node node;
  node.position = disc.center + (normal * disc.radius);
  node.disc = static_cast<std::int32_t>(j);
  node.angle = wrapped(angle_of(normal));
  return add_node(node);
}

void ShortestPathSolver::attach(std::uint32_t n, std::uint32_t edge) {
  Node& node = nodes_[n];
  if (node.hub >= 0)
    hub_segments_[static_cast<std::size_t>(node.hub)].push_back(edge);
  else
    node.segment = edge;
}

// Whether the segment is free of the active obstacles. A tangent segment is made
// only if it is: on crowded maps most tangents between the circles near a path are
// blocked, and a blocked one would cost two nodes, places in two circles' arcs and
// search time, more than checking it when it is made. Blocked stays blocked as
// obstacles join.
bool ShortestPathSolver::segment_is_free_now(Vec2d a, Vec2d b) {
  ++segments_checked_;
  if (in_a_shadow(a, b)) return false;
  return !segment_is_blocked(a, b, tolerance_);
}

// The same for a common tangent of discs a and b, tried first against the obstacles
// that reach into them: most blocked tangents are blocked near their ends.
bool ShortestPathSolver::tangent_is_free_now(Vec2d p, Vec2d q, const Disc& from_disc,
                                             const Disc& to_disc) {
  const SegmentProbe probe(p, q);
  for (const Disc* disc : {&from_disc, &to_disc})
    for (const std::uint32_t k : ranges_of(*disc).neighbours)
      if (segment_enters(probe, k, tolerance_)) {
        ++segments_checked_;
        return false;
      }
  return segment_is_free_now(p, q);
}

// Adds the segment between nodes a and b, which segment_is_free_now() accepted.
void ShortestPathSolver::add_segment(std::uint32_t a, std::uint32_t b) {
  Edge segment;
  segment.from = a;
  segment.to = b;
  segment.checked_round = static_cast<std::uint8_t>(rounds_);
  segment.length = distance_between(nodes_[a].position, nodes_[b].position);
  set_leave_sense(a, b);
  set_leave_sense(b, a);
  edges_.push_back(segment);
  attach(a, static_cast<std::uint32_t>(edges_.size() - 1));
  attach(b, static_cast<std::uint32_t>(edges_.size() - 1));
}

// Leaving tangent point n towards `other` goes on round n's circle ccw when the
// segment turns left of the radius out to n.
void ShortestPathSolver::set_leave_sense(std::uint32_t n, std::uint32_t other) {
  Node& node = nodes_[n];
  if (node.hub >= 0 || node.disc < 0) return;
  const Vec2d out = node.position - discs_[static_cast<std::size_t>(node.disc)].center;
  const Vec2d along = nodes_[other].position - node.position;
  const double turn = out.x * along.y - out.y * along.x;
  node.leave_sense = static_cast<std::int8_t>(turn > 0 ? 1 : turn < 0 ? -1 : 0);
}

// The two tangents from a free point (start or goal) to disc j.
void ShortestPathSolver::add_tangents(std::uint32_t endpoint, std::size_t j) {
  ensure_built(j);
  const Disc& disc = discs_[j];
  if (disc.fully_blocked) return;
  if (disc.radius == 0) {
    if (disc.point_node != kNoNode && segment_is_free_now(nodes_[endpoint].position, disc.center))
      add_segment(endpoint, disc.point_node);
    return;
  }
  const Vec2d offset = nodes_[endpoint].position - disc.center;
  const double d = norm(offset);
  if (!(d > 0)) return;
  // The tangent point's direction n from the centre satisfies n . offset = radius.
  const double along = std::min(1.0, disc.radius / d), across = std::sqrt(1 - along * along);
  const Vec2d u = offset * (1 / d), v{-u.y, u.x};
  for (const double side : {-1.0, 1.0}) {
    const Vec2d normal = (u * along) + (v * (side * across));
    if (on_its_quarter(disc, normal) && tangent_point_is_free(j, normal) &&
        segment_is_free_now(nodes_[endpoint].position, disc.center + (normal * disc.radius)))
      add_segment(endpoint, tangent_node(j, normal));
    if (across == 0) break;
  }
}

// The outer and inner common tangents of discs i and j.
void ShortestPathSolver::add_bitangents(std::size_t i, std::size_t j) {
  ensure_built(i);
  const Disc& disc_i = discs_[i];
  const Disc& disc_j = discs_[j];
  if (disc_i.fully_blocked) return;
  // Disc j is built once one of its tangents passes the quarter and shadow tests: most
  // fail them, and on a large map most discs are then never built.
  if (disc_j.radius == 0) ensure_built(j);
  if (disc_j.fully_blocked) return;
  if (disc_i.radius == 0 && disc_j.radius == 0) {
    if (segment_is_free_now(disc_i.center, disc_j.center))
      add_segment(disc_i.point_node, disc_j.point_node);
    return;
  }
  const Vec2d offset = disc_j.center - disc_i.center;
  // Most corner pairs have no tangent on both quarters: known before the tangents.
  const double radii = disc_i.radius + disc_j.radius;
  if (off_its_quarter_for_every_tangent(disc_i, offset, radii) ||
      off_its_quarter_for_every_tangent(disc_j, offset, radii))
    return;
  const double d = norm(offset);
  if (!(d > 0)) return;
  const Vec2d u = offset * (1 / d), v{-u.y, u.x};
  // A point disc has one tangent pair only: outer and inner coincide.
  const int kinds = disc_i.radius == 0 || disc_j.radius == 0 ? 1 : 2;
  for (int kind = 0; kind < kinds; ++kind) {
    // Outer: both touch on the normal's side; inner: b on the opposite side.
    const double b_side = kind == 0 ? 1 : -1;
    double along = (disc_i.radius - b_side * disc_j.radius) / d;
    if (std::fabs(along) > 1) {
      if (std::fabs(along) > 1 + 1e-12) continue;  // one disc holds the other, or overlap
      along = along > 0 ? 1 : -1;
    }
    const double across = std::sqrt(1 - along * along);
    for (const double side : {-1.0, 1.0}) {
      const Vec2d normal = (u * along) + (v * (side * across));
      const Vec2d normal_b = normal * b_side;
      const Vec2d p = disc_i.center + (normal * disc_i.radius),
                  q = disc_j.center + (normal_b * disc_j.radius);
      // A tangent point off a corner's quarter makes no segment (the cheapest test, and
      // most corner pairs fail it); a tangent in a shadow is blocked whatever its ends.
      if (on_its_quarter(disc_i, normal) && on_its_quarter(disc_j, normal_b)) {
        if (in_a_shadow(p, q)) {
          ++segments_checked_;
        } else {
          ensure_built(j);
          if (disc_j.fully_blocked) return;
          if (tangent_point_is_free(i, normal) && tangent_point_is_free(j, normal_b) &&
              tangent_is_free_now(p, q, disc_i, disc_j))
            add_segment(tangent_node(i, normal), tangent_node(j, normal_b));
        }
      }
      if (across == 0) break;
    }
  }
}

// Whether the arc [begin, begin + span) overlaps one of the ranges by more than the
// tolerance.
bool ShortestPathSolver::arc_overlaps(
    const Disc& disc, double begin, double span,
    const ScratchVector<std::pair<double, double>>& ranges) const {
  const double slack = tolerance_ / disc.radius;
  for (const auto& [blocked_begin, blocked_span] : ranges)
    for (const double shift : {-kTwoPi, 0.0, kTwoPi}) {
      const double overlap = std::min(begin + span, blocked_begin + shift + blocked_span) -
                             std::max(begin, blocked_begin + shift);
      if (overlap > slack) return true;
    }
  return false;
}

bool ShortestPathSolver::arc_is_blocked(const Disc& disc, double begin, double span) const {
  if (arc_overlaps(disc, begin, span, ranges_of(disc).blocked)) return true;
  if (!problem_.bounds) return false;
  // The arc's ends are free nodes; its other extreme points are where it crosses an axis.
  for (int quarter = 0; quarter < 8; ++quarter) {
    const double axis_angle = quarter * kPi / 2;
    if (axis_angle > begin && axis_angle < begin + span &&
        !inside_bounds(disc.center + (unit_at(axis_angle) * disc.radius)))
      return true;
  }
  return false;
}

// The first time in a round that the search reaches disc j: its common tangents with
// every disc it has none with yet (a pair's tangents are made once, by the first of
// the two expanded), then its arcs. A node's edges are thus complete before the
// search leaves it.
// On a crowded map only the discs near j can have a free tangent with it
// (reachable_discs()): pairing j with every disc would make the search quadratic in the
// obstacles. The pairs are made in the same order either way, so the graph and the
// path are the same.
void ShortestPathSolver::expand(std::size_t j) {
  Disc& disc = discs_[j];
  disc.expanded_round = static_cast<std::uint32_t>(rounds_);
  const auto count = static_cast<std::uint32_t>(discs_.size());
  const std::uint32_t from = disc.paired_upto;
  std::size_t pairs = 0;
  const auto pair_with = [&](std::uint32_t k) {
    if (k == j || k < from || discs_[k].paired_upto > j) return true;
    add_bitangents(std::min<std::size_t>(j, k), std::max<std::size_t>(j, k));
    if (++pairs % kPairsPerClockRead == 0 && options_.deadline_passed()) timed_out_ = true;
    return !timed_out_;
  };
  if (options_.shadow_pruning && count - from > kPairWithEveryDisc &&
      reachable_discs(disc.center, disc.radius, 4.0 * (count - from))) {
    std::sort(reachable_.begin(), reachable_.end());
    viewing_ = true;
    for (const std::uint32_t k : reachable_)
      if (!pair_with(k)) {
        viewing_ = false;
        return;
      }
    viewing_ = false;
  } else {
    for (std::uint32_t k = from; k < count; ++k)
      if (!pair_with(k)) return;
  }
  discs_[j].paired_upto = count;
  add_arcs(j);
}

// Arcs between consecutive nodes on the circle, where the arc is on the free boundary.
// The circle's nodes are kept sorted from round to round: new ones are merged in,
// dead ones leave, and only arcs whose ends changed (or, after new blocked ranges,
// all of them) are worked out again.
void ShortestPathSolver::add_arcs(std::size_t j) {
  Disc& disc = discs_[j];
  // A point's node is a hub, with no arcs.
  if (disc.ranges == kNoRanges) return;
  const bool added = on_disc_[disc.ranges].size() > disc.sorted_upto;
  if (disc.arcs_built && !disc.arcs_stale && !added) return;
  const bool recheck = disc.arcs_stale;
  disc.arcs_built = true;
  disc.arcs_stale = false;
  order_disc_nodes(j, recheck);
  link_arcs(j, recheck);
}

// Disc j's live nodes in disc_order_, ccw from its arc's beginning: the dead ones out
// (when `recheck`), the new ones sorted and merged in.
void ShortestPathSolver::order_disc_nodes(std::size_t j, bool recheck) {
  Disc& disc = discs_[j];
  const std::vector<std::uint32_t>& on_disc = on_disc_[disc.ranges];
  std::vector<std::pair<double, std::uint32_t>>& order = disc_order_[disc.ranges];
  if (recheck)
    order.erase(std::remove_if(order.begin(), order.end(),
                               [&](const auto& entry) { return nodes_[entry.second].dead; }),
                order.end());
  const std::size_t old_size = order.size();
  const double begin = arc_begin(disc), span = arc_span(disc);
  for (std::size_t i = disc.sorted_upto; i < on_disc.size(); ++i) {
    const std::uint32_t n = on_disc[i];
    if (nodes_[n].dead) continue;
    double along = wrapped(nodes_[n].angle - begin);
    if (along > span) along = along > kPi ? 0 : span;  // quadrant slack
    nodes_[n].angle = wrapped(begin + along);
    order.push_back({along, n});
  }
  disc.sorted_upto = on_disc.size();
  std::sort(order.begin() + static_cast<long>(old_size), order.end());
  if (old_size > 0 && order.size() > old_size) {
    merged_.resize(order.size());
    std::merge(order.begin(), order.begin() + static_cast<long>(old_size),
               order.begin() + static_cast<long>(old_size), order.end(), merged_.begin());
    order.assign(merged_.begin(), merged_.end());
  }
}

// The arcs between disc j's consecutive ordered nodes (round the whole circle, or along
// a corner's quarter): an arc kept while its ends stay (unless `recheck`), none where it
// is blocked.
void ShortestPathSolver::link_arcs(std::size_t j, bool recheck) {
  const Disc& disc = discs_[j];
  const std::vector<std::pair<double, std::uint32_t>>& order = disc_order_[disc.ranges];
  if (order.size() < 2) {
    for (const auto& entry : order)
      nodes_[entry.second].arcs[0] = nodes_[entry.second].arcs[1] = kNoEdge;
    return;
  }
  const bool closed = disc.corner == kNoCorner;
  if (!closed) {
    nodes_[order.front().second].arcs[0] = kNoEdge;
    nodes_[order.back().second].arcs[1] = kNoEdge;
  }
  const std::size_t arcs = closed ? order.size() : order.size() - 1;
  for (std::size_t i = 0; i < arcs; ++i) {
    const auto& [along_from, from] = order[i];
    const auto& [along_next, next] = order[(i + 1) % order.size()];
    const std::uint32_t existing = nodes_[from].arcs[1];
    const bool same = existing != kNoEdge && edges_[existing].to == next;
    if (same && !recheck) continue;
    const double span =
        i + 1 < order.size() ? along_next - along_from : kTwoPi - along_from + along_next;
    if (arc_is_blocked(disc, wrapped(arc_begin(disc) + along_from), span)) {
      nodes_[from].arcs[1] = kNoEdge;
      nodes_[next].arcs[0] = kNoEdge;
      continue;
    }
    if (same) continue;
    Edge arc;
    arc.from = from;
    arc.to = next;
    arc.length = disc.radius * span;
    arc.disc = static_cast<std::int32_t>(j);
    arc.state = EdgeState::free;
    edges_.push_back(arc);
    const auto index = static_cast<std::uint32_t>(edges_.size() - 1);
    nodes_[from].arcs[1] = index;  // ccw from `from`
    nodes_[next].arcs[0] = index;  // cw from `next`
  }
}

}  // namespace homotopath::detail::tangent_graph
