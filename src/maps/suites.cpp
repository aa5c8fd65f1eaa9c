#include "homotopath/suites.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "homotopath/distance.hpp"
#include "homotopath/generators.hpp"

namespace homotopath {
namespace {

struct SuiteSpec {
  const char* name;
  std::size_t size;
  std::uint64_t seed_base;  ///< map i has seed seed_base + i
};

// Sizes: 100 + 60 + 60 + 40 + 60 = 320 maps.
constexpr std::array<SuiteSpec, 5> kSuites{{
    {"paper-random", 100, 0x10000},
    {"dense-overlap", 60, 0x20000},
    {"rooms", 60, 0x30000},
    {"corridors", 40, 0x40000},
    {"mixed", 60, 0x50000},
}};

const SuiteSpec& spec_of(const std::string& suite) {
  for (const SuiteSpec& spec : kSuites)
    if (suite == spec.name) return spec;
  throw InvalidInput("suite", "unknown suite '" + suite + "'");
}

std::string indexed_name(const char* suite, std::size_t index) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%03zu", index);
  return std::string(suite) + "-" + digits;
}

/// printf-style formatting of up to two numbers into a string (no I/O).
std::string format(const char* pattern, double a, double b = 0) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

/// Integer uniform in [lo, hi].
int uniform_int(SplitMix64& rng, int lo, int hi) {
  const int v = lo + static_cast<int>(std::floor(rng.uniform(0, hi - lo + 1)));
  return std::min(v, hi);  // guards against rounding up to hi + 1
}

double distance(Vec2d a, Vec2d b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

double larger_side(const Bounds& bounds) {
  return std::max(bounds.max.x - bounds.min.x, bounds.max.y - bounds.min.y);
}

/// Free: inside the bounds and at least robot radius + margin from every true shape.
bool is_free(const Problem& problem, Vec2d q, double margin) {
  if (problem.bounds) {
    const Bounds& bounds = *problem.bounds;
    if (q.x < bounds.min.x || q.x > bounds.max.x || q.y < bounds.min.y || q.y > bounds.max.y)
      return false;
  }
  for (const Obstacle& obstacle : problem.obstacles)
    if (point_distance(q, obstacle) - problem.robot_radius < margin) return false;
  return true;
}

/// A uniformly drawn free point of the region, or false after `tries` misses.
bool draw_free_point(const Problem& problem, const Bounds& region, double margin, SplitMix64& rng,
                     Vec2d& out, int tries = 4000) {
  for (int i = 0; i < tries; ++i) {
    const Vec2d q{rng.uniform(region.min.x, region.max.x), rng.uniform(region.min.y, region.max.y)};
    if (is_free(problem, q, margin)) {
      out = q;
      return true;
    }
  }
  return false;
}

/// Sets start and goal to free points of the bounds at least `min_distance` apart; false
/// when the map has too little free space (the caller then redraws the obstacles).
bool place_start_and_goal(Problem& problem, double min_distance, SplitMix64& rng) {
  const Bounds& bounds = *problem.bounds;
  const double margin = kSuiteEndpointMargin * larger_side(bounds);
  for (int attempt = 0; attempt < 50; ++attempt) {
    Vec2d start{}, goal{};
    if (!draw_free_point(problem, bounds, margin, rng, start)) return false;
    for (int i = 0; i < 200; ++i) {
      if (!draw_free_point(problem, bounds, margin, rng, goal)) return false;
      if (distance(start, goal) >= min_distance) {
        problem.start = start;
        problem.goal = goal;
        return true;
      }
    }
  }
  return false;
}

// Generation is retried with the same stream when a draw leaves no room for the
// endpoints; a map that still fails is a generator defect, not a property of the map.
[[noreturn]] void generator_failed(const std::string& name) {
  throw std::logic_error("suite generator could not place start and goal on " + name);
}
constexpr int kMaxRedraws = 100;

/// An axis-aligned wall from `from` to `to` along x (horizontal) or y, centred on `across`.
Obstacle wall(bool horizontal, double across, double from, double to, double thickness) {
  const double mid = 0.5 * (from + to), length = to - from;
  return horizontal ? Obstacle::rectangle({mid, across}, {length, thickness})
                    : Obstacle::rectangle({across, mid}, {thickness, length});
}

/// Rotates a rectangle or circle about `pivot` by `angle_deg`.
Obstacle rotated(Obstacle obstacle, Vec2d pivot, double angle_deg) {
  const double a = angle_deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  const Vec2d d{obstacle.center.x - pivot.x, obstacle.center.y - pivot.y};
  obstacle.center = {pivot.x + c * d.x - s * d.y, pivot.y + s * d.x + c * d.y};
  obstacle.angle_deg = std::fmod(obstacle.angle_deg + angle_deg, 180.0);
  return obstacle;
}

Vec2d rotated(Vec2d q, Vec2d pivot, double angle_deg) {
  return rotated(Obstacle::circle(q, 1), pivot, angle_deg).center;
}

// --- paper-random ---------------------------------------------------------------------

/// The paper's protocol (Section VII-D): circle counts spread evenly over 10..200.
SuiteMap paper_random(std::size_t index, std::uint64_t seed, std::size_t size) {
  RandomCirclesOptions options;
  options.count = 10 + static_cast<int>(std::lround(190.0 * static_cast<double>(index) /
                                                    static_cast<double>(size - 1)));
  options.seed = seed;
  SuiteMap entry;
  entry.problem = random_circles(options);
  entry.description = std::to_string(options.count) + " circles, r 0.002-0.05, (0,0) to (1,1)";
  return entry;
}

// --- dense-overlap --------------------------------------------------------------------

/// Even maps go corner to corner (random_circles keeps the corners clear); odd maps
/// join two random free points at least half the square apart.
SuiteMap dense_overlap(std::size_t index, std::uint64_t seed) {
  SplitMix64 rng(seed);
  const int count = uniform_int(rng, 20, 120);
  RandomCirclesOptions options;
  options.count = count;
  options.seed = rng.next();
  options.r_min = 0.01;
  options.r_max = 0.08;
  SuiteMap entry;
  if (index % 2 == 0) {
    // Every other one runs the diagonal backwards. Not the other diagonal: with the
    // paper's m1 = 1 its start lies on L1 (eq. 30 undefined), so paper mode could not run.
    if (index % 4 == 2) std::swap(options.start, options.goal);
    entry.problem = random_circles(options);
    entry.description = std::to_string(count) + " circles, r 0.01-0.08, corner to corner";
    return entry;
  }
  for (int redraw = 0; redraw < kMaxRedraws; ++redraw) {
    options.endpoint_clearance = 0;
    options.start = options.goal = {-10, -10};  // far outside: no circle is redrawn for them
    entry.problem = random_circles(options);
    if (place_start_and_goal(entry.problem, 0.5, rng)) {
      entry.description = std::to_string(count) + " circles, r 0.01-0.08, random free endpoints";
      return entry;
    }
    options.seed = rng.next();
  }
  generator_failed(indexed_name("dense-overlap", index));
}

// --- rooms ----------------------------------------------------------------------------

struct Doorway {
  Vec2d center;
  double width;
};

/// A wall with one doorway: two rectangles either side of a gap of `door_width`,
/// whose position along the wall is drawn away from the wall's ends and from `avoid`.
Doorway add_wall_with_doorway(Problem& problem, bool horizontal, double across, double from,
                              double to, double thickness, double door_width, SplitMix64& rng,
                              double avoid = -1e9) {
  double door_from = 0;
  for (int i = 0; i < 100; ++i) {
    door_from = rng.uniform(from + 0.8, to - 0.8 - door_width);
    const double door_mid = door_from + 0.5 * door_width;
    if (std::fabs(door_mid - avoid) > 0.5 * door_width + 1.0) break;
  }
  problem.obstacles.push_back(wall(horizontal, across, from, door_from, thickness));
  problem.obstacles.push_back(wall(horizontal, across, door_from + door_width, to, thickness));
  const double door_mid = door_from + 0.5 * door_width;
  return {horizontal ? Vec2d{door_mid, across} : Vec2d{across, door_mid}, door_width};
}

constexpr double kRoomsSide = 20, kRoomsRobot = 0.25;

/// The four outer walls of the rooms' square, `t` thick.
void add_outer_walls(Problem& problem, double t) {
  constexpr double kSide = kRoomsSide;
  problem.obstacles.push_back(wall(true, t / 2, 0, kSide, t));
  problem.obstacles.push_back(wall(true, kSide - t / 2, 0, kSide, t));
  problem.obstacles.push_back(wall(false, t / 2, 0, kSide, t));
  problem.obstacles.push_back(wall(false, kSide - t / 2, 0, kSide, t));
}

/// The inner walls of layout 0 (one wall), 1 (two parallel walls) or 2 (a full wall and
/// a second from it to an outer wall, a T), each with a doorway (in `doors`); the
/// layout's name.
const char* add_inner_walls(Problem& problem, int layout, bool horizontal, double t,
                            std::vector<Doorway>& doors, SplitMix64& rng) {
  constexpr double kSide = kRoomsSide;
  const auto door_width = [&] { return rng.uniform(0.9, 1.5); };
  if (layout == 0) {
    doors.push_back(add_wall_with_doorway(problem, horizontal, rng.uniform(7, 13), 0, kSide, t,
                                          door_width(), rng));
    return "one inner wall";
  }
  if (layout == 1) {
    doors.push_back(add_wall_with_doorway(problem, horizontal, rng.uniform(5, 8), 0, kSide, t,
                                          door_width(), rng));
    doors.push_back(add_wall_with_doorway(problem, horizontal, rng.uniform(12, 15), 0, kSide, t,
                                          door_width(), rng));
    return "two parallel walls";
  }
  const double first = rng.uniform(7, 13), second = rng.uniform(6, 14);
  // The first wall's doorway stays clear of the junction with the second.
  doors.push_back(
      add_wall_with_doorway(problem, horizontal, first, 0, kSide, t, door_width(), rng, second));
  const bool low_side = rng.uniform(0, 1) < 0.5;
  const double from = low_side ? 0 : first, to_wall = low_side ? first : kSide;
  doors.push_back(
      add_wall_with_doorway(problem, !horizontal, second, from, to_wall, t, door_width(), rng));
  return "T walls";
}

/// 5 to 14 pieces of furniture (circles and rotated rectangles) inside the outer walls,
/// none plugging a doorway; the count drawn.
int add_furniture(Problem& problem, const std::vector<Doorway>& doors, double t, SplitMix64& rng) {
  constexpr double kSide = kRoomsSide, kRobot = kRoomsRobot;
  const int furniture = uniform_int(rng, 5, 14);
  for (int placed = 0, tries = 0; placed < furniture && tries < 1000; ++tries) {
    const Vec2d c{rng.uniform(t + 0.3, kSide - t - 0.3), rng.uniform(t + 0.3, kSide - t - 0.3)};
    Obstacle piece = rng.uniform(0, 1) < 0.4
                         ? Obstacle::circle(c, rng.uniform(0.2, 0.5))
                         : Obstacle::rectangle(c, {rng.uniform(0.5, 2.0), rng.uniform(0.4, 1.0)},
                                               rng.uniform(0, 180));
    // Furniture never plugs a doorway: the doorway's centre keeps a wide margin.
    bool clear = true;
    for (const Doorway& door : doors)
      if (point_distance(door.center, piece) < 0.5 * door.width + 2 * kRobot + 0.5) clear = false;
    if (!clear) continue;
    problem.obstacles.push_back(piece);
    ++placed;
  }
  return furniture;
}

/// A 20 m square with outer walls; one inner wall, two parallel inner walls, or a full
/// wall with a second one from it to an outer wall (a T); one doorway per inner wall;
/// 5 to 14 pieces of furniture kept out of the doorways; robot radius 0.25.
SuiteMap rooms(std::uint64_t seed) {
  constexpr double kSide = kRoomsSide, kRobot = kRoomsRobot;
  SplitMix64 rng(seed);
  SuiteMap entry;
  for (int redraw = 0; redraw < kMaxRedraws; ++redraw) {
    Problem& problem = entry.problem;
    problem = Problem{};
    problem.robot_radius = kRobot;
    problem.bounds = Bounds{{0, 0}, {kSide, kSide}};
    const double t = rng.uniform(0.1, 0.25);  // wall thickness
    add_outer_walls(problem, t);

    std::vector<Doorway> doors;
    const bool horizontal = rng.uniform(0, 1) < 0.5;
    const int layout = uniform_int(rng, 0, 2);
    const char* layout_name = add_inner_walls(problem, layout, horizontal, t, doors, rng);
    const int furniture = add_furniture(problem, doors, t, rng);
    if (place_start_and_goal(problem, kRoomsMinStartGoalDistance, rng)) {
      entry.description = std::string(layout_name) +
                          (horizontal ? " (horizontal), " : " (vertical), ") +
                          std::to_string(furniture) + " pieces of furniture";
      return entry;
    }
  }
  generator_failed("rooms");
}

// --- corridors ------------------------------------------------------------------------

// A maze's open walls: open_east[i][j] when no wall stands between cell (i, j) and
// (i + 1, j), open_north[i][j] likewise between (i, j) and (i, j + 1).
struct MazeWalls {
  int cols = 0, rows = 0;
  std::vector<std::vector<bool>> open_east, open_north;
  MazeWalls(int columns, int row_count)
      : cols(columns),
        rows(row_count),
        open_east(columns, std::vector<bool>(row_count, false)),
        open_north(columns, std::vector<bool>(row_count, false)) {}
};

/// A spanning tree of the cells by randomised depth-first search from (0, 0): every
/// cell reachable from every other by exactly one way.
void carve_tree(MazeWalls& walls, SplitMix64& rng) {
  const int cols = walls.cols, rows = walls.rows;
  std::vector<std::vector<bool>> visited(cols, std::vector<bool>(rows, false));
  std::vector<std::pair<int, int>> stack{{0, 0}};
  visited[0][0] = true;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::array<std::pair<int, int>, 4> next{};
    int n = 0;
    const std::array<std::pair<int, int>, 4> steps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
    for (const auto& [di, dj] : steps) {
      const int a = i + di, b = j + dj;
      if (a >= 0 && a < cols && b >= 0 && b < rows && !visited[a][b]) next[n++] = {a, b};
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const auto [a, b] = next[uniform_int(rng, 0, n - 1)];
    if (a != i)
      walls.open_east[std::min(a, i)][j] = true;
    else
      walls.open_north[i][std::min(b, j)] = true;
    visited[a][b] = true;
    stack.push_back({a, b});
  }
}

/// Each inner wall opened with probability `loop_share`: loops, so that there is more
/// than one way.
void open_loops(MazeWalls& walls, double loop_share, SplitMix64& rng) {
  for (int i = 0; i < walls.cols; ++i)
    for (int j = 0; j < walls.rows; ++j) {
      if (i + 1 < walls.cols && rng.uniform(0, 1) < loop_share) walls.open_east[i][j] = true;
      if (j + 1 < walls.rows && rng.uniform(0, 1) < loop_share) walls.open_north[i][j] = true;
    }
}

/// The closed walls as rectangles, runs of closed edges merged: vertical wall lines
/// x = i * pitch + t / 2, then horizontal ones; a closed edge spans its cell plus a joint.
void add_maze_walls(const MazeWalls& walls, double pitch, double t, Problem& problem) {
  const int cols = walls.cols, rows = walls.rows;
  for (int i = 0; i <= cols; ++i) {
    for (int j = 0; j < rows;) {
      const auto closed = [&](int jj) {
        return i == 0 || i == cols || !walls.open_east[i - 1][jj];
      };
      if (!closed(j)) {
        ++j;
        continue;
      }
      int last = j;
      while (last + 1 < rows && closed(last + 1)) ++last;
      problem.obstacles.push_back(
          wall(false, i * pitch + t / 2, j * pitch, (last + 1) * pitch + t, t));
      j = last + 1;
    }
  }
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i < cols;) {
      const auto closed = [&](int ii) {
        return j == 0 || j == rows || !walls.open_north[ii][j - 1];
      };
      if (!closed(i)) {
        ++i;
        continue;
      }
      int last = i;
      while (last + 1 < cols && closed(last + 1)) ++last;
      problem.obstacles.push_back(
          wall(true, j * pitch + t / 2, i * pitch, (last + 1) * pitch + t, t));
      i = last + 1;
    }
  }
}

/// A grid maze (randomised depth-first search, then a few walls opened to make loops)
/// with corridors 1 to 2 m wide, walls merged into runs; start in the left column,
/// goal in the right column.
SuiteMap maze(std::uint64_t seed) {
  constexpr double kRobot = 0.25;
  SplitMix64 rng(seed);
  const int cols = uniform_int(rng, 4, 9), rows = uniform_int(rng, 4, 9);
  const double corridor = rng.uniform(1.0, 2.0), t = rng.uniform(0.1, 0.2);
  const double pitch = corridor + t;
  MazeWalls walls(cols, rows);
  carve_tree(walls, rng);
  const double loop_share = rng.uniform(0, 0.15);
  open_loops(walls, loop_share, rng);

  SuiteMap entry;
  Problem& problem = entry.problem;
  problem.robot_radius = kRobot;
  const double width = cols * pitch + t, height = rows * pitch + t;
  problem.bounds = Bounds{{0, 0}, {width, height}};
  add_maze_walls(walls, pitch, t, problem);
  const auto cell_centre = [&](int i, int j) {
    return Vec2d{i * pitch + t + corridor / 2, j * pitch + t + corridor / 2};
  };
  problem.start = cell_centre(0, uniform_int(rng, 0, rows - 1));
  problem.goal = cell_centre(cols - 1, uniform_int(rng, 0, rows - 1));
  entry.description =
      "maze " + std::to_string(cols) + "x" + std::to_string(rows) +
      format(", corridor %.2f m, %.0f%% extra openings", corridor, 100 * loop_share);
  return entry;
}

/// A serpentine corridor: parallel walls joined alternately to the two long sides,
/// corridors 1 to 2 m wide, closed by outer walls and turned by a random angle on half
/// the maps (the bounds are then the rotated box's bounding box).
SuiteMap serpentine(std::uint64_t seed) {
  constexpr double kRobot = 0.25;
  SplitMix64 rng(seed);
  const int inner_walls = uniform_int(rng, 3, 9);
  const double corridor = rng.uniform(1.0, 2.0), t = rng.uniform(0.1, 0.2);
  const double pitch = corridor + t, height = rng.uniform(6, 14);
  const double gap = rng.uniform(std::max(1.0, corridor), 2.0 * corridor);
  const double width = (inner_walls + 1) * pitch + t;
  const bool turned = rng.uniform(0, 1) < 0.5;
  const double angle = turned ? rng.uniform(5, 85) : 0;

  std::vector<Obstacle> walls;
  walls.push_back(wall(true, t / 2, 0, width, t));
  walls.push_back(wall(true, height - t / 2, 0, width, t));
  walls.push_back(wall(false, t / 2, 0, height, t));
  walls.push_back(wall(false, width - t / 2, 0, height, t));
  for (int k = 1; k <= inner_walls; ++k) {
    const double x = k * pitch + t / 2;
    if (k % 2 == 1)
      walls.push_back(wall(false, x, 0, height - gap, t));
    else
      walls.push_back(wall(false, x, gap, height, t));
  }
  // Start and goal deep in the first and last bays, on the side away from their exits.
  const Vec2d start{t + corridor / 2, rng.uniform(t + 0.6, height - gap - 0.6)};
  const double last_x = inner_walls * pitch + t + corridor / 2;
  const bool last_exit_high = inner_walls % 2 == 1;
  const Vec2d goal{last_x, last_exit_high ? rng.uniform(t + 0.6, height - gap - 0.6)
                                          : rng.uniform(gap + 0.6, height - t - 0.6)};

  SuiteMap entry;
  Problem& problem = entry.problem;
  problem.robot_radius = kRobot;
  const Vec2d pivot{width / 2, height / 2};
  Bounds box{{1e300, 1e300}, {-1e300, -1e300}};
  for (const Vec2d corner :
       {Vec2d{0, 0}, Vec2d{width, 0}, Vec2d{0, height}, Vec2d{width, height}}) {
    const Vec2d q = rotated(corner, pivot, angle);
    box.min = {std::min(box.min.x, q.x), std::min(box.min.y, q.y)};
    box.max = {std::max(box.max.x, q.x), std::max(box.max.y, q.y)};
  }
  problem.bounds = box;
  for (const Obstacle& piece : walls) problem.obstacles.push_back(rotated(piece, pivot, angle));
  problem.start = rotated(start, pivot, angle);
  problem.goal = rotated(goal, pivot, angle);
  entry.description = "serpentine, " + std::to_string(inner_walls + 1) + " bays" +
                      format(", corridor %.2f m, turned %.0f deg", corridor, angle);
  return entry;
}

// --- mixed ----------------------------------------------------------------------------

/// A 10 m square (the bounds), robot radius 0.2, 10 to 50 obstacles, each a rotated
/// rectangle or a circle with equal odds; start and goal free and at least 6 m apart.
SuiteMap mixed(std::uint64_t seed) {
  constexpr double kSide = 10, kRobot = 0.2;
  SplitMix64 rng(seed);
  const int count = uniform_int(rng, 10, 50);
  SuiteMap entry;
  for (int redraw = 0; redraw < kMaxRedraws; ++redraw) {
    Problem& problem = entry.problem;
    problem = Problem{};
    problem.robot_radius = kRobot;
    problem.bounds = Bounds{{0, 0}, {kSide, kSide}};
    int rectangles = 0;
    for (int i = 0; i < count; ++i) {
      const Vec2d c{rng.uniform(0, kSide), rng.uniform(0, kSide)};
      if (rng.uniform(0, 1) < 0.5) {
        problem.obstacles.push_back(Obstacle::rectangle(
            c, {rng.uniform(0.3, 2.5), rng.uniform(0.2, 1.0)}, rng.uniform(0, 180)));
        ++rectangles;
      } else {
        problem.obstacles.push_back(Obstacle::circle(c, rng.uniform(0.2, 0.8)));
      }
    }
    if (place_start_and_goal(problem, 6.0, rng)) {
      entry.description = std::to_string(rectangles) + " rectangles, " +
                          std::to_string(count - rectangles) + " circles";
      return entry;
    }
  }
  generator_failed("mixed");
}

}  // namespace

std::vector<std::string> suite_names() {
  std::vector<std::string> names;
  for (const SuiteSpec& spec : kSuites) names.emplace_back(spec.name);
  return names;
}

std::size_t suite_size(const std::string& suite) {
  return spec_of(suite).size;
}

SuiteMap suite_map(const std::string& suite, std::size_t index) {
  return suite_map(suite, index, 0);
}

SuiteMap suite_map(const std::string& suite, std::size_t index, std::uint64_t variant) {
  const SuiteSpec& spec = spec_of(suite);
  if (index >= spec.size)
    throw InvalidInput("index", "suite '" + suite + "' has " + std::to_string(spec.size) +
                                    " maps (got " + std::to_string(index) + ")");
  // Variants draw from seeds far from the suite's own: 2^32 apart.
  const std::uint64_t seed = spec.seed_base + index + (variant << 32);
  SuiteMap entry;
  const std::string which = spec.name;
  if (which == "paper-random")
    entry = paper_random(index, seed, spec.size);
  else if (which == "dense-overlap")
    entry = dense_overlap(index, seed);
  else if (which == "rooms")
    entry = rooms(seed);
  else if (which == "corridors")
    entry = index % 2 == 0 ? maze(seed) : serpentine(seed);
  else
    entry = mixed(seed);
  entry.suite = spec.name;
  entry.name = indexed_name(spec.name, index);
  if (variant > 0) entry.name += "-v" + std::to_string(variant);
  entry.seed = seed;
  entry.problem.name = entry.name;
  return entry;
}

std::vector<SuiteMap> suite_maps(const std::string& suite) {
  const std::size_t n = suite_size(suite);
  std::vector<SuiteMap> maps;
  maps.reserve(n);
  for (std::size_t i = 0; i < n; ++i) maps.push_back(suite_map(suite, i));
  return maps;
}

std::vector<SuiteMap> all_suite_maps() {
  std::vector<SuiteMap> maps;
  for (const std::string& s : suite_names()) {
    std::vector<SuiteMap> part = suite_maps(s);
    for (SuiteMap& entry : part) maps.push_back(std::move(entry));
  }
  return maps;
}

}  // namespace homotopath
