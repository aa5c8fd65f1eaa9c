// The route search's entry point, shortest_path(), and its outer loop: the obstacles
// inflated, then searches over a growing set of active obstacles (those the last path
// entered, with their small clusters) until a path enters none. The graph is
// tangent_graph.cpp's, the search tangent_graph_search.cpp's.
#include "homotopath/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/map_frame.hpp"
#include "geometry/shortest_path_solver.hpp"
#include "scratch/object_pool.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath {

namespace detail::tangent_graph {

namespace {

// The search arrays of the whole process (object_pool.hpp): up to 4 sets kept, for
// searches that run at once.
using SearchArraysPool = detail::ObjectPool<SearchArrays, 4>;

SearchArraysPool& search_arrays_pool() {
  static SearchArraysPool pool;
  return pool;
}

// One set of arrays on loan from the pool for the lifetime of a search.
class SearchArraysLease {
 public:
  SearchArraysLease() : arrays_(search_arrays_pool().take()) { arrays_->clear(); }
  ~SearchArraysLease() {
    try {
      if (release_) *arrays_ = SearchArrays{};
      arrays_->release_if_large();
      search_arrays_pool().give_back(std::move(arrays_));
    } catch (...) {  // no memory or no lock: the arrays are freed instead of kept
    }
  }
  SearchArraysLease(const SearchArraysLease&) = delete;
  SearchArraysLease& operator=(const SearchArraysLease&) = delete;
  SearchArrays& arrays() { return *arrays_; }
  // The arrays go back to the system when the search ends, however small.
  void release_when_done() { release_ = true; }

 private:
  std::unique_ptr<SearchArrays> arrays_;
  bool release_ = false;
};

}  // namespace

// The inflated obstacles, the map's tolerance and the grid; false when the deadline
// passed first.
bool ShortestPathSolver::prepare() {
  const std::size_t n = problem_.obstacles.size();
  obstacles_.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k % kObstaclesPerClockRead == 0 && options_.deadline_passed()) return false;
    obstacles_.push_back(inflated(problem_.obstacles[k], inflation_));
  }
  tolerance_ = kRelativeTolerance * map_size(problem_, obstacles_);
  margin_ = kPolylineMarginInTolerances * tolerance_;
  if (options_.deadline_passed()) return false;
  grid_ = BoxGrid(padded_boxes(obstacles_, 2 * margin_),
                  map_extent(problem_, obstacles_).padded(4 * margin_ + tolerance_), 2.0,
                  kMaxGridCells);
  active_.assign(n, 0);
  round_of_.assign(n, 0);
  first_disc_.assign(n, kNoDisc);
  return !options_.deadline_passed();
}

// The search runs over a growing set of active obstacles: first those the straight
// segment start -> goal enters, then, each round, those the round's path enters. A
// path among some of the obstacles is never longer than the shortest among all, so
// the first one that no obstacle blocks is the shortest; no path among some means
// none among all.
ShortestPath ShortestPathSolver::solve() {
  ShortestPath result;
  if (!prepare()) {
    result.timed_out = true;
    return result;
  }
  const Vec2d start = problem_.start, goal = problem_.goal;
  if (!point_is_free(start, true) || !point_is_free(goal, true)) return result;
  if (!segment_is_blocked(start, goal, tolerance_, true)) {
    result.exists = true;
    result.length = distance_between(start, goal);
    result.polyline = result.vertices = {start, goal};
    return result;
  }
  const std::size_t n = obstacles_.size();
  if (options_.incremental && !lazy_discs_) {
    activate_blockers_of_segment(start, goal);
  } else {
    activate_all();
  }
  for (;;) {
    rounds_ = ++result.rounds;
    update_graph();
    if (!timed_out_) search();
    if (timed_out_ || options_.deadline_passed()) {
      result.timed_out = true;
      return result;
    }
    result.graph_nodes = nodes_.size() - 2;
    result.graph_edges = edges_.size();
    result.segments_checked = segments_checked_;
    result.obstacles_used = activation_order_.size();
    if (!(distance_[state_of(kGoal, -1)] < kInfinity)) return result;
    if (activation_order_.size() == n || !activate_blockers_of_route()) break;
    // Many rounds on a crowded map: take every obstacle at once.
    if (result.rounds >= kMaxRounds) activate_all();
  }
  result.exists = true;
  result.length = distance_[state_of(kGoal, -1)];
  trace_back(result);
  return result;
}

InflatedObstacle ShortestPathSolver::inflated(const Obstacle& obstacle, double inflation) {
  InflatedObstacle result;
  result.prepared = PreparedObstacle(obstacle);
  if (obstacle.shape == ObstacleShape::circle) {
    const double r = obstacle.radius + inflation;
    result.box = {{obstacle.center.x - r, obstacle.center.y - r},
                  {obstacle.center.x + r, obstacle.center.y + r}};
  } else {
    const RectangleFrame frame = result.frame();
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2) result.box.include(frame.corner(su, sv));
    result.box = result.box.padded(inflation);
  }
  return result;
}

// The obstacles' boxes, padded: the grid lists an obstacle in the cells of its box.
ScratchVector<Box> ShortestPathSolver::padded_boxes(
    const ScratchVector<InflatedObstacle>& obstacles, double pad) {
  ScratchVector<Box> boxes;
  boxes.reserve(obstacles.size());
  for (const InflatedObstacle& obstacle : obstacles) boxes.push_back(obstacle.box.padded(pad));
  return boxes;
}

Box ShortestPathSolver::map_extent(const Problem& problem,
                                   const ScratchVector<InflatedObstacle>& obstacles) {
  Box extent;
  extent.include(problem.start);
  extent.include(problem.goal);
  if (problem.bounds) {
    extent.include(problem.bounds->min);
    extent.include(problem.bounds->max);
  }
  for (const InflatedObstacle& obstacle : obstacles) extent.include(obstacle.box);
  return extent;
}

double ShortestPathSolver::map_size(const Problem& problem,
                                    const ScratchVector<InflatedObstacle>& obstacles) {
  const Box extent = map_extent(problem, obstacles);
  return std::max(extent.hi.x - extent.lo.x, extent.hi.y - extent.lo.y);
}

// Activates the inactive obstacles the segment enters; true if there was one.
bool ShortestPathSolver::activate_blockers_of_segment(Vec2d a, Vec2d b) {
  ScratchVector<std::uint32_t> found;
  const SegmentProbe probe(a, b);
  grid_.any_along_segment(a, b, [&](std::uint32_t k) {
    if (!active_[k] && segment_enters(probe, k, tolerance_)) found.push_back(k);
    return false;
  });
  for (const std::uint32_t k : found) activate(k);
  return !found.empty();
}

// Obstacle k with its cluster: from the start if the cluster is small, else after
// kPlainRounds rounds.
void ShortestPathSolver::activate(std::uint32_t k) {
  if (rounds_ > kPlainRounds) {
    activate_with_cluster(k);
  } else if (small_cluster(k)) {
    for (const std::uint32_t j : cluster_members_) mark_active(j);
  } else {
    mark_active(k);
  }
}

// Whether the inactive obstacles that overlap obstacle k, transitively, bring at most
// kSmallCluster discs (then cluster_members_ lists them, k first).
bool ShortestPathSolver::small_cluster(std::uint32_t first) {
  if (active_[first]) return false;
  cluster_members_.assign(1, first);
  std::size_t discs = discs_of(first);
  for (std::size_t i = 0; i < cluster_members_.size(); ++i)
    for (const std::uint32_t j : inactive_overlapping(cluster_members_[i])) {
      if (std::find(cluster_members_.begin(), cluster_members_.end(), j) != cluster_members_.end())
        continue;
      cluster_members_.push_back(j);
      discs += discs_of(j);
      if (discs > kSmallCluster) return false;
    }
  return true;
}

// The inactive obstacles whose inflated shapes overlap obstacle k's (cluster_near_).
const ScratchVector<std::uint32_t>& ShortestPathSolver::inactive_overlapping(std::uint32_t k) {
  const InflatedObstacle& obstacle = obstacles_[k];
  ScratchVector<std::uint32_t>& near = cluster_near_;
  near.clear();
  grid_.for_each_in_box(obstacle.box.padded(inflation_), [&](std::uint32_t j) {
    if (!active_[j] && inflated_overlap(k, j)) near.push_back(j);
  });
  return near;
}

// Obstacle k joins the graph in the next round.
void ShortestPathSolver::mark_active(std::uint32_t k) {
  if (active_[k]) return;
  active_[k] = 1;
  round_of_[k] = static_cast<std::uint32_t>(rounds_ + 1);
  activation_order_.push_back(k);
}

void ShortestPathSolver::activate_all() {
  for (std::uint32_t k = 0; k < obstacles_.size(); ++k) mark_active(k);
}

// Activates obstacle k and every obstacle its inflated shape overlaps, and so on:
// a path blocked by one of a group of overlapping obstacles must go around the
// group, so they are all needed (this saves rounds, never changes the answer).
void ShortestPathSolver::activate_with_cluster(std::uint32_t first) {
  if (active_[first]) return;
  mark_active(first);
  ScratchVector<std::uint32_t>& stack = cluster_stack_;
  stack.assign(1, first);
  while (!stack.empty()) {
    const std::uint32_t k = stack.back();
    stack.pop_back();
    for (const std::uint32_t j : inactive_overlapping(k)) {
      mark_active(j);
      stack.push_back(j);
    }
  }
}

// Whether the inflated obstacles k and j overlap (a circle's centre within reach
// of the other shape; for two rectangles, a corner of one inside the other).
bool ShortestPathSolver::inflated_overlap(std::uint32_t k, std::uint32_t j) const {
  const InflatedObstacle& first = obstacles_[k];
  const InflatedObstacle& second = obstacles_[j];
  const Obstacle& first_shape = problem_.obstacles[k];
  const Obstacle& second_shape = problem_.obstacles[j];
  if (first_shape.shape == ObstacleShape::circle)
    return point_distance(first_shape.center, second.prepared) <
           first_shape.radius + inflation_ + inflation_;
  if (second_shape.shape == ObstacleShape::circle)
    return point_distance(second_shape.center, first.prepared) <
           second_shape.radius + inflation_ + inflation_;
  const RectangleFrame fa = first.frame(), fb = second.frame();
  for (int su = -1; su <= 1; su += 2)
    for (int sv = -1; sv <= 1; sv += 2)
      if (point_distance(fa.corner(su, sv), second.prepared) < inflation_ + inflation_ ||
          point_distance(fb.corner(su, sv), first.prepared) < inflation_ + inflation_)
        return true;
  return segment_enters(fa.corner(1, 1), fa.corner(-1, -1), j, -inflation_) ||
         segment_enters(fa.corner(1, -1), fa.corner(-1, 1), j, -inflation_);
}

// Activates the inactive obstacles that the path found enters (its segments or
// arcs); true if there was one.
bool ShortestPathSolver::activate_blockers_of_route() {
  bool found = false;
  ScratchVector<std::pair<double, double>> ranges;
  for (const std::uint32_t index : route_edges()) {
    const Edge& edge = edges_[index];
    if (edge.disc < 0) {
      found |= activate_blockers_of_segment(nodes_[edge.from].position, nodes_[edge.to].position);
      continue;
    }
    const Disc& disc = discs_[static_cast<std::size_t>(edge.disc)];
    const double begin = nodes_[edge.from].angle, span = edge.length / disc.radius;
    ScratchVector<std::uint32_t> blockers;
    for_each_near(disc, [&](std::uint32_t k) {
      if (active_[k]) return;
      ranges.clear();
      if (add_blocked_ranges(disc, k, ranges) || arc_overlaps(disc, begin, span, ranges))
        blockers.push_back(k);
    });
    for (const std::uint32_t k : blockers) activate(k);
    found |= !blockers.empty();
  }
  return found;
}

}  // namespace detail::tangent_graph

namespace {

// The search in the problem's own coordinates.
ShortestPath search_in_place(const Problem& problem, const ShortestPathOptions& options) {
  detail::tangent_graph::SearchArraysLease lease;
  // A large map's search works in an arena of its own, given back when it ends: the
  // plan's arena would keep every search's memory (auto mode searches up to four
  // routes) until the plan ends. Its arrays are not kept for the next search either:
  // kept, they would add to the peak of the next plan's other phases.
  std::optional<detail::ScratchScope> own_arena;
  if (problem.obstacles.size() > detail::tangent_graph::kIncrementalObstacles) {
    own_arena.emplace();
    lease.release_when_done();
  }
  return detail::tangent_graph::ShortestPathSolver(problem, options, lease.arrays()).solve();
}

}  // namespace

ShortestPath shortest_path(const Problem& problem, const ShortestPathOptions& options) {
  if (!std::isfinite(options.extra_clearance) || options.extra_clearance < 0)
    throw InvalidInput("extra_clearance", "must be finite and >= 0");
  if (!std::isfinite(options.heuristic_weight) || options.heuristic_weight < 1)
    throw InvalidInput("heuristic_weight", "must be finite and >= 1");
  // A map far from the origin or far from unit size is searched in the frame plan()
  // computes in (geometry/map_frame.hpp), where the tolerance of 1e-9 of the map's size
  // is above the coordinates' rounding: at 10^6 from the origin a maze 0.04 wide had no
  // path in its own coordinates.
  const detail::MapFrame frame = detail::frame_for(problem);
  if (frame.identity || !std::isfinite(frame.offset.x) || !std::isfinite(frame.offset.y) ||
      !(frame.scale > 0 && std::isfinite(frame.scale)))
    return search_in_place(problem, options);
  ShortestPathOptions in_frame = options;
  in_frame.extra_clearance *= frame.scale;
  ShortestPath path = search_in_place(detail::to_frame(problem, frame), in_frame);
  path.length /= frame.scale;
  for (Vec2d& p : path.polyline) p = frame.to_world(p);
  for (Vec2d& p : path.vertices) p = frame.to_world(p);
  // The ends exactly where they were asked.
  if (path.exists) {
    for (std::vector<Vec2d>* points : {&path.polyline, &path.vertices})
      if (!points->empty()) {
        points->front() = problem.start;
        points->back() = problem.goal;
      }
  }
  return path;
}

}  // namespace homotopath
