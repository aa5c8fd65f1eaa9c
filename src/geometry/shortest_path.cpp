#include "homotopath/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/box_grid.hpp"
#include "homotopath/path_check.hpp"
#include "scratch/object_pool.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath {

namespace {

// Working containers in the plan's scratch arena when a plan runs (scratch_memory.hpp);
// the search's big arrays (SearchArrays) are pooled on their own.
using detail::ScratchVector;

constexpr double kTwoPi = 2 * kPi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A segment or arc may reach this far (times the map size) into an inflated obstacle
// and still count as touching it; tangent points are computed to about 1e-16.
constexpr double kRelativeTolerance = 1e-9;
// The polyline keeps this many tolerances outside the inflated obstacles, so that
// check_path(), which has no tolerance, sees a non-negative clearance.
constexpr double kPolylineMarginInTolerances = 4;
// A tangent point this close (radians) past the end of a corner's quarter arc is
// still on it: the sides of a rounded rectangle touch its corners exactly there.
constexpr double kQuadrantSlack = 1e-9;
// An arc piece never turns more than this in the polyline (its vertices bulge out).
constexpr double kMaxPieceAngle = kPi / 4;
// Doublings of an arc's pieces when its polygon clips a neighbour or leaves the bounds.
constexpr int kMaxArcRefinements = 8;
constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();
// Rounds of the growing obstacle set before the search takes every obstacle.
constexpr int kMaxRounds = 24;
// Edges remember the round they were checked in (one byte): rounds stay below this.
constexpr int kRoundLimit = kMaxRounds + 2;
static_assert(kRoundLimit < 255, "rounds must fit Edge::checked_round");
// A segment checked free in an earlier round is checked again against the obstacles
// added since, one by one when there are at most this many, else by a grid walk.
constexpr std::size_t kDirectRechecks = 24;
// Rounds that add only the obstacles that block the path, or their clusters when those
// are small; later rounds add every blocker's cluster.
constexpr std::size_t kPlainRounds = 2;
// A cluster of overlapping obstacles that brings at most this many discs to the graph
// (a circle one, a rectangle its four corners) joins with its blocker from the first
// round: a path must go round all of it. Big clusters wait (in dense fields most of a
// cluster is far from the path). 16 circles, against none: paper-random's mean search
// time 0.31 -> 0.25 ms, its 181-200-circle maps' median 1.02 -> 0.74 ms and max 2.16 ->
// 1.56 ms; 4 and 8 did less for paper-random's mean and max. Counting a rectangle as
// four (it was one): the rooms' route 0.039 -> 0.011 ms, mixed 0.031 -> 0.026 ms
// (medians; suite and held-out maps), the circle suites unchanged.
constexpr std::size_t kSmallCluster = 16;
// A disc expanded with more discs than this to pair with pairs only with those it may
// reach (ShortestPathSolver::reachable_discs()); below, the search for them costs more
// than it saves.
constexpr std::size_t kPairWithEveryDisc = 1024;
constexpr std::size_t kIncrementalObstacles = 5000;
// The most discs held in one rectangle that cast shadows for reachable_discs().
constexpr int kMostShadowDiscs = 16;
constexpr std::uint32_t kNoDisc = std::numeric_limits<std::uint32_t>::max();
// The clock is read once per this many tangent pairs, and per this many search states.
constexpr std::size_t kPairsPerClockRead = 64;
constexpr std::size_t kStatesPerClockRead = 64;
constexpr std::size_t kDiscsPerClockRead = 256;
constexpr std::size_t kObstaclesPerClockRead = 1024;

double distance_between(Vec2d a, Vec2d b) {
  return norm(a - b);
}
Vec2d unit_at(double angle) {
  return {std::cos(angle), std::sin(angle)};
}
double angle_of(Vec2d a) {
  return std::atan2(a.y, a.x);
}

// The angle in [0, 2 pi).
double wrapped(double angle) {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a >= kTwoPi ? 0 : a;
}

using Box = AxisBox;

// A rectangle's frame: its centre, unit axes along width and height, half sizes.
struct RectangleFrame {
  Vec2d center{}, axis_u{1, 0}, axis_v{0, 1};
  double half_width = 0, half_height = 0;

  RectangleFrame() = default;
  explicit RectangleFrame(const Obstacle& o)
      : center(o.center),
        axis_u(unit_at(o.angle_deg * kPi / 180)),
        axis_v{-axis_u.y, axis_u.x},
        half_width(o.size.x / 2),
        half_height(o.size.y / 2) {}
  // The corner on the sides sign_u, sign_v (each +1 or -1).
  Vec2d corner(int sign_u, int sign_v) const {
    return center + ((axis_u * (sign_u * half_width)) + (axis_v * (sign_v * half_height)));
  }
};

// A segment set up for many tests of whether it comes within some reach of a point:
// squared distances, no root and no division.
struct SegmentProbe {
  Vec2d a, b, ab;
  double length_squared;

  SegmentProbe(Vec2d from, Vec2d to) : a(from), b(to), ab(to - from), length_squared(dot(ab, ab)) {}
  bool within(Vec2d p, double reach) const {
    if (!(reach > 0)) return false;
    const Vec2d ap = p - a;
    const double along = dot(ap, ab), reach2 = reach * reach;
    if (along <= 0) return dot(ap, ap) < reach2;
    if (along >= length_squared) return dot(p - b, p - b) < reach2;
    // The squared distance to the line, times length_squared.
    return dot(ap, ap) * length_squared - along * along < reach2 * length_squared;
  }
};

struct InflatedObstacle {
  const Obstacle* shape = nullptr;
  PreparedObstacle prepared;  // the true shape, for the distance queries
  double inflation = 0;       // robot radius + extra clearance
  Box box;                    // of the inflated shape
  RectangleFrame frame;       // rectangles: made once (a sine and a cosine), used often
};

// A circle of the tangent graph: an inflated circle obstacle, or one corner circle of
// an inflated rectangle (radius 0 when nothing inflates it: a plain corner point).
struct Disc {
  Vec2d center{};
  double radius = 0;
  std::size_t obstacle = 0;
  // The part of the circle on its own obstacle's boundary, ccw from arc_begin: the
  // whole circle, or a corner's outer quarter.
  double arc_begin = 0;
  double arc_span = kTwoPi;
  Vec2d quarter_first{}, quarter_second{};  // corners: the quarter is where both dots are >= 0
  Vec2d outward{};  // corner points: the diagonal direction away from the rectangle
  bool fully_blocked = false;
  // [begin, begin + span) angle ranges of the circle inside other obstacles.
  ScratchVector<std::pair<double, double>> blocked;
  // The active obstacles that reach into the circle: a tangent segment from it is
  // most often blocked by one of them, tested first.
  ScratchVector<std::uint32_t> neighbours;
  // The same ranges shrunk by an angular slack, as end directions (none for a range
  // narrower than twice the slack): a tangent point inside one is a dead end, both
  // its arcs crossing the range, and is not made. One outside them all may still lie
  // in an obstacle near a range's end, which the check of its segment then finds.
  struct Sector {
    Vec2d first, last;
    bool wide;  // more than half a turn
  };
  ScratchVector<Sector> deep_blocked;
  std::size_t ranges_indexed = 0;      // of `blocked`, those deep_blocked has seen
  std::uint32_t point_node = kNoNode;  // radius 0: the one node of the corner
  // The graph persists across rounds. Common tangents with discs [0, paired_upto)
  // exist once the disc has been expanded; its arcs are brought up to date in every
  // round that reaches it (expanded_round), since new tangent points and blocked
  // ranges split them.
  std::uint32_t paired_upto = 0;
  std::uint32_t expanded_round = 0;
  // The arcs built last stay right while no tangent point was added or died and no
  // range was blocked since.
  bool arcs_built = false, arcs_stale = false;
  std::size_t sorted_upto = 0;  // of the disc's tangent nodes, those in its sorted order
  bool built = false;           // ShortestPathSolver::ensure_built()
};

constexpr std::uint32_t kNoEdge = std::numeric_limits<std::uint32_t>::max();

// A tangent point, a corner point or an endpoint. A tangent point has one segment, its
// tangent, and up to two arcs; the others ("hubs") have lists of segments.
struct Node {
  Vec2d position{};
  std::int32_t disc = -1;  // -1 for start and goal
  double angle = 0;        // of position on its disc
  std::int32_t hub = -1;   // index into the hubs' segment lists
  std::uint32_t segment = kNoEdge;
  std::uint32_t arcs[2] = {kNoEdge, kNoEdge};
  bool dead = false;  // inside an obstacle added in a later round
  // A tangent point: the way round its circle (+1 ccw, -1 cw) of a taut path that
  // leaves along its segment; 0 when the segment has no length (either way).
  std::int8_t leave_sense = 0;
};

// Tangent segments are made free (checked when made); later rounds may block them.
enum class EdgeState : std::uint8_t { free, blocked };

// A straight segment, or an arc that runs ccw from `from` to `to` (small: there are
// hundreds of thousands).
struct Edge {
  std::uint32_t from = 0, to = 0;
  double length = 0;
  std::int32_t disc = -1;  // -1 for a straight segment, else the circle of the arc
  EdgeState state = EdgeState::free;
  std::uint8_t checked_round = 0;  // a free segment is free of the obstacles of rounds <= this
};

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

using OpenEntry = std::pair<double, std::uint32_t>;  // A*'s f and node

// The search's big arrays, kept from call to call: a call on a map like an earlier one
// then touches no fresh memory, whose page faults cost more than the search itself
// (docs/auto-mode.md, § 1).
struct SearchArrays {
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<double> distance;
  std::vector<std::uint32_t> via_edge, via_state;  // of each search state
  std::vector<char> settled;
  std::vector<OpenEntry> open;
  // Lists of each disc and each hub: they stay (emptied, with their capacity) from call
  // to call, so that a call fills them without allocating; a call uses the first as many
  // as it has discs and hubs.
  std::vector<std::vector<std::uint32_t>> on_disc, hub_segments;
  std::vector<std::vector<std::pair<double, std::uint32_t>>> disc_order;

  void clear() {
    nodes.clear();
    edges.clear();
    distance.clear();
    via_edge.clear();
    via_state.clear();
    settled.clear();
    open.clear();
    for (auto& list : on_disc) list.clear();
    for (auto& list : hub_segments) list.clear();
    for (auto& list : disc_order) list.clear();
  }
  // Above this many nodes the arrays are returned to the system after the call.
  static constexpr std::size_t kKeptNodes = std::size_t{1} << 18;
  void release_if_large() {
    if (nodes.capacity() > kKeptNodes) *this = SearchArrays{};
  }
};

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
      arrays_->release_if_large();
      search_arrays_pool().give_back(std::move(arrays_));
    } catch (...) {  // no memory or no lock: the arrays are freed instead of kept
    }
  }
  SearchArraysLease(const SearchArraysLease&) = delete;
  SearchArraysLease& operator=(const SearchArraysLease&) = delete;
  SearchArrays& arrays() { return *arrays_; }

 private:
  std::unique_ptr<SearchArrays> arrays_;
};

class ShortestPathSolver {
 public:
  ShortestPathSolver(const Problem& problem, const ShortestPathOptions& options,
                     SearchArrays& arrays)
      : problem_(problem),
        options_(options),
        inflation_(problem.robot_radius + options.extra_clearance),
        arrays_(arrays),
        nodes_(arrays_.nodes),
        edges_(arrays_.edges),
        distance_(arrays_.distance),
        via_edge_(arrays_.via_edge),
        via_state_(arrays_.via_state),
        settled_(arrays_.settled),
        open_(arrays_.open),
        on_disc_(arrays_.on_disc),
        disc_order_(arrays_.disc_order),
        hub_segments_(arrays_.hub_segments),
        lazy_discs_(problem.obstacles.size() > kIncrementalObstacles) {}

  // The inflated obstacles, the map's tolerance and the grid; false when the deadline
  // passed first.
  bool prepare() {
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
    circle_of_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Obstacle& o = problem_.obstacles[k];
      circle_of_[k] = {o.center, o.shape == ObstacleShape::circle ? o.radius + inflation_ : 0};
    }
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
  ShortestPath solve() {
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

 private:
  static constexpr std::uint32_t kStart = 0, kGoal = 1;

  static InflatedObstacle inflated(const Obstacle& o, double inflation) {
    InflatedObstacle io;
    io.shape = &o;
    io.prepared = PreparedObstacle(o);
    io.inflation = inflation;
    if (o.shape == ObstacleShape::circle) {
      const double r = o.radius + inflation;
      io.box = {{o.center.x - r, o.center.y - r}, {o.center.x + r, o.center.y + r}};
    } else {
      io.frame = RectangleFrame(o);
      for (int su = -1; su <= 1; su += 2)
        for (int sv = -1; sv <= 1; sv += 2) io.box.include(io.frame.corner(su, sv));
      io.box = io.box.padded(inflation);
    }
    return io;
  }

  // The obstacles' boxes, padded: the grid lists an obstacle in the cells of its box.
  static ScratchVector<Box> padded_boxes(const ScratchVector<InflatedObstacle>& obstacles,
                                         double pad) {
    ScratchVector<Box> boxes;
    boxes.reserve(obstacles.size());
    for (const InflatedObstacle& o : obstacles) boxes.push_back(o.box.padded(pad));
    return boxes;
  }

  static Box map_extent(const Problem& problem, const ScratchVector<InflatedObstacle>& obstacles) {
    Box extent;
    extent.include(problem.start);
    extent.include(problem.goal);
    if (problem.bounds) {
      extent.include(problem.bounds->min);
      extent.include(problem.bounds->max);
    }
    for (const InflatedObstacle& o : obstacles) extent.include(o.box);
    return extent;
  }

  static double map_size(const Problem& problem, const ScratchVector<InflatedObstacle>& obstacles) {
    const Box e = map_extent(problem, obstacles);
    return std::max(e.hi.x - e.lo.x, e.hi.y - e.lo.y);
  }

  bool inside_bounds(Vec2d p) const {
    if (!problem_.bounds) return true;
    const Bounds& b = *problem_.bounds;
    return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y;
  }

  // Strictly inside the inflated obstacle k, deeper than `slack`.
  bool point_in_obstacle(Vec2d p, std::size_t k, double slack) const {
    return point_distance(p, obstacles_[k].prepared) < obstacles_[k].inflation - slack;
  }

  // Free of the active obstacles (of all of them with `every_obstacle`).
  bool point_is_free(Vec2d p, bool every_obstacle = false) const {
    return inside_bounds(p) &&
           !(every_obstacle ? grid_ : active_grid_).any_at_point(p, [&](std::uint32_t k) {
             return point_in_obstacle(p, k, tolerance_);
           });
  }

  bool segment_enters(Vec2d a, Vec2d b, std::size_t k, double slack) const {
    return segment_within(a, b, obstacles_[k].prepared, obstacles_[k].inflation - slack);
  }
  bool segment_enters(const SegmentProbe& s, std::size_t k, double slack) const {
    const PreparedObstacle& o = obstacles_[k].prepared;
    if (o.circle) return s.within(o.center, o.radius + obstacles_[k].inflation - slack);
    return segment_enters(s.a, s.b, k, slack);
  }

  // The segment enters some active inflated obstacle (any, with `every_obstacle`)
  // deeper than `slack`.
  bool segment_is_blocked(Vec2d a, Vec2d b, double slack, bool every_obstacle = false) {
    const SegmentProbe probe(a, b);
    return (every_obstacle ? grid_ : active_grid_).any_along_segment(a, b, [&](std::uint32_t k) {
      return segment_enters(probe, k, slack);
    });
  }

  // The segment, free of the obstacles of rounds <= after, enters one added since.
  bool segment_blocked_since(Vec2d a, Vec2d b, std::size_t after) {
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
      const Box& o = obstacles_[k].box;
      if (o.hi.x < span.lo.x || o.lo.x > span.hi.x || o.hi.y < span.lo.y || o.lo.y > span.hi.y)
        continue;
      if (segment_enters(probe, k, tolerance_)) return true;
    }
    return false;
  }

  // Activates the inactive obstacles the segment enters; true if there was one.
  bool activate_blockers_of_segment(Vec2d a, Vec2d b) {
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
  void activate(std::uint32_t k) {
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
  bool small_cluster(std::uint32_t first) {
    if (active_[first]) return false;
    cluster_members_.assign(1, first);
    std::size_t discs = discs_of(first);
    for (std::size_t i = 0; i < cluster_members_.size(); ++i)
      for (const std::uint32_t j : inactive_overlapping(cluster_members_[i])) {
        if (std::find(cluster_members_.begin(), cluster_members_.end(), j) !=
            cluster_members_.end())
          continue;
        cluster_members_.push_back(j);
        discs += discs_of(j);
        if (discs > kSmallCluster) return false;
      }
    return true;
  }

  // The discs obstacle k brings to the graph: a circle one, a rectangle its four corners.
  std::size_t discs_of(std::uint32_t k) const {
    return obstacles_[k].shape->shape == ObstacleShape::circle ? 1 : 4;
  }

  // The inactive obstacles whose inflated shapes overlap obstacle k's (cluster_near_).
  const ScratchVector<std::uint32_t>& inactive_overlapping(std::uint32_t k) {
    const InflatedObstacle& ok = obstacles_[k];
    ScratchVector<std::uint32_t>& near = cluster_near_;
    near.clear();
    grid_.for_each_in_box(ok.box.padded(ok.inflation), [&](std::uint32_t j) {
      if (!active_[j] && inflated_overlap(k, j)) near.push_back(j);
    });
    return near;
  }

  // Obstacle k joins the graph in the next round.
  void mark_active(std::uint32_t k) {
    if (active_[k]) return;
    active_[k] = 1;
    round_of_[k] = static_cast<std::uint32_t>(rounds_ + 1);
    activation_order_.push_back(k);
  }

  void activate_all() {
    for (std::uint32_t k = 0; k < obstacles_.size(); ++k) mark_active(k);
  }

  // Activates obstacle k and every obstacle its inflated shape overlaps, and so on:
  // a path blocked by one of a group of overlapping obstacles must go around the
  // group, so they are all needed (this saves rounds, never changes the answer).
  void activate_with_cluster(std::uint32_t first) {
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
  bool inflated_overlap(std::uint32_t k, std::uint32_t j) const {
    const InflatedObstacle& a = obstacles_[k];
    const InflatedObstacle& b = obstacles_[j];
    const Obstacle& sa = *a.shape;
    const Obstacle& sb = *b.shape;
    if (sa.shape == ObstacleShape::circle)
      return point_distance(sa.center, b.prepared) < sa.radius + a.inflation + b.inflation;
    if (sb.shape == ObstacleShape::circle)
      return point_distance(sb.center, a.prepared) < sb.radius + a.inflation + b.inflation;
    const RectangleFrame &fa = a.frame, &fb = b.frame;
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2)
        if (point_distance(fa.corner(su, sv), b.prepared) < a.inflation + b.inflation ||
            point_distance(fb.corner(su, sv), a.prepared) < a.inflation + b.inflation)
          return true;
    return segment_enters(fa.corner(1, 1), fa.corner(-1, -1), j, -a.inflation) ||
           segment_enters(fa.corner(1, -1), fa.corner(-1, 1), j, -a.inflation);
  }

  // The graph of this round's obstacles: the last round's graph, with the tangent
  // points and blocked ranges that the obstacles new in this round change, plus their
  // discs and the tangents from start and goal to them. Common tangents and arcs are
  // added as the search reaches the discs (expand()).
  void update_graph() {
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

  bool new_this_round(std::uint32_t k) const { return active_[k] && round_of_[k] == rounds_; }

  // Disc d of an earlier round: the parts of its circle that this round's obstacles
  // cover, and its tangent points inside them (they die).
  void block_by_new_obstacles(std::size_t d) {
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
    for (const std::uint32_t n : on_disc_[d]) {
      Node& node = nodes_[n];
      if (disc.fully_blocked) node.dead = true;
      for (std::size_t i = 0; i < near.size() && !node.dead; ++i)
        node.dead = point_in_obstacle(node.position, near[i], tolerance_);
    }
  }

  // The edges of the path found, start to goal.
  ScratchVector<std::uint32_t> route_edges() const {
    ScratchVector<std::uint32_t> route;
    for (std::uint32_t s = state_of(kGoal, -1); s != state_of(kStart, -1); s = via_state_[s])
      route.push_back(via_edge_[s]);
    std::reverse(route.begin(), route.end());
    return route;
  }

  // Activates the inactive obstacles that the path found enters (its segments or
  // arcs); true if there was one.
  bool activate_blockers_of_route() {
    bool found = false;
    ScratchVector<std::pair<double, double>> ranges;
    for (const std::uint32_t index : route_edges()) {
      const Edge& e = edges_[index];
      if (e.disc < 0) {
        found |= activate_blockers_of_segment(nodes_[e.from].position, nodes_[e.to].position);
        continue;
      }
      const Disc& disc = discs_[static_cast<std::size_t>(e.disc)];
      const double begin = nodes_[e.from].angle, span = e.length / disc.radius;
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

  // The discs of the obstacles new in this round.
  void build_discs() {
    const std::size_t first = discs_.size();
    ScratchVector<std::uint32_t>& added = cluster_stack_;
    added.assign(activation_order_.begin() + static_cast<long>(activated_upto_[rounds_ - 1]),
                 activation_order_.end());
    std::sort(added.begin(), added.end());
    if (lazy_discs_) {
      std::size_t more = 0;
      for (const std::uint32_t k : added) more += discs_of(k);
      discs_.reserve(discs_.size() + more);
    }
    for (const std::uint32_t k : added) {
      if (discs_.size() % kObstaclesPerClockRead == 0 && options_.deadline_passed()) {
        timed_out_ = true;
        return;
      }
      const Obstacle& o = *obstacles_[k].shape;
      first_disc_[k] = static_cast<std::uint32_t>(discs_.size());
      if (o.shape == ObstacleShape::circle) {
        Disc d;
        d.center = o.center;
        d.radius = o.radius + inflation_;
        d.obstacle = k;
        discs_.push_back(d);
        continue;
      }
      const RectangleFrame& f = obstacles_[k].frame;
      const double frame_angle = o.angle_deg * kPi / 180;
      // Corners ccw from (+u, +v); each one's outer quarter starts a quarter turn later.
      const int signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
      for (int c = 0; c < 4; ++c) {
        Disc d;
        d.center = f.corner(signs[c][0], signs[c][1]);
        d.radius = inflation_;
        d.obstacle = k;
        d.arc_begin = wrapped(frame_angle + c * kPi / 2);
        d.arc_span = kPi / 2;
        d.quarter_first = unit_at(d.arc_begin);
        d.quarter_second = unit_at(d.arc_begin + kPi / 2);
        d.outward = unit_at(frame_angle + c * kPi / 2 + kPi / 4);
        discs_.push_back(d);
      }
    }
    if (on_disc_.size() < discs_.size()) on_disc_.resize(discs_.size());
    if (disc_order_.size() < discs_.size()) disc_order_.resize(discs_.size());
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
  void ensure_built(std::size_t i) {
    Disc& d = discs_[i];
    if (d.built) return;
    d.built = true;
    if (d.radius > 0) {
      find_blocked_arcs(d);
    } else if (point_is_free(d.center)) {
      d.point_node = add_hub(d.center, static_cast<std::int32_t>(i));
    } else {
      d.fully_blocked = true;
    }
  }

  // The parts of the disc's circle inside other active inflated obstacles.
  void find_blocked_arcs(Disc& disc) {
    for_each_near(
        disc, [&](std::uint32_t k) { add_blocker(disc, k); }, true);
    index_blocked(disc);
  }

  // The disc's ranges inside active obstacle k, if it reaches into the circle.
  void add_blocker(Disc& disc, std::uint32_t k) {
    if (disc.fully_blocked) return;
    const std::size_t before = disc.blocked.size();
    disc.fully_blocked = add_blocked_ranges(disc, k, disc.blocked);
    if (disc.blocked.size() > before) disc.neighbours.push_back(k);
  }

  // Disc::deep_blocked for the ranges not yet in it. The slack, 1e-6 rad plus the
  // tolerance's angle, is above arc_overlaps()'s (an arc into a range by more is
  // blocked) and far above the rounding of the ranges' ends.
  void index_blocked(Disc& disc) const {
    const double slack = 1e-6 + tolerance_ / disc.radius;
    for (; disc.ranges_indexed < disc.blocked.size(); ++disc.ranges_indexed) {
      const auto [begin, span] = disc.blocked[disc.ranges_indexed];
      const double deep_span = span - 2 * slack;
      if (deep_span > 0)
        disc.deep_blocked.push_back(
            {unit_at(begin + slack), unit_at(begin + span - slack), deep_span > kPi});
    }
  }

  // Whether the direction lies in one of the disc's shrunk blocked ranges.
  static bool deep_in_a_blocked_range(const Disc& disc, Vec2d normal) {
    const auto cross = [](Vec2d a, Vec2d b) { return a.x * b.y - a.y * b.x; };
    for (const Disc::Sector& r : disc.deep_blocked) {
      const bool inside = r.wide ? !(cross(r.last, normal) >= 0 && cross(normal, r.first) >= 0)
                                 : cross(r.first, normal) > 0 && cross(normal, r.last) > 0;
      if (inside) return true;
    }
    return false;
  }

  template <class Visit>
  void for_each_near(const Disc& disc, Visit&& visit, bool active_only = false) {
    Box reach;
    reach.include(disc.center);
    reach = reach.padded(disc.radius);
    (active_only ? active_grid_ : grid_).for_each_in_box(reach, [&](std::uint32_t k) {
      if (k != disc.obstacle) visit(k);
    });
  }

  // The disc's circle inside the inflated obstacle k: cut the circle where it crosses
  // k's boundary and test the middle of every piece. True when all of it is inside.
  bool add_blocked_ranges(const Disc& disc, std::size_t k,
                          ScratchVector<std::pair<double, double>>& ranges) {
    const Obstacle& o = *obstacles_[k].shape;
    const double inflation = obstacles_[k].inflation;
    if (point_distance(disc.center, obstacles_[k].prepared) >= disc.radius + inflation - tolerance_)
      return false;
    ScratchVector<double>& cuts = cuts_;
    cuts.clear();
    if (o.shape == ObstacleShape::circle) {
      add_circle_crossings(disc.center, disc.radius, o.center, o.radius + inflation, cuts);
    } else {
      const RectangleFrame& f = obstacles_[k].frame;
      const double side_u = f.half_width + inflation, side_v = f.half_height + inflation;
      for (int s = -1; s <= 1; s += 2) {
        add_line_crossings(disc.center, disc.radius, (f.center + (f.axis_u * (s * side_u))),
                           f.axis_v, cuts);
        add_line_crossings(disc.center, disc.radius, (f.center + (f.axis_v * (s * side_v))),
                           f.axis_u, cuts);
        for (int t = -1; t <= 1; t += 2)
          if (inflation > 0)
            add_circle_crossings(disc.center, disc.radius, f.corner(s, t), inflation, cuts);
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

  std::uint32_t add_node(const Node& node) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(node);
    for (int sense = 0; sense < 2; ++sense) {
      distance_.push_back(kInfinity);
      via_edge_.push_back(kNoEdge);
      via_state_.push_back(0);
      settled_.push_back(0);
    }
    if (node.disc >= 0 && node.hub < 0)
      on_disc_[static_cast<std::size_t>(node.disc)].push_back(index);
    return index;
  }

  // Start, goal and corner points: nodes with any number of segments.
  std::uint32_t add_hub(Vec2d position, std::int32_t disc) {
    Node node;
    node.position = position;
    node.disc = disc;
    node.hub = static_cast<std::int32_t>(hubs_++);
    if (hub_segments_.size() < hubs_) hub_segments_.emplace_back();
    return add_node(node);
  }

  // Whether a tangent touching disc j in the unit direction `normal` from its centre
  // may touch it on the free boundary: on a corner's quarter, inside the bounds, not
  // deep in a blocked range (segment_is_free_now() does the rest).
  bool tangent_point_is_free(std::size_t j, Vec2d normal) const {
    const Disc& disc = discs_[j];
    if (disc.radius == 0) return disc.point_node != kNoNode;
    if (disc.arc_span < kTwoPi && (dot(normal, disc.quarter_first) < -kQuadrantSlack ||
                                   dot(normal, disc.quarter_second) < -kQuadrantSlack))
      return false;
    return !deep_in_a_blocked_range(disc, normal) &&
           inside_bounds(disc.center + (normal * disc.radius));
  }

  std::uint32_t tangent_node(std::size_t j, Vec2d normal) {
    const Disc& disc = discs_[j];
    if (disc.radius == 0) return disc.point_node;
    Node node;
    node.position = disc.center + (normal * disc.radius);
    node.disc = static_cast<std::int32_t>(j);
    node.angle = wrapped(angle_of(normal));
    return add_node(node);
  }

  void attach(std::uint32_t n, std::uint32_t edge) {
    Node& node = nodes_[n];
    if (node.hub >= 0)
      hub_segments_[static_cast<std::size_t>(node.hub)].push_back(edge);
    else
      node.segment = edge;
  }

  // Whether the segment is free of the active obstacles. A tangent segment is made
  // only if it is: on crowded maps most tangents between the circles near a path are
  // blocked (86 % of those checked on the 181-200-circle maps), and a blocked one would
  // cost two nodes, places in two circles' arcs and search time (route 0.70 -> 0.50 ms
  // there, though more segments are checked). Blocked stays blocked as obstacles join.
  bool segment_is_free_now(Vec2d a, Vec2d b) {
    ++segments_checked_;
    if (in_a_shadow(a, b)) return false;
    return !segment_is_blocked(a, b, tolerance_);
  }

  // Whether the segment, from or to the viewer of the last reachable_discs() (during
  // expand() and the endpoints' tangents), lies on a line of the viewer's circle in a
  // shadow whose obstacle lies nearer the viewer than the segment's far end: then it is
  // blocked (see Shadow), as segment_is_blocked() would find, only sooner.
  bool in_a_shadow(Vec2d a, Vec2d b) const {
    if (!viewing_) return false;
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
    for (const ShadowRange& r : bucket) {
      if (r.reach > reach) break;
      if (wrapped(theta - r.begin) <= r.span) return true;
    }
    return false;
  }

  // The same for a common tangent of discs a and b, tried first against the obstacles
  // that reach into them: near its ends, where most blocked tangents are blocked
  // (181-200-circle maps: route 0.40 -> 0.38 ms).
  bool tangent_is_free_now(Vec2d p, Vec2d q, const Disc& a, const Disc& b) {
    const SegmentProbe probe(p, q);
    for (const Disc* disc : {&a, &b})
      for (const std::uint32_t k : disc->neighbours)
        if (segment_enters(probe, k, tolerance_)) {
          ++segments_checked_;
          return false;
        }
    return segment_is_free_now(p, q);
  }

  // Adds the segment between nodes a and b, which segment_is_free_now() accepted.
  void add_segment(std::uint32_t a, std::uint32_t b) {
    Edge e;
    e.from = a;
    e.to = b;
    e.checked_round = static_cast<std::uint8_t>(rounds_);
    e.length = distance_between(nodes_[a].position, nodes_[b].position);
    set_leave_sense(a, b);
    set_leave_sense(b, a);
    edges_.push_back(e);
    attach(a, static_cast<std::uint32_t>(edges_.size() - 1));
    attach(b, static_cast<std::uint32_t>(edges_.size() - 1));
  }

  // Leaving tangent point n towards `other` goes on round n's circle ccw when the
  // segment turns left of the radius out to n.
  void set_leave_sense(std::uint32_t n, std::uint32_t other) {
    Node& node = nodes_[n];
    if (node.hub >= 0 || node.disc < 0) return;
    const Vec2d out = node.position - discs_[static_cast<std::size_t>(node.disc)].center;
    const Vec2d along = nodes_[other].position - node.position;
    const double turn = out.x * along.y - out.y * along.x;
    node.leave_sense = static_cast<std::int8_t>(turn > 0 ? 1 : turn < 0 ? -1 : 0);
  }

  // The two tangents from a free point (start or goal) to disc j.
  void add_tangents(std::uint32_t endpoint, std::size_t j) {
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
      if (tangent_point_is_free(j, normal) &&
          segment_is_free_now(nodes_[endpoint].position, disc.center + (normal * disc.radius)))
        add_segment(endpoint, tangent_node(j, normal));
      if (across == 0) break;
    }
  }

  // The outer and inner common tangents of discs i and j.
  void add_bitangents(std::size_t i, std::size_t j) {
    ensure_built(i);
    ensure_built(j);
    const Disc& a = discs_[i];
    const Disc& b = discs_[j];
    if (a.fully_blocked || b.fully_blocked) return;
    if (a.radius == 0 && b.radius == 0) {
      if (segment_is_free_now(a.center, b.center)) add_segment(a.point_node, b.point_node);
      return;
    }
    const Vec2d offset = b.center - a.center;
    const double d = norm(offset);
    if (!(d > 0)) return;
    const Vec2d u = offset * (1 / d), v{-u.y, u.x};
    // A point disc has one tangent pair only: outer and inner coincide.
    const int kinds = a.radius == 0 || b.radius == 0 ? 1 : 2;
    for (int kind = 0; kind < kinds; ++kind) {
      // Outer: both touch on the normal's side; inner: b on the opposite side.
      const double b_side = kind == 0 ? 1 : -1;
      double along = (a.radius - b_side * b.radius) / d;
      if (std::fabs(along) > 1) {
        if (std::fabs(along) > 1 + 1e-12) continue;  // one disc holds the other, or overlap
        along = along > 0 ? 1 : -1;
      }
      const double across = std::sqrt(1 - along * along);
      for (const double side : {-1.0, 1.0}) {
        const Vec2d normal = (u * along) + (v * (side * across));
        const Vec2d normal_b = normal * b_side;
        const Vec2d p = a.center + (normal * a.radius), q = b.center + (normal_b * b.radius);
        // A tangent in a shadow is blocked whatever its ends (the cheaper test first).
        if (in_a_shadow(p, q)) {
          ++segments_checked_;
        } else if (tangent_point_is_free(i, normal) && tangent_point_is_free(j, normal_b) &&
                   tangent_is_free_now(p, q, a, b)) {
          add_segment(tangent_node(i, normal), tangent_node(j, normal_b));
        }
        if (across == 0) break;
      }
    }
  }

  // Whether the arc [begin, begin + span) overlaps one of the ranges by more than the
  // tolerance.
  bool arc_overlaps(const Disc& disc, double begin, double span,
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

  bool arc_is_blocked(const Disc& disc, double begin, double span) const {
    if (arc_overlaps(disc, begin, span, disc.blocked)) return true;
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
  // (reachable_discs()): pairing j with every disc made the search quadratic in the
  // obstacles. The pairs are made in the same order either way, so the graph and the
  // path are the same.
  void expand(std::size_t j) {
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

  // The tangent lines of a circle in direction theta (unit u) are the two lines
  // {centre + s n + t u}, s = +-radius, n = u turned a quarter left, that leave their
  // tangent points at t = 0. A disc (c, rho) held in an active inflated obstacle, with
  // rho less two tolerances, blocks the line of side s when |(c - centre) . n - s| < rho
  // and (c - centre) . u >= 0: a segment along the line from t = 0 to a point farther
  // than |c - centre| + rho from the centre passes within rho of c (at the foot of c,
  // which it contains), so it enters the obstacle deeper than the tolerance. With
  // w = c - centre at angle phi and alpha = phi - theta, that is
  // s - rho < |w| sin(alpha) < s + rho, |alpha| <= pi / 2: one range of theta (when
  // |w| > |s| + rho), the disc's shadow on that side.
  // A shadow's range of theta on one side, and its reach.
  struct ShadowRange {
    double begin, span, reach;
  };
  struct Shadow {
    Vec2d center;
    double radius;  // rho, less the margin
    double reach;   // |c - centre| + rho
    bool operator>(const Shadow& other) const { return reach > other.reach; }
  };
  static double box_distance(const Box& b, Vec2d p) {
    const double dx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x});
    const double dy = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
    return std::hypot(dx, dy);
  }

  // reachable_: the discs that a tangent segment from the circle (centre, radius; 0: a
  // point) may reach free, a superset of them. The cells of the active grid are visited
  // ring by ring about the centre's cell, their obstacles met: their discs listed, their
  // shadows kept. After each ring, what is left of the grid (up to four boxes beside the
  // square of rings visited) holds every obstacle not met; when, on each side, every line
  // from the circle that may meet those boxes lies in the shadows of obstacles that lie
  // nearer the centre than the boxes do, every segment to a disc not met is blocked.
  // False when that did not happen within `most_cells` cells: any disc may be reached.
  bool reachable_discs(Vec2d center, double radius, double most_cells) {
    reachable_.clear();
    pending_shadows_.clear();
    const int sides = radius > 0 ? 2 : 1;
    for (auto& side : shadow_ranges_) side.clear();
    for (auto& side : shadow_buckets_)
      for (auto& bucket : side) bucket.clear();
    viewer_center_ = center;
    viewer_radius_ = radius;
    const double margin = 2 * tolerance_;
    const auto later = std::greater<>();
    const auto add_shadow = [&](Vec2d c, double rho) {
      rho -= margin;
      if (!(rho > 0)) return;
      pending_shadows_.push_back({c, rho, norm(c - center) + rho});
      std::push_heap(pending_shadows_.begin(), pending_shadows_.end(), later);
    };
    const auto meet = [&](std::uint32_t k) {
      const CircleOrNot& c = circle_of_[k];
      const std::uint32_t first = first_disc_[k];
      if (c.radius > 0) {
        if (first != kNoDisc) reachable_.push_back(first);
        add_shadow(c.center, c.radius);
        return;
      }
      if (first != kNoDisc)
        for (std::uint32_t i = 0; i < 4; ++i) reachable_.push_back(first + i);
      const InflatedObstacle& o = obstacles_[k];
      // A rounded rectangle holds the discs of radius (shorter half side + inflation)
      // centred on its long axis up to (longer - shorter half side) from its centre.
      const RectangleFrame& f = o.frame;
      const bool wide = f.half_width >= f.half_height;
      const double shorter = wide ? f.half_height : f.half_width;
      const double along = (wide ? f.half_width : f.half_height) - shorter;
      const Vec2d axis = wide ? f.axis_u : f.axis_v;
      const double rho = shorter + o.inflation;
      if (!(rho > margin)) return;
      const int pieces =
          std::min(kMostShadowDiscs - 1, static_cast<int>(std::ceil(2 * along / rho)));
      for (int i = 0; i <= pieces; ++i) {
        const double u = pieces > 0 ? -along + 2 * along * i / pieces : 0;
        add_shadow(f.center + (axis * u), rho);
      }
    };
    // The shadows of the obstacles met whose discs lie within `distance`.
    const auto promote = [&](double distance) {
      while (!pending_shadows_.empty() && pending_shadows_.front().reach <= distance) {
        std::pop_heap(pending_shadows_.begin(), pending_shadows_.end(), later);
        const Shadow sh = pending_shadows_.back();
        pending_shadows_.pop_back();
        const Vec2d w = sh.center - center;
        const double d = norm(w), phi = angle_of(w);
        for (int side = 0; side < sides; ++side) {
          const double s = side == 0 ? radius : -radius;
          if (!(d > std::fabs(s) + sh.radius)) continue;
          const double low = std::asin((s - sh.radius) / d), high = std::asin((s + sh.radius) / d);
          add_range(shadow_ranges_[side], wrapped(phi - high), high - low);
          add_to_buckets(side, {wrapped(phi - high), high - low, sh.reach});
        }
      }
    };
    // Every line from the circle that may meet the box (at `distance` > radius) is in
    // the shadows: the box's angles seen from the centre, widened by asin(radius /
    // distance) (a point q on the line of side s in direction theta has
    // |angle(q - centre) - theta| <= asin(|s| / |q - centre|)).
    const auto shadowed = [&](const Box& box, double distance) {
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
      for (int side = 0; side < sides; ++side)
        if (!range_covered(shadow_ranges_[side], wrapped(begin), span)) return false;
      return true;
    };
    BoxGrid& grid = active_grid_;
    const int columns = grid.columns(), rows = grid.rows();
    const double cell = grid.cell_size();
    const Vec2d origin = grid.origin();
    const auto at_x = [&](int x) { return origin.x + x * cell; };
    const auto at_y = [&](int y) { return origin.y + y * cell; };
    const auto cell_of = [](double t, int count) {
      return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(count - 1)));
    };
    const int cx = cell_of((center.x - origin.x) / cell, columns);
    const int cy = cell_of((center.y - origin.y) / cell, rows);
    // A cell is met unless it is shadowed (as a disc about its middle holding it, a
    // test cheaper than the box's corners: tan bounds asin from above).
    const double half_diagonal = cell * std::sqrt(0.5);
    const auto visit = [&](int x, int y) {
      if (grid.items_in_cell(x, y) == 0) return;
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
          for (int side = 0; side < sides && covered; ++side)
            covered = range_covered(shadow_ranges_[side], wrapped(toward - widen), 2 * widen);
          if (covered) return;
        }
      }
      grid.visit_cell(x, y, meet);
    };
    grid.begin_visits();
    double cells = 0;
    for (int r = 0;; ++r) {
      const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
      const int vx0 = std::max(x0, 0), vx1 = std::min(x1, columns - 1);
      const int vy0 = std::max(y0, 0), vy1 = std::min(y1, rows - 1);
      if (r == 0) {
        grid.visit_cell(cx, cy, meet);
      } else {
        // The shadows that lie nearer than every cell of the ring.
        promote(std::max(0.0, std::min({center.x - at_x(x0 + 1), at_x(x1) - center.x,
                                        center.y - at_y(y0 + 1), at_y(y1) - center.y})));
        if (y0 >= 0)
          for (int x = vx0; x <= vx1; ++x) visit(x, y0);
        if (y1 < rows)
          for (int x = vx0; x <= vx1; ++x) visit(x, y1);
        for (int y = std::max(y0 + 1, 0); y <= std::min(y1 - 1, rows - 1); ++y) {
          if (x0 >= 0) visit(x0, y);
          if (x1 < columns) visit(x1, y);
        }
      }
      cells += 8.0 * r + 1;
      // The grid beyond the square: below and above it (full width), left and right
      // of it (the square's height).
      Box rest[4];
      int count = 0;
      const double gx0 = at_x(0), gx1 = at_x(columns), gy0 = at_y(0), gy1 = at_y(rows);
      const double sx0 = at_x(vx0), sx1 = at_x(vx1 + 1), sy0 = at_y(vy0), sy1 = at_y(vy1 + 1);
      if (y0 > 0) rest[count++] = {{gx0, gy0}, {gx1, sy0}};
      if (y1 < rows - 1) rest[count++] = {{gx0, sy1}, {gx1, gy1}};
      if (x0 > 0) rest[count++] = {{gx0, sy0}, {sx0, sy1}};
      if (x1 < columns - 1) rest[count++] = {{sx1, sy0}, {gx1, sy1}};
      if (count == 0) return true;  // every cell visited
      double nearest = kInfinity;
      for (int i = 0; i < count; ++i) nearest = std::min(nearest, box_distance(rest[i], center));
      promote(nearest);
      bool all_shadowed = true;
      for (int i = 0; i < count && all_shadowed; ++i)
        all_shadowed = shadowed(rest[i], box_distance(rest[i], center));
      if (all_shadowed) return true;
      if (cells > most_cells) return false;
    }
  }

  // A shadow's range [begin, begin + span] of theta on one side, in the buckets it meets
  // (in the order the shadows were promoted: by reach).
  void add_to_buckets(int side, const ShadowRange& range) {
    const double width = kTwoPi / kShadowBuckets;
    const auto first = static_cast<std::size_t>(range.begin / width);
    const auto pieces = std::min<std::size_t>(
        kShadowBuckets, static_cast<std::size_t>((range.begin + range.span) / width) - first + 1);
    for (std::size_t i = 0; i < pieces; ++i)
      shadow_buckets_[side][(first + i) % kShadowBuckets].push_back(range);
  }

  // Disjoint ranges [begin, end] sorted, within [0, 2 pi]: adds [begin, begin + span]
  // (wrapped), merging the ranges it meets.
  static void add_range(ScratchVector<std::pair<double, double>>& ranges, double begin,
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
  static bool range_covered(const ScratchVector<std::pair<double, double>>& ranges, double begin,
                            double span) {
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

  // Arcs between consecutive nodes on the circle, where the arc is on the free boundary.
  // The circle's nodes are kept sorted from round to round: new ones are merged in,
  // dead ones leave, and only arcs whose ends changed (or, after new blocked ranges,
  // all of them) are worked out again.
  void add_arcs(std::size_t j) {
    Disc& disc = discs_[j];
    const std::vector<std::uint32_t>& on_disc = on_disc_[j];
    const bool added = on_disc.size() > disc.sorted_upto;
    if (disc.arcs_built && !disc.arcs_stale && !added) return;
    const bool recheck = disc.arcs_stale;
    disc.arcs_built = true;
    disc.arcs_stale = false;
    std::vector<std::pair<double, std::uint32_t>>& order = disc_order_[j];
    if (recheck)
      order.erase(std::remove_if(order.begin(), order.end(),
                                 [&](const auto& entry) { return nodes_[entry.second].dead; }),
                  order.end());
    const std::size_t old_size = order.size();
    for (std::size_t i = disc.sorted_upto; i < on_disc.size(); ++i) {
      const std::uint32_t n = on_disc[i];
      if (nodes_[n].dead) continue;
      double along = wrapped(nodes_[n].angle - disc.arc_begin);
      if (along > disc.arc_span) along = along > kPi ? 0 : disc.arc_span;  // quadrant slack
      nodes_[n].angle = wrapped(disc.arc_begin + along);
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
    if (disc.radius == 0) return;
    if (order.size() < 2) {
      for (const auto& entry : order)
        nodes_[entry.second].arcs[0] = nodes_[entry.second].arcs[1] = kNoEdge;
      return;
    }
    const bool closed = disc.arc_span == kTwoPi;
    if (!closed) {
      nodes_[order.front().second].arcs[0] = kNoEdge;
      nodes_[order.back().second].arcs[1] = kNoEdge;
    }
    const std::size_t arcs = closed ? order.size() : order.size() - 1;
    for (std::size_t i = 0; i < arcs; ++i) {
      const auto& [along_from, from] = order[i];
      const auto& [along_to, to] = order[(i + 1) % order.size()];
      const std::uint32_t existing = nodes_[from].arcs[1];
      const bool same = existing != kNoEdge && edges_[existing].to == to;
      if (same && !recheck) continue;
      const double span =
          i + 1 < order.size() ? along_to - along_from : kTwoPi - along_from + along_to;
      if (arc_is_blocked(disc, wrapped(disc.arc_begin + along_from), span)) {
        nodes_[from].arcs[1] = kNoEdge;
        nodes_[to].arcs[0] = kNoEdge;
        continue;
      }
      if (same) continue;
      Edge e;
      e.from = from;
      e.to = to;
      e.length = disc.radius * span;
      e.disc = static_cast<std::int32_t>(j);
      e.state = EdgeState::free;
      edges_.push_back(e);
      const auto index = static_cast<std::uint32_t>(edges_.size() - 1);
      nodes_[from].arcs[1] = index;  // ccw from `from`
      nodes_[to].arcs[0] = index;    // cw from `to`
    }
  }

  // Search states: a hub has one (2 n); a tangent point two, one for each way round its
  // circle that the path is going (2 n for cw, 2 n + 1 for ccw).
  static std::uint32_t state_of(std::uint32_t n, int sense) { return 2 * n + (sense > 0 ? 1 : 0); }

  // A* from start to goal over taut paths only: a shortest path is smooth where it
  // touches a circle, so after arriving along a segment it goes on round the circle
  // the way it was heading, and it leaves along a segment only when that segment
  // goes on the same way. This prunes the arcs and segments no shortest path takes.
  // A segment made in an earlier round is checked against the obstacles added since
  // when it would improve a state.
  void search() {
    const Vec2d goal = problem_.goal;
    const auto later = std::greater<OpenEntry>();  // a min-heap on f
    open_.clear();
    distance_[state_of(kStart, -1)] = 0;
    open_.push_back({distance_between(problem_.start, goal), state_of(kStart, -1)});
    // Reaching `next` by edge `index` in state `to` from state `from`.
    const auto relax = [&](std::uint32_t from, std::uint32_t index, std::uint32_t next,
                           std::uint32_t to) {
      if (settled_[to]) return;
      Edge& e = edges_[index];
      const double through = distance_[from] + e.length;
      if (!(through < distance_[to])) return;
      if (e.disc < 0 && e.state == EdgeState::free && e.checked_round < rounds_) {
        ++segments_checked_;
        const bool blocked =
            segment_blocked_since(nodes_[e.from].position, nodes_[e.to].position, e.checked_round);
        e.state = blocked ? EdgeState::blocked : EdgeState::free;
        e.checked_round = static_cast<std::uint8_t>(rounds_);
      }
      if (e.state == EdgeState::blocked) return;
      distance_[to] = through;
      via_edge_[to] = index;
      via_state_[to] = from;
      open_.push_back(
          {through + options_.heuristic_weight * distance_between(nodes_[next].position, goal),
           to});
      std::push_heap(open_.begin(), open_.end(), later);
    };
    // Along a segment: a tangent point is reached heading round its circle against
    // the way its segment leaves (either way for a segment without length).
    const auto relax_segment = [&](std::uint32_t from, std::uint32_t n, std::uint32_t index) {
      const Edge& e = edges_[index];
      const std::uint32_t next = e.from == n ? e.to : e.from;
      const Node& other = nodes_[next];
      if (other.dead) return;
      if (other.hub >= 0) {
        relax(from, index, next, state_of(next, -1));
      } else if (other.leave_sense != 0) {
        relax(from, index, next, state_of(next, -other.leave_sense));
      } else {
        relax(from, index, next, state_of(next, -1));
        relax(from, index, next, state_of(next, 1));
      }
    };
    std::size_t popped = 0;
    while (!open_.empty()) {
      if (++popped % kStatesPerClockRead == 0 && options_.deadline_passed()) {
        timed_out_ = true;
        return;
      }
      std::pop_heap(open_.begin(), open_.end(), later);
      const std::uint32_t s = open_.back().second;
      open_.pop_back();
      if (settled_[s]) continue;
      settled_[s] = 1;
      const std::uint32_t n = s / 2;
      if (n == kGoal) break;
      const std::int32_t disc = nodes_[n].disc;
      if (disc >= 0 && discs_[static_cast<std::size_t>(disc)].expanded_round != rounds_) {
        expand(static_cast<std::size_t>(disc));
        if (timed_out_) return;
      }
      const Node& node = nodes_[n];
      if (node.hub >= 0) {
        ScratchVector<std::uint32_t>& segments = incident_;
        const std::vector<std::uint32_t>& hub = hub_segments_[static_cast<std::size_t>(node.hub)];
        segments.assign(hub.begin(), hub.end());
        for (const std::uint32_t index : segments) relax_segment(s, n, index);
        continue;
      }
      const int sense = s % 2 ? 1 : -1;
      // arcs[1] runs ccw from n, arcs[0] arrives ccw at n (so runs cw from it).
      const std::uint32_t arc = sense > 0 ? node.arcs[1] : node.arcs[0];
      const std::uint32_t segment = node.segment;
      const bool may_leave = node.leave_sense == 0 || node.leave_sense == sense;
      if (arc != kNoEdge) {
        const Edge& e = edges_[arc];
        const std::uint32_t next = e.from == n ? e.to : e.from;
        if (!nodes_[next].dead) relax(s, arc, next, state_of(next, sense));
      }
      if (segment != kNoEdge && may_leave) relax_segment(s, n, segment);
    }
  }

  // A node's point for the polyline: moved out of its obstacle by the safety margin.
  Vec2d polyline_point(std::uint32_t n) const {
    const Node& node = nodes_[n];
    if (n == kStart || n == kGoal) return node.position;
    Vec2d p = node.position;
    if (node.disc >= 0) {
      const Disc& disc = discs_[static_cast<std::size_t>(node.disc)];
      if (disc.radius > 0)
        p = disc.center + (unit_at(node.angle) * (disc.radius + margin_));
      else
        p = p + (disc.outward * margin_);
    }
    return clamped_to_bounds(p);
  }

  Vec2d clamped_to_bounds(Vec2d p) const {
    if (!problem_.bounds) return p;
    const Bounds& b = *problem_.bounds;
    return {std::clamp(p.x, b.min.x, b.max.x), std::clamp(p.y, b.min.y, b.max.y)};
  }

  // The polygon circumscribed about the arc, on a circle `margin_` outside it: each of its
  // pieces is tangent to that circle, so none enters the inflated obstacle. More pieces
  // when the polygon's bulge clips a neighbouring obstacle or leaves the bounds.
  void append_arc(const Disc& disc, double begin, double turn, Vec2d end,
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

  void trace_back(ShortestPath& result) {
    const ScratchVector<std::uint32_t> route = route_edges();
    // Built in scratch memory, then copied out once.
    ScratchVector<Vec2d> vertices{problem_.start}, polyline{problem_.start};
    std::uint32_t at = kStart;
    for (const std::uint32_t index : route) {
      const Edge& e = edges_[index];
      const bool forward = e.from == at;
      const std::uint32_t next = forward ? e.to : e.from;
      const Vec2d end = polyline_point(next);
      if (e.disc >= 0) {
        const Disc& disc = discs_[static_cast<std::size_t>(e.disc)];
        const double span = e.length / disc.radius;
        if (forward)
          append_arc(disc, nodes_[e.from].angle, span, end, polyline);
        else
          append_arc(disc, nodes_[e.to].angle, -span, end, polyline);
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

  const Problem& problem_;
  const ShortestPathOptions& options_;
  const double inflation_;
  ScratchVector<InflatedObstacle> obstacles_;
  double tolerance_ = 0;
  double margin_ = 0;
  // About two cells per obstacle: few obstacles per cell, short walks along segments.
  static constexpr int kMaxGridCells = 1024;  // per side
  BoxGrid grid_;                              // every obstacle
  BoxGrid active_grid_;                       // the active ones, from the start of each round
  ScratchVector<Disc> discs_;
  SearchArrays& arrays_;
  std::vector<Node>& nodes_;
  std::vector<Edge>& edges_;
  std::vector<double>& distance_;
  std::vector<std::uint32_t>& via_edge_;
  std::vector<std::uint32_t>& via_state_;
  std::vector<char>& settled_;
  std::vector<OpenEntry>& open_;
  ScratchVector<std::uint32_t> incident_;
  std::vector<std::vector<std::uint32_t>>& on_disc_;  // tangent nodes of each disc
  // Each disc's live tangent nodes, ccw from its arc's beginning: (angle along, node).
  std::vector<std::vector<std::pair<double, std::uint32_t>>>& disc_order_;
  ScratchVector<std::pair<double, std::uint32_t>> merged_;
  std::vector<std::vector<std::uint32_t>>& hub_segments_;  // segments of each hub
  std::size_t hubs_ = 0;
  ScratchVector<double> cuts_;
  ScratchVector<Vec2d> polygon_;  // append_arc()'s
  ScratchVector<char> active_;
  ScratchVector<std::uint32_t> round_of_;          // of each active obstacle: when it joined
  ScratchVector<std::uint32_t> activation_order_;  // active obstacles, by round
  ScratchVector<std::size_t> activated_upto_;      // per round: active obstacles up to it
  std::size_t rounds_ = 0;
  ScratchVector<std::uint32_t> cluster_stack_, cluster_near_, cluster_members_;
  std::size_t segments_checked_ = 0;
  ScratchVector<std::uint32_t> first_disc_;
  // Each obstacle's inflated circle (radius 0 for a rectangle), packed for
  // reachable_discs().
  struct CircleOrNot {
    Vec2d center;
    double radius;
  };
  ScratchVector<CircleOrNot> circle_of_;  // of each obstacle with discs (kNoDisc: none)
  // reachable_discs()'s
  ScratchVector<std::uint32_t> reachable_;
  ScratchVector<Shadow> pending_shadows_;
  ScratchVector<std::pair<double, double>> shadow_ranges_[2];
  static constexpr std::size_t kShadowBuckets = 64;
  ScratchVector<ShadowRange> shadow_buckets_[2][kShadowBuckets];
  bool viewing_ = false;  // in_a_shadow() applies
  Vec2d viewer_center_{};
  double viewer_radius_ = 0;

  bool timed_out_ = false;
  // A large map: every obstacle from the first round, discs built lazily.
  const bool lazy_discs_;
};

}  // namespace

ShortestPath shortest_path(const Problem& problem, const ShortestPathOptions& options) {
  if (!std::isfinite(options.extra_clearance) || options.extra_clearance < 0)
    throw InvalidInput("extra_clearance", "must be finite and >= 0");
  if (!std::isfinite(options.heuristic_weight) || options.heuristic_weight < 1)
    throw InvalidInput("heuristic_weight", "must be finite and >= 1");
  SearchArraysLease lease;
  // A large map's search works in an arena of its own, given back when it ends: the
  // plan's arena would keep every search's memory (auto mode searches up to four
  // routes) until the plan ends.
  std::optional<detail::ScratchScope> own_arena;
  if (problem.obstacles.size() > kIncrementalObstacles) own_arena.emplace();
  return ShortestPathSolver(problem, options, lease.arrays()).solve();
}

}  // namespace homotopath
