#include "homotopath/barrier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/barrier_search.hpp"

namespace homotopath {

const char* to_string(BoundsSide side) {
  switch (side) {
    case BoundsSide::none: return "none";
    case BoundsSide::left: return "left";
    case BoundsSide::bottom: return "bottom";
    case BoundsSide::right: return "right";
    case BoundsSide::top: return "top";
  }
  return "unknown";
}

namespace {

// An inflated obstacle as a core (a point, or a rectangle's four corners
// counter-clockwise) grown by `grow`: a circle is its centre grown by radius + robot
// radius, a rectangle its rectangle grown by the robot radius.
struct Shape {
  bool point = true;
  Vec2d center{};
  std::array<Vec2d, 4> corner{};
  double grow = 0;
  Vec2d lo{}, hi{};  // bounding box of the inflated shape
};

Shape shape_of(const Obstacle& obstacle, double robot_radius) {
  Shape shape;
  shape.center = obstacle.center;
  if (obstacle.shape == ObstacleShape::circle) {
    shape.grow = obstacle.radius + robot_radius;
    shape.lo = {obstacle.center.x - shape.grow, obstacle.center.y - shape.grow};
    shape.hi = {obstacle.center.x + shape.grow, obstacle.center.y + shape.grow};
    return shape;
  }
  shape.point = false;
  shape.grow = robot_radius;
  const double psi = obstacle.angle_deg * kPi / 180, c = std::cos(psi), n = std::sin(psi);
  const double hw = obstacle.size.x / 2, hh = obstacle.size.y / 2;
  // The corners in the rectangle's frame, counter-clockwise.
  const double uu[4] = {hw, hw, -hw, -hw}, vv[4] = {-hh, hh, hh, -hh};
  shape.lo = shape.hi = obstacle.center;
  for (int k = 0; k < 4; ++k) {
    shape.corner[k] = {obstacle.center.x + c * uu[k] - n * vv[k],
                       obstacle.center.y + n * uu[k] + c * vv[k]};
    shape.lo = {std::min(shape.lo.x, shape.corner[k].x), std::min(shape.lo.y, shape.corner[k].y)};
    shape.hi = {std::max(shape.hi.x, shape.corner[k].x), std::max(shape.hi.y, shape.corner[k].y)};
  }
  shape.lo = {shape.lo.x - shape.grow, shape.lo.y - shape.grow};
  shape.hi = {shape.hi.x + shape.grow, shape.hi.y + shape.grow};
  return shape;
}

double orient(Vec2d a, Vec2d b, Vec2d p) {
  return cross(b - a, p - a);
}

Vec2d closest_on_segment(Vec2d p, Vec2d a, Vec2d b) {
  const Vec2d ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

bool inside_quad(const std::array<Vec2d, 4>& q, Vec2d p) {
  for (int k = 0; k < 4; ++k)
    if (orient(q[k], q[(k + 1) % 4], p) < 0) return false;
  return true;
}

// The closest point of a shape's core to p.
Vec2d closest_in_core(const Shape& shape, Vec2d p) {
  if (shape.point) return shape.center;
  if (inside_quad(shape.corner, p)) return p;
  Vec2d best = shape.corner[0];
  double best_d = norm(p - best);
  for (int k = 0; k < 4; ++k) {
    const Vec2d q = closest_on_segment(p, shape.corner[k], shape.corner[(k + 1) % 4]);
    const double d = norm(p - q);
    if (d < best_d) {
      best_d = d;
      best = q;
    }
  }
  return best;
}

// The convex polygon common to two cores' rectangles (Sutherland-Hodgman).
std::vector<Vec2d> clip(const std::array<Vec2d, 4>& a, const std::array<Vec2d, 4>& b) {
  std::vector<Vec2d> poly(a.begin(), a.end());
  for (int k = 0; k < 4 && !poly.empty(); ++k) {
    const Vec2d e0 = b[k], e1 = b[(k + 1) % 4];
    std::vector<Vec2d> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2d p = poly[i], q = poly[(i + 1) % poly.size()];
      const double dp = orient(e0, e1, p), dq = orient(e0, e1, q);
      if (dp >= 0) out.push_back(p);
      if ((dp >= 0) != (dq >= 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
    }
    poly = std::move(out);
  }
  return poly;
}

// The closest points of two cores (a in s, b in t); where the cores share points, a and b
// are one such point.
void closest_cores(const Shape& one, const Shape& other, Vec2d& a, Vec2d& b) {
  if (one.point && other.point) {
    a = one.center;
    b = other.center;
  } else if (one.point) {
    a = one.center;
    b = closest_in_core(other, a);
  } else if (other.point) {
    b = other.center;
    a = closest_in_core(one, b);
  } else {
    const std::vector<Vec2d> common = clip(one.corner, other.corner);
    if (!common.empty()) {
      Vec2d m{0, 0};
      for (const Vec2d& p : common) m = m + p;
      a = b = m * (1.0 / static_cast<double>(common.size()));
      return;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      const Vec2d qa = closest_in_core(other, one.corner[k]);
      if (norm(qa - one.corner[k]) < best) {
        best = norm(qa - one.corner[k]);
        a = one.corner[k];
        b = qa;
      }
      const Vec2d qb = closest_in_core(one, other.corner[k]);
      if (norm(qb - other.corner[k]) < best) {
        best = norm(qb - other.corner[k]);
        a = qb;
        b = other.corner[k];
      }
    }
  }
}

// A point strictly inside both inflated shapes, or false when they do not overlap.
bool overlap_witness(const Shape& one, const Shape& other, Vec2d& w) {
  Vec2d a, b;
  closest_cores(one, other, a, b);
  const double d = norm(b - a);
  if (!(d < one.grow + other.grow) && !(d == 0 && one.grow + other.grow == 0)) return false;
  if (one.grow > 0 && other.grow > 0) {
    // Within grow of each core, strictly: d s.grow / (s.grow + t.grow) < s.grow.
    w = a + (b - a) * (one.grow / (one.grow + other.grow));
    return true;
  }
  if (one.grow == 0 && other.grow == 0) {
    // Two bare rectangles: the common polygon must have an interior; its vertices'
    // mean lies in it.
    const std::vector<Vec2d> common = clip(one.corner, other.corner);
    double area = 0;
    for (std::size_t i = 0; i < common.size(); ++i)
      area += cross(common[i], common[(i + 1) % common.size()]);
    if (!(area > 0)) return false;
    Vec2d m{0, 0};
    for (const Vec2d& p : common) m = m + p;
    w = m * (1.0 / static_cast<double>(common.size()));
    return inside_quad(one.corner, w) && inside_quad(other.corner, w);
  }
  // One bare rectangle (grow 0) and a grown core: from the rectangle's closest point
  // towards its centre, staying within the other's grow.
  const bool s_bare = one.grow == 0;
  const Shape& bare = s_bare ? one : other;
  const Vec2d on_bare = s_bare ? a : b;
  const double room = (s_bare ? other.grow : one.grow) - d;
  const double to_center = norm(bare.center - on_bare);
  const double step = to_center > 0 ? std::min(0.5, 0.5 * room / to_center) : 0;
  w = on_bare + (bare.center - on_bare) * step;
  return true;
}

// A point strictly inside the shape and strictly beyond the side of the bounds.
bool side_witness(const Shape& shape, const Bounds& bounds, BoundsSide side, Vec2d& w) {
  // The shape's extreme point towards the side, and how far beyond the side it is.
  Vec2d dir;
  double limit;
  switch (side) {
    case BoundsSide::left: dir = {-1, 0}, limit = -bounds.min.x; break;
    case BoundsSide::bottom: dir = {0, -1}, limit = -bounds.min.y; break;
    case BoundsSide::right: dir = {1, 0}, limit = bounds.max.x; break;
    default: dir = {0, 1}, limit = bounds.max.y; break;
  }
  Vec2d extreme = shape.center;
  if (!shape.point)
    for (const Vec2d& c : shape.corner)
      if (dot(c, dir) > dot(extreme, dir)) extreme = c;
  extreme = extreme + dir * shape.grow;
  const double beyond = dot(extreme, dir) - limit;
  if (!(beyond > 0)) return false;
  const double center_beyond = dot(shape.center, dir) - limit;
  if (center_beyond > 0) {
    w = shape.center;
    return true;
  }
  // Half way from the extreme point to the side, towards the centre: inside, beyond.
  const double t = 0.5 * beyond / (beyond - center_beyond);
  w = extreme + (shape.center - extreme) * t;
  return dot(w, dir) > limit;
}

// Whether the piece [p, q] crosses the segment [s, g]: p and q on different sides of
// the line (a point on the line counts as the left side, the same for every piece, so
// that a closed curve's count is its crossing number's parity).
int crossings(Vec2d p, Vec2d q, Vec2d s, Vec2d g) {
  const bool lp = orient(s, g, p) >= 0, lq = orient(s, g, q) >= 0;
  if (lp == lq) return 0;
  const Vec2d d = q - p, e = g - s;
  const double den = cross(e, d);
  if (den == 0) return 0;
  const double u = cross(p - s, d) / den;  // along s -> g
  return u >= 0 && u <= 1 ? 1 : 0;
}

// A link between two nodes of the overlap graph (obstacles, then the sides of the
// bounds): the node it leads to, whether the piece of the closed curve along it crosses
// the segment start -> goal (parity), and the witness the two shapes share.
struct Link {
  int next;
  int parity;
  Vec2d witness;
};

// The overlap graph: each node's links, both ways.
struct OverlapGraph {
  std::vector<std::vector<Link>> adjacent;
  void add(int u, int v, int parity, Vec2d w) {
    adjacent[static_cast<std::size_t>(u)].push_back({v, parity, w});
    adjacent[static_cast<std::size_t>(v)].push_back({u, parity, w});
  }
};

// The clock is read once per this many grid cells of the overlap search.
constexpr std::size_t kCellsPerClockRead = 1024;

constexpr BoundsSide kSideOrder[4] = {BoundsSide::left, BoundsSide::bottom, BoundsSide::right,
                                      BoundsSide::top};

// The links between overlapping shapes, the candidate pairs from a uniform grid of their
// boxes (cells of about twice the mean box, at most 2048 a side).
bool link_overlapping_shapes(const std::vector<Shape>& shapes, Vec2d s, Vec2d g,
                             OverlapGraph& graph, const std::function<bool()>& stop) {
  const std::size_t n = shapes.size();
  Vec2d lo = shapes[0].lo, hi = shapes[0].hi;
  double mean = 0;
  for (const Shape& shape : shapes) {
    lo = {std::min(lo.x, shape.lo.x), std::min(lo.y, shape.lo.y)};
    hi = {std::max(hi.x, shape.hi.x), std::max(hi.y, shape.hi.y)};
    mean += std::max(shape.hi.x - shape.lo.x, shape.hi.y - shape.lo.y);
  }
  mean /= static_cast<double>(n);
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double cell = std::max({2 * mean, extent / 2048, 1e-300});
  const auto index = [&](double v, double origin) {
    return static_cast<std::int64_t>(std::floor((v - origin) / cell));
  };
  // (cell, shape) for every cell a shape's box touches, sorted: each cell's shapes in
  // order, the cells in order of their keys.
  std::vector<std::pair<std::int64_t, int>> entries;
  entries.reserve(n);
  const std::int64_t columns = index(hi.x, lo.x) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Shape& shape = shapes[i];
    for (std::int64_t cy = index(shape.lo.y, lo.y); cy <= index(shape.hi.y, lo.y); ++cy)
      for (std::int64_t cx = index(shape.lo.x, lo.x); cx <= index(shape.hi.x, lo.x); ++cx)
        entries.push_back({cy * columns + cx, static_cast<int>(i)});
  }
  std::sort(entries.begin(), entries.end());
  std::size_t cells = 0;
  for (std::size_t begin = 0, end = 0; begin < entries.size(); begin = end) {
    const std::int64_t key = entries[begin].first;
    for (end = begin; end < entries.size() && entries[end].first == key; ++end) {
    }
    if (stop && ++cells % kCellsPerClockRead == 0 && stop()) return false;
    const std::int64_t cx = key % columns, cy = key / columns;
    for (std::size_t x = begin; x < end; ++x)
      for (std::size_t y = x + 1; y < end; ++y) {
        const int first = entries[x].second, second = entries[y].second;
        const Shape &a = shapes[static_cast<std::size_t>(first)],
                    &b = shapes[static_cast<std::size_t>(second)];
        if (a.lo.x > b.hi.x || b.lo.x > a.hi.x || a.lo.y > b.hi.y || b.lo.y > a.hi.y) continue;
        // Each pair once: in the cell of its boxes' common lower corner.
        if (index(std::max(a.lo.x, b.lo.x), lo.x) != cx ||
            index(std::max(a.lo.y, b.lo.y), lo.y) != cy)
          continue;
        Vec2d w;
        if (!overlap_witness(a, b, w)) continue;
        graph.add(first, second, (crossings(a.center, w, s, g) + crossings(w, b.center, s, g)) % 2,
                  w);
      }
  }
  return true;
}

// The four sides of the bounds (nodes n .. n + 3), linked round the corners, and the
// links of the shapes that reach beyond a side.
void link_bounds_sides(const std::vector<Shape>& shapes, const Bounds& bounds, Vec2d s, Vec2d g,
                       OverlapGraph& graph) {
  const std::size_t n = shapes.size();
  // Adjacent sides meet round the corner, outside the bounds: no crossing.
  const Vec2d corners[4] = {
      bounds.min, {bounds.max.x, bounds.min.y}, bounds.max, {bounds.min.x, bounds.max.y}};
  for (int k = 0; k < 4; ++k)
    graph.add(static_cast<int>(n) + k, static_cast<int>(n) + (k + 1) % 4, 0, corners[k]);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 4; ++k) {
      Vec2d w;
      if (side_witness(shapes[i], bounds, kSideOrder[k], w))
        graph.add(static_cast<int>(i), static_cast<int>(n) + k,
                  crossings(shapes[i].center, w, s, g), w);
    }
}

// A spanning forest of the graph, each node's parity from its root (breadth first).
struct Forest {
  std::vector<int> parity, parent, depth;
  std::vector<Vec2d> parent_witness;
  explicit Forest(std::size_t nodes)
      : parity(nodes, -1), parent(nodes, -1), depth(nodes, 0), parent_witness(nodes) {}
};

// The barrier closed by the link u -> v of odd parity: the tree path from u up to the
// common ancestor, down to v, and the link back; witness i joins links i and i + 1.
Barrier barrier_of_cycle(const Forest& forest, int u, const Link& link, std::size_t obstacles) {
  std::vector<int> from_u{u}, from_v{link.next};
  std::vector<Vec2d> up_u, up_v;
  int a = u, b = link.next;
  while (a != b) {
    if (forest.depth[static_cast<std::size_t>(a)] >= forest.depth[static_cast<std::size_t>(b)]) {
      up_u.push_back(forest.parent_witness[static_cast<std::size_t>(a)]);
      a = forest.parent[static_cast<std::size_t>(a)];
      from_u.push_back(a);
    } else {
      up_v.push_back(forest.parent_witness[static_cast<std::size_t>(b)]);
      b = forest.parent[static_cast<std::size_t>(b)];
      from_v.push_back(b);
    }
  }
  Barrier barrier;
  const auto add_link = [&](int node, Vec2d w) {
    BarrierLink barrier_link;
    if (node < static_cast<int>(obstacles))
      barrier_link.obstacle = node;
    else
      barrier_link.side = kSideOrder[node - static_cast<int>(obstacles)];
    barrier_link.witness = w;
    barrier.push_back(barrier_link);
  };
  for (std::size_t i = 0; i + 1 < from_u.size(); ++i) add_link(from_u[i], up_u[i]);
  // The ancestor, then down to v: from_v reversed.
  for (std::size_t i = from_v.size(); i-- > 1;) add_link(from_v[i], up_v[i - 1]);
  add_link(link.next, link.witness);
  return barrier;
}

// The first odd cycle the breadth-first forest meets, as a barrier; empty when every
// cycle is even.
Barrier first_odd_cycle(const OverlapGraph& graph, std::size_t obstacles) {
  const int nodes = static_cast<int>(graph.adjacent.size());
  Forest forest(graph.adjacent.size());
  for (int root = 0; root < nodes; ++root) {
    if (forest.parity[static_cast<std::size_t>(root)] >= 0) continue;
    forest.parity[static_cast<std::size_t>(root)] = 0;
    std::deque<int> queue{root};
    while (!queue.empty()) {
      const int u = queue.front();
      queue.pop_front();
      for (const Link& link : graph.adjacent[static_cast<std::size_t>(u)]) {
        const std::size_t v = static_cast<std::size_t>(link.next);
        const int pv = forest.parity[static_cast<std::size_t>(u)] ^ link.parity;
        if (forest.parity[v] < 0) {
          forest.parity[v] = pv;
          forest.parent[v] = u;
          forest.parent_witness[v] = link.witness;
          forest.depth[v] = forest.depth[static_cast<std::size_t>(u)] + 1;
          queue.push_back(link.next);
          continue;
        }
        if (forest.parity[v] == pv) continue;
        return barrier_of_cycle(forest, u, link, obstacles);
      }
    }
  }
  return {};
}

}  // namespace

// The overlap graph of the inflated obstacles and the sides of the bounds, each link
// with the parity of its crossings of start -> goal: an edge that closes an odd cycle of
// a spanning forest gives a closed curve that separates start from goal.
Barrier find_barrier(const Problem& problem) {
  bool stopped = false;
  return detail::find_barrier(problem, {}, stopped);
}

namespace detail {

Barrier find_barrier(const Problem& problem, const std::function<bool()>& stop, bool& stopped) {
  stopped = false;
  const std::size_t n = problem.obstacles.size();
  std::vector<Shape> shapes;
  shapes.reserve(n);
  for (const Obstacle& obstacle : problem.obstacles)
    shapes.push_back(shape_of(obstacle, problem.robot_radius));
  // Nodes: the obstacles, then the four sides of the bounds.
  const int sides = problem.bounds ? 4 : 0;
  OverlapGraph graph;
  graph.adjacent.resize(n + static_cast<std::size_t>(sides));
  if (n > 1 && !link_overlapping_shapes(shapes, problem.start, problem.goal, graph, stop)) {
    stopped = true;
    return {};
  }
  if (problem.bounds)
    link_bounds_sides(shapes, *problem.bounds, problem.start, problem.goal, graph);
  return first_odd_cycle(graph, n);
}

}  // namespace detail

}  // namespace homotopath
