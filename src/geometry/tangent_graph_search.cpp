// The route search's A* over the tangent graph (taut paths only, the graph growing as
// the search reaches discs), and the path it found traced back as exact vertices and as
// a polyline kept a margin outside the inflated obstacles.
#include <algorithm>
#include <cmath>
#include <functional>

#include "geometry/shortest_path_solver.hpp"

namespace homotopath::detail::tangent_graph {

// A* from start to goal over taut paths only: a shortest path is smooth where it
// touches a circle, so after arriving along a segment it goes on round the circle
// the way it was heading, and it leaves along a segment only when that segment
// goes on the same way. This prunes the arcs and segments no shortest path takes.
// A segment made in an earlier round is checked against the obstacles added since
// when it would improve a state.
void ShortestPathSolver::search() {
  const auto later = std::greater<OpenEntry>();  // a min-heap on f
  open_.clear();
  distance_[state_of(kStart, -1)] = 0;
  open_.push_back({distance_between(problem_.start, problem_.goal), state_of(kStart, -1)});
  std::size_t popped = 0;
  while (!open_.empty()) {
    if (++popped % kStatesPerClockRead == 0 && options_.deadline_passed()) {
      timed_out_ = true;
      return;
    }
    std::pop_heap(open_.begin(), open_.end(), later);
    const std::uint32_t state = open_.back().second;
    open_.pop_back();
    if (settled_[state]) continue;
    settled_[state] = 1;
    const std::uint32_t n = state / 2;
    if (n == kGoal) break;
    const std::int32_t disc = nodes_[n].disc;
    if (disc >= 0 && discs_[static_cast<std::size_t>(disc)].expanded_round != rounds_) {
      expand(static_cast<std::size_t>(disc));
      if (timed_out_) return;
    }
    leave_state(state);
  }
}

// Reaching node `next` by edge `index` in state `next_state` from state `from_state`.
void ShortestPathSolver::relax(std::uint32_t from_state, std::uint32_t index, std::uint32_t next,
                               std::uint32_t next_state) {
  if (settled_[next_state]) return;
  Edge& edge = edges_[index];
  const double through = distance_[from_state] + edge.length;
  if (!(through < distance_[next_state])) return;
  if (edge.disc < 0 && edge.state == EdgeState::free && edge.checked_round < rounds_) {
    ++segments_checked_;
    const bool blocked = segment_blocked_since(nodes_[edge.from].position, nodes_[edge.to].position,
                                               edge.checked_round);
    edge.state = blocked ? EdgeState::blocked : EdgeState::free;
    edge.checked_round = static_cast<std::uint8_t>(rounds_);
  }
  if (edge.state == EdgeState::blocked) return;
  distance_[next_state] = through;
  via_edge_[next_state] = index;
  via_state_[next_state] = from_state;
  open_.push_back(
      {through + options_.heuristic_weight * distance_between(nodes_[next].position, problem_.goal),
       next_state});
  std::push_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
}

// Along a segment from node n: a tangent point is reached heading round its circle
// against the way its segment leaves (either way for a segment without length).
void ShortestPathSolver::relax_segment(std::uint32_t from_state, std::uint32_t n,
                                       std::uint32_t index) {
  const Edge& segment = edges_[index];
  const std::uint32_t next = segment.from == n ? segment.to : segment.from;
  const Node& other = nodes_[next];
  if (other.dead) return;
  if (other.hub >= 0) {
    relax(from_state, index, next, state_of(next, -1));
  } else if (other.leave_sense != 0) {
    relax(from_state, index, next, state_of(next, -other.leave_sense));
  } else {
    relax(from_state, index, next, state_of(next, -1));
    relax(from_state, index, next, state_of(next, 1));
  }
}

// The edges a taut path in the settled `state` goes on by: every segment of a hub; from a
// tangent point, its arc the way it is heading and its segment if that leaves the same way.
void ShortestPathSolver::leave_state(std::uint32_t state) {
  const std::uint32_t n = state / 2;
  const Node& node = nodes_[n];
  if (node.hub >= 0) {
    ScratchVector<std::uint32_t>& segments = incident_;
    const std::vector<std::uint32_t>& hub = hub_segments_[static_cast<std::size_t>(node.hub)];
    segments.assign(hub.begin(), hub.end());
    for (const std::uint32_t index : segments) relax_segment(state, n, index);
    return;
  }
  const int sense = state % 2 ? 1 : -1;
  // arcs[1] runs ccw from n, arcs[0] arrives ccw at n (so runs cw from it).
  const std::uint32_t arc = sense > 0 ? node.arcs[1] : node.arcs[0];
  const std::uint32_t segment = node.segment;
  const bool may_leave = node.leave_sense == 0 || node.leave_sense == sense;
  if (arc != kNoEdge) {
    const Edge& edge = edges_[arc];
    const std::uint32_t next = edge.from == n ? edge.to : edge.from;
    if (!nodes_[next].dead) relax(state, arc, next, state_of(next, sense));
  }
  if (segment != kNoEdge && may_leave) relax_segment(state, n, segment);
}

// The segment, free of the obstacles of rounds <= after, enters one added since.
bool ShortestPathSolver::segment_blocked_since(Vec2d a, Vec2d b, std::size_t after) {
  const std::size_t from = activated_upto_[after];
  const SegmentProbe probe(a, b);
  if (activation_order_.size() - from > kDirectRechecks)
    return active_grid_.any_along_segment(a, b, [&](std::uint32_t k) {
      return round_of_[k] > after && segment_enters(probe, k, tolerance_);
    });
  Box span;
  span.include(a);
  span.include(b);
  for (std::size_t i = from; i < activation_order_.size(); ++i) {
    const std::uint32_t k = activation_order_[i];
    const Box& box = obstacles_[k].box;
    if (box.hi.x < span.lo.x || box.lo.x > span.hi.x || box.hi.y < span.lo.y ||
        box.lo.y > span.hi.y)
      continue;
    if (segment_enters(probe, k, tolerance_)) return true;
  }
  return false;
}

// The edges of the path found, start to goal.
ScratchVector<std::uint32_t> ShortestPathSolver::route_edges() const {
  ScratchVector<std::uint32_t> route;
  for (std::uint32_t s = state_of(kGoal, -1); s != state_of(kStart, -1); s = via_state_[s])
    route.push_back(via_edge_[s]);
  std::reverse(route.begin(), route.end());
  return route;
}

// A node's point for the polyline: moved out of its obstacle by the safety margin.
Vec2d ShortestPathSolver::polyline_point(std::uint32_t n) const {
  const Node& node = nodes_[n];
  if (n == kStart || n == kGoal) return node.position;
  Vec2d p = node.position;
  if (node.disc >= 0) {
    const Disc& disc = discs_[static_cast<std::size_t>(node.disc)];
    if (disc.radius > 0)
      p = disc.center + (unit_at(node.angle) * (disc.radius + margin_));
    else
      p = p + (corners_[disc.corner].outward() * margin_);
  }
  return clamped_to_bounds(p);
}

Vec2d ShortestPathSolver::clamped_to_bounds(Vec2d p) const {
  if (!problem_.bounds) return p;
  const Bounds& bounds = *problem_.bounds;
  return {std::clamp(p.x, bounds.min.x, bounds.max.x), std::clamp(p.y, bounds.min.y, bounds.max.y)};
}

// The polygon circumscribed about the arc, on a circle `margin_` outside it: each of its
// pieces is tangent to that circle, so none enters the inflated obstacle. More pieces
// when the polygon's bulge clips a neighbouring obstacle or leaves the bounds.
void ShortestPathSolver::append_arc(const Disc& disc, double begin, double turn, Vec2d end,
                                    ScratchVector<Vec2d>& polyline) {
  const Vec2d arc_start = polyline.back();
  const double per_radian =
      static_cast<double>(std::max<std::size_t>(1, options_.arc_points_per_radian));
  std::size_t pieces = static_cast<std::size_t>(
      std::ceil(std::fabs(turn) * std::max(per_radian, 1 / kMaxPieceAngle)));
  pieces = std::max<std::size_t>(pieces, 1);
  ScratchVector<Vec2d>& polygon = polygon_;
  for (int attempt = 0; attempt <= kMaxArcRefinements; ++attempt, pieces *= 2) {
    const double piece = turn / static_cast<double>(pieces);
    const double corner_radius = (disc.radius + margin_) / std::cos(piece / 2);
    polygon.clear();
    for (std::size_t i = 0; i < pieces; ++i)
      polygon.push_back(clamped_to_bounds(
          (disc.center +
           ((unit_at(begin + (static_cast<double>(i) + 0.5) * piece)) * corner_radius))));
    bool clear = true;
    Vec2d previous = arc_start;
    for (std::size_t i = 0; i <= polygon.size() && clear; ++i) {
      const Vec2d next = i < polygon.size() ? polygon[i] : end;
      clear = !segment_is_blocked(previous, next, 0, true);
      previous = next;
    }
    if (clear) break;
  }
  polyline.insert(polyline.end(), polygon.begin(), polygon.end());
}

void ShortestPathSolver::trace_back(ShortestPath& result) {
  const ScratchVector<std::uint32_t> route = route_edges();
  // Built in scratch memory, then copied out once.
  ScratchVector<Vec2d> vertices{problem_.start}, polyline{problem_.start};
  std::uint32_t at = kStart;
  for (const std::uint32_t index : route) {
    const Edge& edge = edges_[index];
    const bool forward = edge.from == at;
    const std::uint32_t next = forward ? edge.to : edge.from;
    const Vec2d end = polyline_point(next);
    if (edge.disc >= 0) {
      const Disc& disc = discs_[static_cast<std::size_t>(edge.disc)];
      const double span = edge.length / disc.radius;
      if (forward)
        append_arc(disc, nodes_[edge.from].angle, span, end, polyline);
      else
        append_arc(disc, nodes_[edge.to].angle, -span, end, polyline);
    }
    const Vec2d exact = nodes_[next].position;
    const Vec2d last = vertices.back();
    if (exact.x != last.x || exact.y != last.y) vertices.push_back(exact);
    const Vec2d drawn = polyline.back();
    if (end.x != drawn.x || end.y != drawn.y) polyline.push_back(end);
    at = next;
  }
  result.vertices.assign(vertices.begin(), vertices.end());
  result.polyline.assign(polyline.begin(), polyline.end());
}

}  // namespace homotopath::detail::tangent_graph
