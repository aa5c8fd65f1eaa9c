// Internal: the route search's tangent graph and its solver, shared by the files of the
// search (src/geometry/): shortest_path.cpp (the entry point and the rounds of the
// growing obstacle set), tangent_graph.cpp (discs, tangent segments and arcs),
// shadow_pruning.cpp (the discs a tangent from a circle may reach on a crowded map) and
// tangent_graph_search.cpp (A* over taut paths and the polyline traced back).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/box_grid.hpp"
#include "homotopath/distance.hpp"
#include "homotopath/shortest_path.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath::detail::tangent_graph {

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
// round: a path must go round all of it, and taking it at once saves the rounds that
// would find its members one by one. Big clusters wait: in dense fields most of a big
// cluster is far from the path. 16 is where the dense circle suites search fastest
// (smaller sizes save fewer rounds, larger ones add discs the path never nears).
constexpr std::size_t kSmallCluster = 16;
// A disc expanded with more discs than this to pair with pairs only with those it may
// reach (ShortestPathSolver::reachable_discs()); below, the search for them costs more
// than it saves.
constexpr std::size_t kPairWithEveryDisc = 1024;
constexpr std::size_t kIncrementalObstacles = 5000;
// reachable_discs()'s shadows of a rectangle: the discs held along its long axis, as
// stadiums at most this many of the discs' radii long (long ones cast shadows sooner,
// short ones are cheaper: 8 is where the shipped maze searches fastest), at most
// kMostShadowPieces of them.
constexpr double kStadiumLength = 8;
constexpr int kMostShadowPieces = 16;
constexpr std::uint32_t kNoDisc = std::numeric_limits<std::uint32_t>::max();
// The clock is read once per this many tangent pairs, and per this many search states.
constexpr std::size_t kPairsPerClockRead = 64;
constexpr std::size_t kStatesPerClockRead = 64;
constexpr std::size_t kDiscsPerClockRead = 256;
constexpr std::size_t kObstaclesPerClockRead = 1024;

inline double distance_between(Vec2d a, Vec2d b) {
  return norm(a - b);
}
inline Vec2d unit_at(double angle) {
  return {std::cos(angle), std::sin(angle)};
}
inline double angle_of(Vec2d a) {
  return std::atan2(a.y, a.x);
}

// The angle in [0, 2 pi).
inline double wrapped(double angle) {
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
  explicit RectangleFrame(const Obstacle& obstacle)
      : center(obstacle.center),
        axis_u(unit_at(obstacle.angle_deg * kPi / 180)),
        axis_v{-axis_u.y, axis_u.x},
        half_width(obstacle.size.x / 2),
        half_height(obstacle.size.y / 2) {}
  // The same frame from the prepared shape's sine and cosine (the same bits).
  explicit RectangleFrame(const PreparedObstacle& obstacle)
      : center(obstacle.center),
        axis_u{obstacle.cos_angle, obstacle.sin_angle},
        axis_v{-axis_u.y, axis_u.x},
        half_width(obstacle.half_width),
        half_height(obstacle.half_height) {}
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

  SegmentProbe(Vec2d from, Vec2d end)
      : a(from), b(end), ab(end - from), length_squared(dot(ab, ab)) {}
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

// Obstacle k of the problem, inflated by the solver's inflation_ (robot radius + extra
// clearance).
struct InflatedObstacle {
  PreparedObstacle prepared;  // the true shape, for the distance queries
  Box box;                    // of the inflated shape
  // Rectangles: the frame, from the sine and cosine `prepared` holds.
  RectangleFrame frame() const { return RectangleFrame(prepared); }
};

// The blocked ranges of a built disc with a radius (ShortestPathSolver::ensure_built()),
// kept beside the discs: on a large map most discs are never built.
struct DiscRanges {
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
  std::size_t ranges_indexed = 0;  // of `blocked`, those deep_blocked has seen
};

constexpr std::uint32_t kNoRanges = std::numeric_limits<std::uint32_t>::max();

constexpr std::uint32_t kNoCorner = std::numeric_limits<std::uint32_t>::max();

// A rectangle corner's outer quarter, the part of its circle on its own obstacle's
// boundary: ccw from arc_begin over a quarter turn (a circle's disc has the whole circle
// and no CornerQuarter, which keeps the discs of a large field of circles small).
struct CornerQuarter {
  double arc_begin = 0;
  Vec2d first{};  // its first direction; the quarter is where the dots with it and with
                  // second() are >= 0
  Vec2d second() const { return {-first.y, first.x}; }
  // Corner points: the diagonal direction away from the rectangle.
  Vec2d outward() const { return (first + second()) * kSqrtHalf; }
  static constexpr double kSqrtHalf = 0.70710678118654752440;
};

// A circle of the tangent graph: an inflated circle obstacle, or one corner circle of
// an inflated rectangle (radius 0 when nothing inflates it: a plain corner point).
struct Disc {
  Vec2d center{};
  double radius = 0;
  std::uint32_t obstacle = 0;
  std::uint32_t corner = kNoCorner;    // in ShortestPathSolver::corners_, for a corner
  std::uint32_t ranges = kNoRanges;    // in ShortestPathSolver::disc_ranges_, once built
  std::uint32_t point_node = kNoNode;  // radius 0: the one node of the corner
  // The graph persists across rounds. Common tangents with discs [0, paired_upto)
  // exist once the disc has been expanded; its arcs are brought up to date in every
  // round that reaches it (expanded_round), since new tangent points and blocked
  // ranges split them.
  std::uint32_t paired_upto = 0;
  std::uint32_t expanded_round = 0;
  std::uint32_t sorted_upto = 0;  // of the disc's tangent nodes, those in its sorted order
  bool fully_blocked = false;
  // The arcs built last stay right while no tangent point was added or died and no
  // range was blocked since.
  bool arcs_built = false, arcs_stale = false;
  bool built = false;  // ShortestPathSolver::ensure_built()
};

constexpr std::uint32_t kNoEdge = std::numeric_limits<std::uint32_t>::max();

// A tangent point, a corner point or an endpoint. A tangent point has one segment, its
// tangent, and up to two arcs; the others ("hubs") have lists of segments.
struct Node {
  Vec2d position{};
  double angle = 0;        // of position on its disc
  std::int32_t disc = -1;  // -1 for start and goal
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
  // Lists of each built disc with a radius (by Disc::ranges, as a large map builds few
  // of its discs) and of each hub: they stay (emptied, with their capacity) from call to
  // call, so that a call fills them without allocating; a call uses the first as many as
  // it has built discs and hubs.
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
  // Above this many nodes or discs the arrays are returned to the system after the
  // call: a large map's arrays (tens of megabytes at 10^5 obstacles) would stay with
  // the process between plans, and there the page faults of fresh memory cost little
  // beside the search. The suites' and the shipped grids' searches stay below both.
  static constexpr std::size_t kKeptNodes = std::size_t{1} << 16;
  static constexpr std::size_t kKeptDiscs = std::size_t{1} << 13;
  void release_if_large() {
    if (nodes.capacity() > kKeptNodes || on_disc.size() > kKeptDiscs) *this = SearchArrays{};
  }
};

// A shadow's range of theta on one side, and its reach (shadow_pruning.cpp).
struct ShadowRange {
  double begin, span, reach;
};
// A disc held in an active inflated obstacle, seen from the viewer's circle; or the
// discs of one radius centred along a segment (a stadium: center to other_end).
struct Shadow {
  Vec2d center;
  Vec2d other_end;  // == center for a disc
  double radius;    // rho, less the margin
  double reach;     // the farthest end's distance from the viewer's centre + rho
  bool operator>(const Shadow& other) const { return reach > other.reach; }
};

// Ring r of reachable_discs()'s walk about the viewer's cell: its columns x0..x1 and rows
// y0..y1 (which may lie outside the grid), and the same clamped to the grid (vx0..vy1).
struct Ring {
  int x0, x1, y0, y1;
  int vx0, vx1, vy0, vy1;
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

  ShortestPath solve();

 private:
  static constexpr std::uint32_t kStart = 0, kGoal = 1;

  // shortest_path.cpp: the inflated obstacles and the rounds of the growing active set.
  bool prepare();
  static InflatedObstacle inflated(const Obstacle& obstacle, double inflation);
  static ScratchVector<Box> padded_boxes(const ScratchVector<InflatedObstacle>& obstacles,
                                         double pad);
  static Box map_extent(const Problem& problem, const ScratchVector<InflatedObstacle>& obstacles);
  static double map_size(const Problem& problem, const ScratchVector<InflatedObstacle>& obstacles);
  bool activate_blockers_of_segment(Vec2d a, Vec2d b);
  void activate(std::uint32_t k);
  bool small_cluster(std::uint32_t first);
  const ScratchVector<std::uint32_t>& inactive_overlapping(std::uint32_t k);
  void mark_active(std::uint32_t k);
  void activate_all();
  void activate_with_cluster(std::uint32_t first);
  bool inflated_overlap(std::uint32_t k, std::uint32_t j) const;
  bool activate_blockers_of_route();

  // The tests every part asks often, here so that every file inlines them.
  bool inside_bounds(Vec2d p) const {
    if (!problem_.bounds) return true;
    const Bounds& bounds = *problem_.bounds;
    return p.x >= bounds.min.x && p.x <= bounds.max.x && p.y >= bounds.min.y && p.y <= bounds.max.y;
  }

  // Strictly inside the inflated obstacle k, deeper than `slack`.
  bool point_in_obstacle(Vec2d p, std::size_t k, double slack) const {
    return point_distance(p, obstacles_[k].prepared) < inflation_ - slack;
  }

  // Free of the active obstacles (of all of them with `every_obstacle`).
  bool point_is_free(Vec2d p, bool every_obstacle = false) const {
    return inside_bounds(p) &&
           !(every_obstacle ? grid_ : active_grid_).any_at_point(p, [&](std::uint32_t k) {
             return point_in_obstacle(p, k, tolerance_);
           });
  }

  bool segment_enters(Vec2d a, Vec2d b, std::size_t k, double slack) const {
    return segment_within(a, b, obstacles_[k].prepared, inflation_ - slack);
  }
  bool segment_enters(const SegmentProbe& probe, std::size_t k, double slack) const {
    const PreparedObstacle& prepared = obstacles_[k].prepared;
    if (prepared.circle) return probe.within(prepared.center, prepared.radius + inflation_ - slack);
    return segment_enters(probe.a, probe.b, k, slack);
  }

  // The segment enters some active inflated obstacle (any, with `every_obstacle`)
  // deeper than `slack`.
  bool segment_is_blocked(Vec2d a, Vec2d b, double slack, bool every_obstacle = false) {
    const SegmentProbe probe(a, b);
    return (every_obstacle ? grid_ : active_grid_).any_along_segment(a, b, [&](std::uint32_t k) {
      return segment_enters(probe, k, slack);
    });
  }

  // The discs obstacle k brings to the graph: a circle one, a rectangle its four corners.
  std::size_t discs_of(std::uint32_t k) const {
    return problem_.obstacles[k].shape == ObstacleShape::circle ? 1 : 4;
  }

  bool new_this_round(std::uint32_t k) const { return active_[k] && round_of_[k] == rounds_; }

  template <class Visit>
  void for_each_near(const Disc& disc, Visit&& visit, bool active_only = false) {
    Box reach;
    reach.include(disc.center);
    reach = reach.padded(disc.radius);
    (active_only ? active_grid_ : grid_).for_each_in_box(reach, [&](std::uint32_t k) {
      if (k != disc.obstacle) visit(k);
    });
  }

  // tangent_graph.cpp: the graph of the active obstacles.
  void update_graph();
  void block_by_new_obstacles(std::size_t d);
  void build_discs();
  void ensure_built(std::size_t i);
  void find_blocked_arcs(Disc& disc);
  void add_blocker(Disc& disc, std::uint32_t k);
  void index_blocked(Disc& disc);
  static bool deep_in_a_blocked_range(const DiscRanges& ranges, Vec2d normal);
  // Whether a tangent touching the disc in the unit direction `normal` from its centre
  // touches it on its own obstacle's boundary: anywhere on a circle, on a rectangle
  // corner's outer quarter (a point corner has no quarter to test).
  bool on_its_quarter(const Disc& disc, Vec2d normal) const {
    if (disc.radius == 0 || disc.corner == kNoCorner) return true;
    const CornerQuarter& quarter = corners_[disc.corner];
    return dot(normal, quarter.first) >= -kQuadrantSlack &&
           dot(normal, quarter.second()) >= -kQuadrantSlack;
  }
  // Whether no common tangent with a disc at `offset` from this one, their radii
  // adding up to `radii`, touches this one on its quarter. A tangent's normal is
  // along u + across v (u = offset / d, v its quarter turn) with |along| <= radii / d
  // and across <= 1, so for the quarter's diagonal o, n . o <= (radii + |offset x o|) / d;
  // on_its_quarter() needs n . o >= cos 45 degrees less the slack. Squared, so that the
  // test comes before the square root (with a margin far above rounding; a product
  // that overflows refuses nothing).
  bool off_its_quarter_for_every_tangent(const Disc& disc, Vec2d offset, double radii) const {
    if (disc.radius == 0 || disc.corner == kNoCorner) return false;
    constexpr double kLeast = 0.70710678118654752440 - kQuadrantSlack - 1e-7;
    const Vec2d o = corners_[disc.corner].outward();
    const double reach = radii + std::fabs(offset.x * o.y - offset.y * o.x);
    return reach * reach < kLeast * kLeast * dot(offset, offset);
  }
  // The part of the disc's circle on its own obstacle's boundary: ccw from arc_begin
  // over arc_span (the whole circle, or a corner's outer quarter).
  double arc_begin(const Disc& disc) const {
    return disc.corner == kNoCorner ? 0 : corners_[disc.corner].arc_begin;
  }
  static double arc_span(const Disc& disc) { return disc.corner == kNoCorner ? kTwoPi : kPi / 2; }
  // A built disc's ranges; none for a disc not built (or a point).
  const DiscRanges& ranges_of(const Disc& disc) const {
    static const DiscRanges kNone{};
    return disc.ranges == kNoRanges ? kNone : disc_ranges_[disc.ranges];
  }
  bool add_blocked_ranges(const Disc& disc, std::size_t k,
                          ScratchVector<std::pair<double, double>>& ranges);
  std::uint32_t add_node(const Node& node);
  std::uint32_t add_hub(Vec2d position, std::int32_t disc);
  bool tangent_point_is_free(std::size_t j, Vec2d normal) const;
  std::uint32_t tangent_node(std::size_t j, Vec2d normal);
  void attach(std::uint32_t n, std::uint32_t edge);
  bool segment_is_free_now(Vec2d a, Vec2d b);
  bool tangent_is_free_now(Vec2d p, Vec2d q, const Disc& from_disc, const Disc& to_disc);
  void add_segment(std::uint32_t a, std::uint32_t b);
  void set_leave_sense(std::uint32_t n, std::uint32_t other);
  void add_tangents(std::uint32_t endpoint, std::size_t j);
  void add_bitangents(std::size_t i, std::size_t j);
  bool arc_overlaps(const Disc& disc, double begin, double span,
                    const ScratchVector<std::pair<double, double>>& ranges) const;
  bool arc_is_blocked(const Disc& disc, double begin, double span) const;
  void expand(std::size_t j);
  void add_arcs(std::size_t j);
  void order_disc_nodes(std::size_t j, bool recheck);
  void link_arcs(std::size_t j, bool recheck);

  // shadow_pruning.cpp: the discs a tangent from a circle may reach, and the shadows
  // that block the rest.
  bool reachable_discs(Vec2d center, double radius, double most_cells);
  void start_viewing(Vec2d center, double radius);
  int viewer_sides() const { return viewer_radius_ > 0 ? 2 : 1; }
  void add_shadow(Vec2d center, double rho);
  void add_stadium_shadow(Vec2d a, Vec2d b, double rho);
  void push_shadow(Vec2d a, Vec2d b, double rho);
  bool stadium_range(const Shadow& shadow, double s, double& begin, double& span) const;
  void promote_stadium(const Shadow& shadow);
  void meet_obstacle(std::uint32_t k);
  void promote_shadows(double distance);
  bool box_in_shadows(const Box& box, double distance) const;
  void visit_unless_shadowed(int x, int y);
  void visit_ring(int cx, int cy, int r);
  bool rest_of_grid_in_shadows(int cx, int cy, int r, bool& every_cell_visited);
  Ring ring_at(int cx, int cy, int r) const;
  double grid_x(int x) const;
  double grid_y(int y) const;
  static double box_distance(const Box& box, Vec2d p);
  void add_to_buckets(int side, const ShadowRange& range);
  static void add_range(ScratchVector<std::pair<double, double>>& ranges, double begin,
                        double span);
  static bool range_covered(const ScratchVector<std::pair<double, double>>& ranges, double begin,
                            double span);
  // Whether the segment lies in a shadow of the viewer of the last reachable_discs()
  // (only while it applies: during expand() and the endpoints' tangents).
  bool in_a_shadow(Vec2d a, Vec2d b) const { return viewing_ && in_a_viewer_shadow(a, b); }
  bool in_a_viewer_shadow(Vec2d a, Vec2d b) const;

  // tangent_graph_search.cpp: A* over taut paths, and the path found as a polyline.
  // Search states: a hub has one (2 n); a tangent point two, one for each way round its
  // circle that the path is going (2 n for cw, 2 n + 1 for ccw).
  static std::uint32_t state_of(std::uint32_t n, int sense) { return 2 * n + (sense > 0 ? 1 : 0); }
  void search();
  void relax(std::uint32_t from_state, std::uint32_t index, std::uint32_t next,
             std::uint32_t next_state);
  void relax_segment(std::uint32_t from_state, std::uint32_t n, std::uint32_t index);
  void leave_state(std::uint32_t state);
  bool segment_blocked_since(Vec2d a, Vec2d b, std::size_t after);
  ScratchVector<std::uint32_t> route_edges() const;
  Vec2d polyline_point(std::uint32_t n) const;
  Vec2d clamped_to_bounds(Vec2d p) const;
  void append_arc(const Disc& disc, double begin, double turn, Vec2d end,
                  ScratchVector<Vec2d>& polyline);
  void trace_back(ShortestPath& result);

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
  ScratchVector<CornerQuarter> corners_;   // Disc::corner
  ScratchVector<DiscRanges> disc_ranges_;  // Disc::ranges
  SearchArrays& arrays_;
  std::vector<Node>& nodes_;
  std::vector<Edge>& edges_;
  std::vector<double>& distance_;
  std::vector<std::uint32_t>& via_edge_;
  std::vector<std::uint32_t>& via_state_;
  std::vector<char>& settled_;
  std::vector<OpenEntry>& open_;
  ScratchVector<std::uint32_t> incident_;
  // Of each built disc with a radius, by Disc::ranges: its tangent nodes, and its live
  // tangent nodes ccw from its arc's beginning, as (angle along, node).
  std::vector<std::vector<std::uint32_t>>& on_disc_;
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

}  // namespace homotopath::detail::tangent_graph
