// homotopath._core: the C++ half of the Python module. Maps are read by the io adapter
// (the CLI's reader, so that errors match the CLI's), plans run on the C++ library with
// the GIL released, and a result's path and lambda are numpy arrays over the result's
// own vectors (no copy). The Python half (homotopath/__init__.py) adds plan(), dicts as
// maps and plot().
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "homotopath/io/grid_file.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/parameter_table.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace py = pybind11;
namespace hp = homotopath;
namespace io = homotopath::io;
using Json = nlohmann::json;
using namespace pybind11::literals;

#ifndef HOMOTOPATH_VERSION
#define HOMOTOPATH_VERSION "unknown"
#endif

namespace {

// The numpy views of a path rely on Vec2d being two packed doubles.
static_assert(std::is_standard_layout_v<hp::Vec2d> && sizeof(hp::Vec2d) == 2 * sizeof(double),
              "Vec2d must be two packed doubles for the (N, 2) path views");

// ---- errors -----------------------------------------------------------------------

// homotopath.InvalidInput (a ValueError), made in PYBIND11_MODULE; the module holds it.
PyObject* g_invalid_input = nullptr;

// What a MapError says after "FILE[:LINE[:COLUMN]]: FIELD: " (its what() composes them).
std::string bare_message(const io::MapError& e) {
  std::string prefix;
  if (!e.file().empty()) {
    prefix = e.file();
    if (e.line() > 0) {
      prefix += ":" + std::to_string(e.line());
      if (e.column() > 0) prefix += ":" + std::to_string(e.column());
    }
    prefix += ": ";
  }
  if (!e.field().empty()) prefix += e.field() + ": ";
  const std::string what = e.what();
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

// Python names the fields the CLI names by its options.
std::string python_field(const std::string& field) {
  if (field == "--start") return "start";
  if (field == "--goal") return "goal";
  if (field == "--robot-radius") return "robot_radius";
  return field;
}

// A MapError whose option fields (--start) become Python's (start), in `source`.
io::MapError renamed(const io::MapError& e, const std::string& source) {
  return io::MapError(source, python_field(e.field()), bare_message(e), e.line(), e.column());
}
io::MapError renamed(const io::MapError& e) {
  return renamed(e, e.file());
}

io::MapError in_source(const std::string& source, const hp::InvalidInput& e) {
  return io::MapError(source, python_field(e.field()), io::message_without_field(e));
}

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& message) {
  throw io::MapError(source, field, message);
}

void raise_invalid_input(const std::string& message, const std::string& field,
                         const std::string& source) {
  py::object type = py::reinterpret_borrow<py::object>(g_invalid_input);
  py::object error = type(message);
  error.attr("field") = field;
  error.attr("source") = source;
  PyErr_SetObject(g_invalid_input, error.ptr());
}

// ---- points and paths from Python ---------------------------------------------------

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

// (x, y) from a tuple, a list, a numpy array or any sequence of two numbers.
hp::Vec2d to_point(py::handle value, const char* field) {
  PyObject* object = value.ptr();
  if ((PyTuple_Check(object) || PyList_Check(object)) && PySequence_Fast_GET_SIZE(object) == 2) {
    PyObject** items = PySequence_Fast_ITEMS(object);
    if (PyFloat_CheckExact(items[0]) && PyFloat_CheckExact(items[1]))
      return {PyFloat_AS_DOUBLE(items[0]), PyFloat_AS_DOUBLE(items[1])};
  }
  if (PyUnicode_Check(object) || PyBytes_Check(object) || PyBool_Check(object))
    fail("", field, "expected a point (x, y), got " + type_name(value));
  py::array_t<double, py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!array) {
    PyErr_Clear();
    fail("", field, "expected a point (x, y) of two numbers, got " + type_name(value));
  }
  if (array.ndim() != 1 || array.shape(0) != 2)
    fail("", field, "expected a point (x, y) of two numbers");
  return {array.at(0), array.at(1)};
}

std::optional<hp::Vec2d> to_optional_point(py::handle value, const char* field) {
  if (value.is_none()) return std::nullopt;
  return to_point(value, field);
}

// An (N, 2) array of points, or anything numpy reads as one.
std::vector<hp::Vec2d> to_path(py::handle value) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!array) {
    PyErr_Clear();
    fail("", "path", "expected an (N, 2) array of points, got " + type_name(value));
  }
  if (array.ndim() != 2 || array.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(array.shape(i));
    fail("", "path", "expected an (N, 2) array of points, got shape " + shape + ")");
  }
  std::vector<hp::Vec2d> path(static_cast<std::size_t>(array.shape(0)));
  const double* data = array.data();
  for (std::size_t i = 0; i < path.size(); ++i) path[i] = {data[2 * i], data[2 * i + 1]};
  return path;
}

// ---- maps ---------------------------------------------------------------------------

// An occupancy grid as read, and as modelled with its options.
struct GridPart {
  hp::OccupancyGrid grid;
  hp::GridOptions options;
  hp::GridModel model;
};

// A map: a JSON map (problem and planner parameters) or an occupancy grid (its problem
// is grid_problem() with the robot radius). Immutable once made; shared by the
// PreparedWorlds and results made from it.
struct MapData {
  std::string source;  ///< the file, or "" for a map made in memory; named in messages
  hp::Problem problem;
  hp::PlannerParameters parameters;
  bool has_start = false, has_goal = false;
  std::shared_ptr<const GridPart> grid;  ///< null for a JSON map
};
using MapPtr = std::shared_ptr<MapData>;  // never changed once made

// The problem of a JSON map that io::parse_map() has already accepted (so that every
// error message is the io reader's): read again here only where the map has no start
// or goal, which parse_map() requires.
hp::Problem problem_from_checked_json(const Json& document, hp::PlannerParameters& parameters) {
  const auto point = [](const Json& value) {
    return hp::Vec2d{value.at(0).get<double>(), value.at(1).get<double>()};
  };
  hp::Problem problem;
  if (document.contains("name")) problem.name = document["name"].get<std::string>();
  if (document.contains("start")) problem.start = point(document["start"]);
  if (document.contains("goal")) problem.goal = point(document["goal"]);
  if (document.contains("robot_radius"))
    problem.robot_radius = document["robot_radius"].get<double>();
  if (document.contains("bounds"))
    problem.bounds = hp::Bounds{point(document["bounds"]["min"]), point(document["bounds"]["max"])};
  if (document.contains("obstacles")) {
    for (const Json& item : document["obstacles"]) {
      hp::Obstacle obstacle;
      obstacle.center = point(item["center"]);
      if (item["type"].get<std::string>() == "circle") {
        obstacle.radius = item["radius"].get<double>();
      } else {
        obstacle.shape = hp::ObstacleShape::rectangle;
        obstacle.size = point(item["size"]);
        if (item.contains("angle_deg")) obstacle.angle_deg = item["angle_deg"].get<double>();
      }
      if (item.contains("repulsion")) obstacle.repulsion = item["repulsion"].get<double>();
      problem.obstacles.push_back(obstacle);
    }
  }
  if (document.contains("planner")) {
    for (const auto& item : document["planner"].items()) {
      const Json& value = item.value();
      // nlohmann writes a double's shortest round-trip text: set_parameter reads it back
      // exactly.
      const std::string text = value.is_string()    ? value.get<std::string>()
                               : value.is_boolean() ? (value.get<bool>() ? "true" : "false")
                                                    : value.dump();
      io::set_parameter(parameters, item.key() + "=" + text);
    }
  }
  return problem;
}

struct MapQuery {
  std::optional<hp::Vec2d> start, goal;
  std::optional<double> robot_radius;
};

// A JSON map's text: the CLI's reader with `query` as its --start, --goal and
// --robot-radius. A map without a start or a goal (which the CLI takes from the command
// line) is checked by the same reader with stand-in points whose own complaints are
// dropped; the map itself must pass.
MapData map_from_json(const std::string& text, const std::string& source, const MapQuery& query) {
  io::MapOverrides overrides;
  overrides.start = query.start;
  overrides.goal = query.goal;
  overrides.robot_radius = query.robot_radius;
  const Json document = Json::parse(text, nullptr, false);
  const bool document_start = document.is_object() && document.contains("start");
  const bool document_goal = document.is_object() && document.contains("goal");
  MapData map;
  map.source = source;
  map.has_start = document_start || query.start.has_value();
  map.has_goal = document_goal || query.goal.has_value();
  if (map.has_start && map.has_goal) {
    try {
      io::MapFile file = io::parse_map(text, source, overrides);
      map.problem = std::move(file.problem);
      map.parameters = file.parameters;
    } catch (const io::MapError& e) {
      throw renamed(e);
    }
    return map;
  }
  io::MapOverrides stand_in = overrides;
  if (!map.has_start) stand_in.start = hp::Vec2d{0, 0};
  if (!map.has_goal) stand_in.goal = hp::Vec2d{1, 1};
  try {
    io::parse_map(text, source, stand_in);
  } catch (const io::MapError& e) {
    // validate() checks the map and the parameters before the query; a complaint about
    // a stand-in point (or the paper's line L1 through it) means the map passed.
    const bool about_stand_in =
        (!map.has_start && e.field() == "--start") || (!map.has_goal && e.field() == "--goal") ||
        (e.field() == "planner.m1" && std::string(e.what()).find("line L1") != std::string::npos) ||
        e.field() == "goal" || e.field() == "start";
    if (!about_stand_in) throw renamed(e);
  }
  map.problem = problem_from_checked_json(document, map.parameters);
  if (query.start) map.problem.start = *query.start;
  if (query.goal) map.problem.goal = *query.goal;
  if (query.robot_radius) map.problem.robot_radius = *query.robot_radius;
  return map;
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "", "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > io::limits::max_file_bytes)
    fail(path, "", "larger than the limit of 256 MiB");
  return text.str();
}

bool is_grid_file(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".yaml" || extension == ".yml";
}

double checked_robot_radius(const std::string& source, std::optional<double> radius) {
  const double value = radius.value_or(0);
  if (!std::isfinite(value) || value < 0)
    fail(source, "robot_radius", "must be a finite number >= 0");
  return value;
}

MapData map_from_grid(hp::OccupancyGrid grid, const hp::GridOptions& options,
                      const std::string& source, const std::string& name,
                      std::optional<double> robot_radius) {
  const double radius = checked_robot_radius(source, robot_radius);
  auto part = std::make_shared<GridPart>();
  part->grid = std::move(grid);
  part->options = options;
  try {
    part->model = hp::model_grid(part->grid, options);
  } catch (const hp::InvalidInput& e) {
    throw in_source(source, e);
  }
  MapData map;
  map.source = source;
  try {
    map.problem = hp::grid_problem(part->model, {}, {}, radius);
  } catch (const hp::InvalidInput& e) {
    throw in_source(source, e);
  }
  map.problem.name = name;
  map.grid = std::move(part);
  return map;
}

hp::GridOptions grid_options(bool unknown_is_free, long long min_obstacle_cells,
                             int occupied_threshold, const std::string& source) {
  hp::GridOptions options;
  options.unknown_is_free = unknown_is_free;
  if (min_obstacle_cells < 0 ||
      static_cast<unsigned long long>(min_obstacle_cells) > hp::kMaxGridCells)
    fail(source, "min_obstacle_cells",
         "expected a whole number of cells in [0, " + std::to_string(hp::kMaxGridCells) + "]");
  options.min_obstacle_cells = static_cast<std::size_t>(min_obstacle_cells);
  options.occupied_threshold = occupied_threshold;
  return options;
}

MapPtr load_map(const std::string& path, std::optional<hp::Vec2d> start,
                std::optional<hp::Vec2d> goal, std::optional<double> robot_radius,
                bool unknown_is_free, long long min_obstacle_cells) {
  if (is_grid_file(path)) {
    const hp::GridOptions options = grid_options(unknown_is_free, min_obstacle_cells, 65, path);
    io::GridFile file;
    try {
      file = io::read_grid_file(path);
    } catch (const io::MapError& e) {
      throw renamed(e);
    }
    // The threshold is the file's (map_server already applied it to the pixels).
    return std::make_shared<MapData>(map_from_grid(std::move(file.grid), options, path,
                                                   std::filesystem::path(path).filename().string(),
                                                   robot_radius));
  }
  if (unknown_is_free || min_obstacle_cells != 0)
    fail(path, unknown_is_free ? "unknown_is_free" : "min_obstacle_cells",
         "only for occupancy grids (a map_server .yaml)");
  return std::make_shared<MapData>(
      map_from_json(read_text_file(path), path, {start, goal, robot_radius}));
}

MapPtr parse_map(const std::string& text, const std::string& source, std::optional<hp::Vec2d> start,
                 std::optional<hp::Vec2d> goal, std::optional<double> robot_radius) {
  return std::make_shared<MapData>(map_from_json(text, source, {start, goal, robot_radius}));
}

// Occupancy values from a numpy array of bool (True occupied), int8 (-1 unknown,
// 0..100), uint8 (0..100, 255 unknown: int8's -1 read as unsigned) or another integer
// type (-1..100). `top_row_first`: the array's row 0 is the map's top (an image).
MapPtr map_from_occupancy(const py::array& array, double resolution, hp::Vec2d origin, double yaw,
                          std::optional<double> robot_radius, const std::string& row0,
                          int occupied_threshold, bool unknown_is_free,
                          long long min_obstacle_cells, const std::string& name) {
  const std::string source;  // made in memory: messages name the field alone
  if (row0 != "bottom" && row0 != "top")
    fail(source, "row0", "expected \"bottom\" or \"top\", got '" + row0 + "'");
  if (array.ndim() != 2)
    fail(source, "grid",
         "expected a 2-D array (rows, columns), got " + std::to_string(array.ndim()) +
             " dimensions");
  const char kind = array.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u')
    fail(source, "grid",
         "expected an array of bool or integers (occupancy -1..100), got dtype " +
             std::string(py::str(array.dtype())));
  const bool unsigned_bytes = kind == 'u' && array.dtype().itemsize() == 1;
  const py::ssize_t height = array.shape(0), width = array.shape(1);
  if (height <= 0 || width <= 0) fail(source, "grid", "has no cells");
  if (height > hp::kMaxGridSide || width > hp::kMaxGridSide)
    fail(source, "grid",
         "more than " + std::to_string(hp::kMaxGridSide) + " cells along a side (the limit)");
  const auto values =
      py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!values) throw py::error_already_set();
  hp::OccupancyGrid grid;
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.resolution = resolution;
  grid.origin = origin;
  grid.yaw = yaw;
  grid.cells.resize(static_cast<std::size_t>(width * height));
  const long long* data = values.data();
  for (py::ssize_t row = 0; row < height; ++row) {
    const py::ssize_t y = row0 == "top" ? height - 1 - row : row;
    for (py::ssize_t x = 0; x < width; ++x) {
      long long v = data[row * width + x];
      if (kind == 'b') v = v != 0 ? 100 : 0;
      if (unsigned_bytes && v == 255) v = -1;
      if (v < -1 || v > 100)
        fail(source, "grid[" + std::to_string(row) + ", " + std::to_string(x) + "]",
             "occupancy " + std::to_string(v) + " outside -1..100" +
                 (unsigned_bytes ? " (uint8: 0..100, 255 unknown)" : ""));
      grid.cells[static_cast<std::size_t>(y * width + x)] = static_cast<std::int8_t>(v);
    }
  }
  const hp::GridOptions options =
      grid_options(unknown_is_free, min_obstacle_cells, occupied_threshold, source);
  return std::make_shared<MapData>(
      map_from_grid(std::move(grid), options, source, name, robot_radius));
}

// ---- Python values of the map and the results ------------------------------------

py::tuple point_tuple(hp::Vec2d p) {
  return py::make_tuple(p.x, p.y);
}

py::dict obstacle_dict(const hp::Obstacle& o) {
  py::dict item;
  item["type"] = hp::to_string(o.shape);
  item["center"] = point_tuple(o.center);
  if (o.shape == hp::ObstacleShape::circle) {
    item["radius"] = o.radius;
  } else {
    item["size"] = point_tuple(o.size);
    item["angle_deg"] = o.angle_deg;
  }
  if (o.repulsion) item["repulsion"] = *o.repulsion;
  return item;
}

py::dict model_dict(const hp::ModelObstacle& m) {
  py::dict item;
  item["type"] = m.shape == hp::ObstacleShape::circle ? "circle" : "super_ellipse";
  item["center"] = point_tuple(m.center);
  if (m.shape == hp::ObstacleShape::circle) {
    item["radius"] = m.radius;
  } else {
    item["alpha"] = m.alpha;
    item["beta"] = m.beta;
    item["angle_deg"] = m.angle_deg;
    item["eta"] = m.eta;
  }
  item["repulsion"] = m.repulsion;
  return item;
}

py::list model_list(const std::vector<hp::ModelObstacle>& models) {
  py::list out;
  for (const hp::ModelObstacle& m : models) out.append(model_dict(m));
  return out;
}

// The planner keys' values as a map file's "planner" block writes them.
py::dict parameters_dict(const hp::PlannerParameters& parameters) {
  py::dict out;
  for (const hp::PlannerKey& key : hp::kPlannerKeys) {
    switch (key.kind) {
      case hp::PlannerKeyKind::number: out[key.name] = parameters.*key.number; break;
      case hp::PlannerKeyKind::integer: out[key.name] = key.integer_value(parameters); break;
      case hp::PlannerKeyKind::boolean: out[key.name] = parameters.*key.boolean; break;
      case hp::PlannerKeyKind::choice: out[key.name] = key.choice_name(parameters); break;
    }
  }
  return out;
}

// The planner keys given as keyword arguments ("key=value", the CLI's --set), applied by
// the CLI's reader; an error names the key ("planner.r0"), not the map.
hp::PlannerParameters with_settings(hp::PlannerParameters parameters,
                                    const std::vector<std::string>& settings) {
  for (const std::string& assignment : settings) {
    try {
      io::set_parameter(parameters, assignment);
    } catch (const io::MapError& e) {
      throw renamed(e, "");
    }
  }
  return parameters;
}

// A numpy view of `count` rows of `columns` doubles at `data`, kept alive by `owner`,
// read-only: it is the result's own memory.
py::array view(const double* data, std::size_t count, std::size_t columns, py::handle owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count)};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(columns * sizeof(double))};
  if (columns > 1) {
    shape.push_back(static_cast<py::ssize_t>(columns));
    strides.push_back(sizeof(double));
  }
  static const double empty[2] = {0, 0};
  py::array array(py::dtype::of<double>(), shape, strides, count > 0 ? data : empty, owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

// ---- results ----------------------------------------------------------------------

struct Result {
  hp::GridPlan plan;  ///< .result for every map; the rest for grids
  MapPtr map;
  hp::Vec2d start{}, goal{};

  const hp::PlanResult& r() const { return plan.result; }
};

py::dict stats_dict(const Result& result) {
  const hp::PlanResult& r = result.r();
  py::dict phases;
  for (const hp::PhaseTime& phase : r.stats.phases) phases[phase.phase.c_str()] = phase.ms;
  return py::dict("steps"_a = r.stats.steps, "newton_iterations"_a = r.stats.newton_iterations,
                  "reversals"_a = r.stats.reversals, "rotations"_a = r.stats.rotations,
                  "time_ms"_a = r.stats.time_ms, "legs"_a = r.legs, "phases"_a = phases);
}

py::list attempts_list(const Result& result) {
  py::list out;
  for (const hp::PlanAttempt& a : result.r().attempts)
    out.append(py::dict("what"_a = a.what, "reason"_a = hp::to_string(a.reason),
                        "steps"_a = a.steps, "time_ms"_a = a.time_ms));
  return out;
}

py::list barrier_list(const Result& result) {
  py::list out;
  for (const hp::BarrierLink& link : result.r().barrier) {
    py::dict item;
    if (link.obstacle >= 0)
      item["obstacle"] = link.obstacle;
    else
      item["bounds"] = hp::to_string(link.side);
    item["witness"] = point_tuple(link.witness);
    out.append(item);
  }
  return out;
}

std::string result_json(const Result& result) {
  if (result.map && result.map->grid)
    return io::result_to_json(result.plan, result.map->grid->grid, result.map->source);
  return io::result_to_json(result.r());
}

hp::PlanOptions plan_options(double time_limit_s) {
  hp::PlanOptions options;
  options.time_limit_s = time_limit_s;
  return options;
}

// Plans a query on a map (GIL released). `parameters` already hold the settings.
Result plan_query(const MapPtr& map, const hp::Problem& problem,
                  const hp::PlannerParameters& parameters, double time_limit_s) {
  Result result;
  result.map = map;
  result.start = problem.start;
  result.goal = problem.goal;
  const hp::PlanOptions options = plan_options(time_limit_s);
  py::gil_scoped_release release;
  try {
    if (map->grid) {
      result.plan = hp::plan(map->grid->model, problem.start, problem.goal, problem.robot_radius,
                             parameters, options);
    } else {
      result.plan.result = hp::plan(problem, parameters, options);
    }
  } catch (const hp::InvalidInput& e) {
    throw in_source(map->source, e);
  }
  return result;
}

// The problem a query plans: the map's with the query's start, goal and radius.
hp::Problem query_problem(const MapData& map, std::optional<hp::Vec2d> start,
                          std::optional<hp::Vec2d> goal, std::optional<double> robot_radius) {
  if (!start && !map.has_start)
    fail(map.source, "start", "the map has no start: give start=(x, y)");
  if (!goal && !map.has_goal) fail(map.source, "goal", "the map has no goal: give goal=(x, y)");
  hp::Problem problem;
  if (map.grid) {
    // A grid's problem is rebuilt by plan(GridModel, ...); only the query is needed.
    problem.robot_radius =
        robot_radius ? checked_robot_radius(map.source, robot_radius) : map.problem.robot_radius;
  } else {
    problem = map.problem;
    if (robot_radius) problem.robot_radius = *robot_radius;
  }
  problem.start = start.value_or(map.problem.start);
  problem.goal = goal.value_or(map.problem.goal);
  return problem;
}

double time_limit_seconds(py::handle value) {
  if (value.is_none()) return 0;
  const double seconds = value.cast<double>();
  if (std::isnan(seconds) || seconds < 0)
    fail("", "time_limit", "must be >= 0 seconds (0 or None: no limit)");
  return seconds;
}

Result plan_map(const MapPtr& map, py::handle start, py::handle goal, py::handle robot_radius,
                const std::vector<std::string>& settings, py::handle time_limit) {
  const hp::Problem problem = query_problem(
      *map, to_optional_point(start, "start"), to_optional_point(goal, "goal"),
      robot_radius.is_none() ? std::nullopt : std::optional<double>(robot_radius.cast<double>()));
  const hp::PlannerParameters parameters = with_settings(map->parameters, settings);
  return plan_query(map, problem, parameters, time_limit_seconds(time_limit));
}

// ---- prepared worlds --------------------------------------------------------------

// A map prepared for many queries: hp::PreparedWorld for a JSON map; for a grid, its
// model (made with the map) and the parameters, planned by plan(GridModel, ...).
struct World {
  MapPtr map;
  hp::PlannerParameters parameters;
  double robot_radius = 0;
  std::shared_ptr<const hp::PreparedWorld> world;  ///< JSON maps
  std::vector<hp::ModelObstacle> grid_models;      ///< grids: the models every plan uses
};

World make_world(const MapPtr& map, const std::vector<std::string>& settings,
                 std::optional<double> robot_radius) {
  World world;
  world.map = map;
  world.parameters = with_settings(map->parameters, settings);
  hp::Problem problem = map->problem;
  if (robot_radius) {
    if (map->grid) {
      problem = hp::grid_problem(map->grid->model, {}, {},
                                 checked_robot_radius(map->source, robot_radius));
      problem.name = map->problem.name;
    } else {
      problem.robot_radius = *robot_radius;
    }
  }
  world.robot_radius = problem.robot_radius;
  py::gil_scoped_release release;
  try {
    world.world = std::make_shared<const hp::PreparedWorld>(problem, world.parameters);
  } catch (const hp::InvalidInput& e) {
    throw in_source(map->source, e);
  }
  if (map->grid) {
    world.grid_models = world.world->model();
    world.world.reset();  // grids plan through plan(GridModel, ...)
  }
  return world;
}

Result plan_world(const World& world, py::handle start_value, py::handle goal_value,
                  py::handle time_limit) {
  const hp::Vec2d start = to_point(start_value, "start");
  const hp::Vec2d goal = to_point(goal_value, "goal");
  const hp::PlanOptions options = plan_options(time_limit_seconds(time_limit));
  Result result;
  result.map = world.map;
  result.start = start;
  result.goal = goal;
  {
    py::gil_scoped_release release;
    try {
      if (world.world) {
        result.plan.result = world.world->plan(start, goal, options);
      } else {
        result.plan = hp::plan(world.map->grid->model, start, goal, world.robot_radius,
                               world.parameters, options);
      }
    } catch (const hp::InvalidInput& e) {
      throw in_source(world.map->source, e);
    }
  }
  return result;
}

// Benchmark: `count` plans of one query timed one by one in C++, with the GIL released
// around the loop, as plan_world() plans them. Seconds per plan.
py::array_t<double> time_world_plans(const World& world, py::handle start_value,
                                     py::handle goal_value, long count, double time_limit) {
  const hp::Vec2d start = to_point(start_value, "start");
  const hp::Vec2d goal = to_point(goal_value, "goal");
  const hp::PlanOptions options = plan_options(time_limit);
  std::vector<double> seconds(static_cast<std::size_t>(std::max(0L, count)));
  {
    py::gil_scoped_release release;
    for (double& s : seconds) {
      const auto t0 = std::chrono::steady_clock::now();
      if (world.world) {
        const hp::PlanResult r = world.world->plan(start, goal, options);
        (void)r;
      } else {
        const hp::GridPlan r = hp::plan(world.map->grid->model, start, goal, world.robot_radius,
                                        world.parameters, options);
        (void)r;
      }
      s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  return py::array_t<double>(static_cast<py::ssize_t>(seconds.size()), seconds.data());
}

// Benchmark: `count` plans of homotopath::plan() on the map with one query, timed one by
// one in C++ as plan_map() plans them (JSON maps). Seconds per plan.
py::array_t<double> time_map_plans(const MapPtr& map, py::handle start_value, py::handle goal_value,
                                   long count, double time_limit) {
  if (map->grid) fail(map->source, "map", "a JSON map, not a grid");
  const hp::Problem problem = query_problem(*map, to_point(start_value, "start"),
                                            to_point(goal_value, "goal"), std::nullopt);
  const hp::PlanOptions options = plan_options(time_limit);
  std::vector<double> seconds(static_cast<std::size_t>(std::max(0L, count)));
  {
    py::gil_scoped_release release;
    for (double& s : seconds) {
      const auto t0 = std::chrono::steady_clock::now();
      const hp::PlanResult r = hp::plan(problem, map->parameters, options);
      (void)r;
      s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  return py::array_t<double>(static_cast<py::ssize_t>(seconds.size()), seconds.data());
}

// ---- path checks ------------------------------------------------------------------

struct PathVerdict {
  bool ok = false;
  double min_clearance = 0;
  std::size_t closest_segment = 0;
  std::string message;
  // JSON maps (check_path)
  bool starts_at_start = true, ends_at_goal = true, collision_free = false, inside_bounds = true;
  long closest_obstacle = -1;
  // grids (check_path_on_grid)
  std::optional<std::size_t> failing_segment;
  std::optional<std::pair<int, int>> closest_cell;
  bool outside_closest = false;
};

PathVerdict check_map_path(const MapPtr& map, py::handle path_value, py::handle robot_radius) {
  const std::vector<hp::Vec2d> path = to_path(path_value);
  if (path.empty()) fail("", "path", "has no points");
  const std::optional<double> radius =
      robot_radius.is_none() ? std::nullopt : std::optional<double>(robot_radius.cast<double>());
  PathVerdict verdict;
  py::gil_scoped_release release;
  try {
    if (map->grid) {
      const hp::GridPathCheck check = hp::check_path_on_grid(
          map->grid->model, path,
          radius ? checked_robot_radius(map->source, radius) : map->problem.robot_radius);
      verdict.ok = check.ok;
      verdict.collision_free = check.ok;
      verdict.min_clearance = check.min_clearance;
      verdict.closest_segment = check.closest_segment;
      verdict.message = check.message;
      if (!check.ok) verdict.failing_segment = check.failing_segment;
      if (check.closest_x >= 0)
        verdict.closest_cell = std::make_pair(check.closest_x, check.closest_y);
      verdict.outside_closest = check.outside_closest;
      return verdict;
    }
    hp::Problem problem = map->problem;
    if (radius) problem.robot_radius = *radius;
    // A map without a start or goal checks the path's own ends.
    if (!map->has_start) problem.start = path.front();
    if (!map->has_goal) problem.goal = path.back();
    const hp::PathCheck check = hp::check_path(problem, path);
    verdict.ok = check.ok;
    verdict.min_clearance = check.min_clearance;
    verdict.closest_segment = check.closest_segment;
    verdict.message = check.message;
    verdict.starts_at_start = check.starts_at_start;
    verdict.ends_at_goal = check.ends_at_goal;
    verdict.collision_free = check.collision_free;
    verdict.inside_bounds = check.inside_bounds;
    verdict.closest_obstacle = check.closest_obstacle;
    return verdict;
  } catch (const hp::InvalidInput& e) {
    throw in_source(map->source, e);
  }
}

// ---- the map's shapes as arrays, for plot() ----------------------------------------

// Circles (N, 3): cx, cy, r. Rectangles (M, 5): cx, cy, width, height, angle_deg.
py::tuple obstacle_arrays(const hp::Problem& problem) {
  std::size_t circles = 0;
  for (const hp::Obstacle& o : problem.obstacles) circles += o.shape == hp::ObstacleShape::circle;
  py::array_t<double> c({static_cast<py::ssize_t>(circles), py::ssize_t{3}});
  py::array_t<double> r(
      {static_cast<py::ssize_t>(problem.obstacles.size() - circles), py::ssize_t{5}});
  auto cv = c.mutable_unchecked<2>();
  auto rv = r.mutable_unchecked<2>();
  py::ssize_t i = 0, j = 0;
  for (const hp::Obstacle& o : problem.obstacles) {
    if (o.shape == hp::ObstacleShape::circle) {
      cv(i, 0) = o.center.x, cv(i, 1) = o.center.y, cv(i, 2) = o.radius;
      ++i;
    } else {
      rv(j, 0) = o.center.x, rv(j, 1) = o.center.y, rv(j, 2) = o.size.x, rv(j, 3) = o.size.y;
      rv(j, 4) = o.angle_deg;
      ++j;
    }
  }
  return py::make_tuple(c, r);
}

const GridPart& grid_of(const MapData& map, const char* what) {
  if (!map.grid) throw py::attribute_error(std::string(what) + ": only an occupancy grid has it");
  return *map.grid;
}

py::list planner_keys() {
  py::list out;
  for (const io::PlannerKeyHelp& key : io::planner_key_help())
    out.append(py::dict("name"_a = key.name, "default"_a = key.default_value,
                        "meaning"_a = key.meaning, "unit"_a = key.unit, "range"_a = key.range));
  return out;
}

std::string map_repr(const MapData& map) {
  std::string text = "<homotopath.Map";
  if (!map.problem.name.empty()) text += " '" + map.problem.name + "'";
  if (map.grid)
    text += ": grid " + std::to_string(map.grid->model.width) + " x " +
            std::to_string(map.grid->model.height) + " cells, " +
            std::to_string(map.grid->model.rectangles.size()) + " rectangles>";
  else
    text += ": " + std::to_string(map.problem.obstacles.size()) + " obstacles>";
  return text;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The C++ half of homotopath; use the homotopath package, not this module.";
  m.attr("__version__") = HOMOTOPATH_VERSION;

  py::object invalid_input = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "homotopath.InvalidInput",
      "Bad input: a ValueError whose message names the file (when there is one) and the\n"
      "field, as the homotopath CLI's errors do: 'maps/a.json: obstacles[3].radius: must\n"
      "be > 0'. Attributes: field (e.g. 'obstacles[3].radius', 'start', 'planner.r0'; may\n"
      "be '') and source (the file, or '').",
      PyExc_ValueError, nullptr));
  if (!invalid_input) throw py::error_already_set();
  g_invalid_input = invalid_input.ptr();
  m.attr("InvalidInput") = invalid_input;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::MapError& e) {
      raise_invalid_input(e.what(), python_field(e.field()), e.file());
    } catch (const hp::InvalidInput& e) {
      raise_invalid_input(e.what(), python_field(e.field()), "");
    }
  });

  py::class_<MapData, MapPtr> map_class(m, "Map", R"doc(
A map to plan on: a JSON map (obstacles, bounds, robot radius, planner settings and
perhaps a start and goal) or an occupancy grid. Immutable. Make one with Map.load(),
Map.from_dict(), Map.from_json() or Map.from_occupancy().)doc");
  map_class
      .def_static(
          "load",
          [](const std::string& path, py::handle start, py::handle goal, py::handle robot_radius,
             bool unknown_is_free, long long min_obstacle_cells) {
            return load_map(
                path, to_optional_point(start, "start"), to_optional_point(goal, "goal"),
                robot_radius.is_none() ? std::nullopt
                                       : std::optional<double>(robot_radius.cast<double>()),
                unknown_is_free, min_obstacle_cells);
          },
          "path"_a, py::kw_only(), "start"_a = py::none(), "goal"_a = py::none(),
          "robot_radius"_a = py::none(), "unknown_is_free"_a = false, "min_obstacle_cells"_a = 0,
          R"doc(
Reads a map file: JSON (the CLI's map format) or an occupancy grid (a map_server .yaml
naming a PGM or PNG image). start, goal and robot_radius replace the file's, as the CLI's
--start, --goal and --robot-radius do (a grid has no start or goal, and robot radius 0
unless given). unknown_is_free and min_obstacle_cells are the grid options of the CLI's
--unknown free and --min-obstacle-cells. Raises InvalidInput naming the file and field.)doc")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source, py::handle start, py::handle goal,
             py::handle robot_radius) {
            return parse_map(
                text, source, to_optional_point(start, "start"), to_optional_point(goal, "goal"),
                robot_radius.is_none() ? std::nullopt
                                       : std::optional<double>(robot_radius.cast<double>()));
          },
          "text"_a, "source"_a = "<map>", py::kw_only(), "start"_a = py::none(),
          "goal"_a = py::none(), "robot_radius"_a = py::none(),
          R"doc(
A map from JSON text in the map format; source names it in error messages.)doc")
      .def_static(
          "from_occupancy",
          [](const py::array& grid, double resolution, py::handle origin, double yaw,
             py::handle robot_radius, const std::string& row0, int occupied_threshold,
             bool unknown_is_free, long long min_obstacle_cells, const std::string& name) {
            // map_server's origin [x, y, yaw] is taken as it is written in a YAML file.
            if (py::isinstance<py::sequence>(origin) && !py::isinstance<py::str>(origin) &&
                py::len(origin) == 3) {
              const py::sequence xyz = py::reinterpret_borrow<py::sequence>(origin);
              if (yaw != 0) fail("", "yaw", "given twice: as yaw and as origin[2]");
              try {
                yaw = xyz[2].cast<double>();
              } catch (const py::cast_error&) {
                PyErr_Clear();
                fail("", "origin[2]", "expected a number (the yaw, radians)");
              }
              const py::tuple xy = py::make_tuple(xyz[0], xyz[1]);
              return map_from_occupancy(
                  grid, resolution, to_point(xy, "origin"), yaw,
                  robot_radius.is_none() ? std::nullopt
                                         : std::optional<double>(robot_radius.cast<double>()),
                  row0, occupied_threshold, unknown_is_free, min_obstacle_cells, name);
            }
            return map_from_occupancy(
                grid, resolution, to_point(origin, "origin"), yaw,
                robot_radius.is_none() ? std::nullopt
                                       : std::optional<double>(robot_radius.cast<double>()),
                row0, occupied_threshold, unknown_is_free, min_obstacle_cells, name);
          },
          "grid"_a, "resolution"_a, "origin"_a = py::make_tuple(0.0, 0.0), "yaw"_a = 0.0,
          py::kw_only(), "robot_radius"_a = py::none(), "row0"_a = "bottom",
          "occupied_threshold"_a = 65, "unknown_is_free"_a = false, "min_obstacle_cells"_a = 0,
          "name"_a = "",
          R"doc(
A map from an occupancy grid in a 2-D numpy array of shape (height, width).

Values: bool (True occupied), int8 as nav_msgs/OccupancyGrid (-1 unknown, 0..100 the
occupancy in percent), uint8 (0..100, 255 unknown: int8's -1 read unsigned) or any other
integer type holding -1..100. A cell of value >= occupied_threshold is blocked; unknown
cells are blocked unless unknown_is_free; min_obstacle_cells frees smaller blobs.

Row order: with row0="bottom" (the default, nav_msgs/OccupancyGrid's order) grid[0] is
the row at the origin, so grid[y, x] is cell (x, y) and
np.asarray(msg.data, np.int8).reshape(msg.info.height, msg.info.width) is read as the
message means it. With row0="top", grid[0] is the map's top row, as in an image read
from a file or drawn by imshow's default origin="upper".

Cell (x, y) covers origin + R(yaw) [x, x+1] x [y, y+1] * resolution (world units per
cell). origin may also be map_server's [x, y, yaw]. Raises InvalidInput naming the field (grid[row, column], resolution, origin[0],
yaw, occupied_threshold, ...).)doc")
      .def_property_readonly(
          "name", [](const MapData& map) { return map.problem.name; }, "The map's name.")
      .def_property_readonly(
          "source", [](const MapData& map) { return map.source; },
          "The file the map was read from ('' for one made in memory).")
      .def_property_readonly(
          "is_grid", [](const MapData& map) { return static_cast<bool>(map.grid); },
          "True for an occupancy grid.")
      .def_property_readonly(
          "start",
          [](const MapData& map) -> py::object {
            return map.has_start ? py::object(point_tuple(map.problem.start)) : py::none();
          },
          "The map's start (x, y), or None.")
      .def_property_readonly(
          "goal",
          [](const MapData& map) -> py::object {
            return map.has_goal ? py::object(point_tuple(map.problem.goal)) : py::none();
          },
          "The map's goal (x, y), or None.")
      .def_property_readonly(
          "robot_radius", [](const MapData& map) { return map.problem.robot_radius; },
          "The robot's radius, world units.")
      .def_property_readonly(
          "bounds",
          [](const MapData& map) -> py::object {
            if (!map.problem.bounds) return py::none();
            return py::make_tuple(point_tuple(map.problem.bounds->min),
                                  point_tuple(map.problem.bounds->max));
          },
          "((xmin, ymin), (xmax, ymax)) that the robot's centre stays inside, or None.")
      .def_property_readonly(
          "obstacles",
          [](const MapData& map) {
            py::list out;
            for (const hp::Obstacle& o : map.problem.obstacles) out.append(obstacle_dict(o));
            return out;
          },
          "The obstacles as dicts in the map format (a grid: its rectangles and four walls).")
      .def_property_readonly(
          "parameters", [](const MapData& map) { return parameters_dict(map.parameters); },
          "The map's planner settings, every planner key (homotopath.planner_keys()).")
      .def(
          "model",
          [](const MapData& map, const std::vector<std::string>& settings) {
            const hp::PlannerParameters parameters = with_settings(map.parameters, settings);
            try {
              return model_list(hp::obstacle_models(map.problem, parameters));
            } catch (const hp::InvalidInput& e) {
              throw in_source(map.source, e);
            }
          },
          "settings"_a = std::vector<std::string>{},
          "The planner's obstacle models (list of dicts) for settings 'key=value'.")
      .def(
          "to_json",
          [](const MapData& map) {
            return io::map_to_json(map.problem, &map.parameters, map.has_start && map.has_goal);
          },
          "The map as JSON text in the map format (a grid: its rectangles).")
      .def("_obstacle_arrays", [](const MapData& map) { return obstacle_arrays(map.problem); })
      .def_property_readonly(
          "grid",
          [](py::object self) {
            const GridPart& g = grid_of(self.cast<const MapData&>(), "grid");
            py::array a(py::dtype("int8"), {g.grid.height, g.grid.width}, g.grid.cells.data(),
                        self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "Grids: the occupancy values (height, width) int8, row 0 at the origin (bottom).")
      .def_property_readonly(
          "blocked",
          [](py::object self) {
            const GridPart& g = grid_of(self.cast<const MapData&>(), "blocked");
            py::array a(py::dtype("uint8"), {g.model.height, g.model.width}, g.model.blocked.data(),
                        self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a.attr("view")(py::dtype("bool"));
          },
          "Grids: the blocked cells (height, width) bool, row 0 at the origin (bottom).")
      .def_property_readonly(
          "resolution",
          [](const MapData& map) { return grid_of(map, "resolution").grid.resolution; },
          "Grids: world units per cell.")
      .def_property_readonly(
          "origin",
          [](const MapData& map) { return point_tuple(grid_of(map, "origin").grid.origin); },
          "Grids: the world position of the corner of cell (0, 0).")
      .def_property_readonly(
          "yaw", [](const MapData& map) { return grid_of(map, "yaw").grid.yaw; },
          "Grids: the rotation of the grid's x axis, radians counter-clockwise.")
      .def_property_readonly(
          "rectangles",
          [](const MapData& map) {
            const auto& rects = grid_of(map, "rectangles").model.rectangles;
            py::array_t<int> out({static_cast<py::ssize_t>(rects.size()), py::ssize_t{4}});
            auto v = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < rects.size(); ++i) {
              const auto k = static_cast<py::ssize_t>(i);
              v(k, 0) = rects[i].x0, v(k, 1) = rects[i].y0, v(k, 2) = rects[i].x1,
                   v(k, 3) = rects[i].y1;
            }
            return out;
          },
          "Grids: the rectangles covering the blocked cells, (M, 4) int: x0, y0, x1, y1 "
          "(cells x0 <= x < x1, y0 <= y < y1).")
      .def_property_readonly(
          "removed_cells",
          [](const MapData& map) { return grid_of(map, "removed_cells").model.removed_cells; },
          "Grids: cells of the speckle freed by min_obstacle_cells.")
      .def("__repr__", [](const MapData& map) { return map_repr(map); });

  py::class_<Result>(m, "Result", R"doc(
What a plan gives. success is True only when the goal was reached and the path passed the
exact check against the true shapes (a grid: against its cells too).)doc")
      .def_property_readonly(
          "success", [](const Result& r) { return r.r().success(); },
          "True when the goal was reached and the path passed the exact check.")
      .def_property_readonly(
          "reason", [](const Result& r) { return hp::to_string(r.r().reason); },
          "Why the plan ended: 'goal_reached', 'time_limit', 'no_path_exists', ...")
      .def_property_readonly(
          "detail", [](const Result& r) { return r.r().detail; }, "A sentence saying why.")
      .def_property_readonly(
          "path",
          [](py::object self) {
            const auto& path = self.cast<const Result&>().r().path;
            return view(path.empty() ? nullptr : &path[0].x, path.size(), 2, self);
          },
          "The path, an (N, 2) float64 read-only numpy array over the result's own memory, "
          "world units; on success from the start exactly to the goal exactly.")
      .def_property_readonly(
          "lambdas",
          [](py::object self) {
            const auto& lambda = self.cast<const Result&>().r().lambda;
            return view(lambda.data(), lambda.size(), 1, self);
          },
          "The homotopy parameter of each path point, (N,) float64 read-only.")
      .def_property_readonly(
          "length", [](const Result& r) { return r.r().length; }, "Path length, world units.")
      .def_property_readonly(
          "min_clearance", [](const Result& r) { return r.r().min_clearance; },
          "Smallest distance from the path to a true obstacle minus the robot radius (inf "
          "without obstacles).")
      .def_property_readonly("stats", &stats_dict, R"doc(
{'steps', 'newton_iterations', 'reversals', 'rotations', 'time_ms', 'legs', 'phases':
{phase: ms}} as in the result file.)doc")
      .def_property_readonly(
          "attempts", &attempts_list,
          "Auto mode: each leg traced or retried, [{'what', 'reason', 'steps', 'time_ms'}].")
      .def_property_readonly("barrier", &barrier_list,
                             "With no_path_exists: the obstacles and sides of the bounds that "
                             "wall the start off, [{'obstacle' or 'bounds', 'witness'}].")
      .def_property_readonly(
          "parameters", [](const Result& r) { return parameters_dict(r.r().parameters); },
          "The planner settings the plan used.")
      .def_property_readonly(
          "model", [](const Result& r) { return model_list(r.r().model); },
          "The obstacle models the plan used (list of dicts, world units).")
      .def_property_readonly(
          "start", [](const Result& r) { return point_tuple(r.start); }, "The query's start.")
      .def_property_readonly(
          "goal", [](const Result& r) { return point_tuple(r.goal); }, "The query's goal.")
      .def_property_readonly(
          "grid_check",
          [](const Result& r) -> py::object {
            if (!r.map || !r.map->grid || (!r.r().success() && r.plan.grid_check.message.empty()))
              return py::none();
            return py::dict(
                "ok"_a = r.plan.grid_check.ok, "min_clearance"_a = r.plan.grid_check.min_clearance,
                "message"_a = r.plan.grid_check.message, "time_ms"_a = r.plan.grid_check_ms);
          },
          "Grids: the exact check of the path against the cells, or None.")
      .def("to_json", &result_json,
           "The result file's JSON text, as `homotopath plan -o` writes it.")
      .def("__bool__", [](const Result& r) { return r.r().success(); })
      .def("__repr__", [](const Result& r) {
        std::ostringstream text;
        text << "<homotopath.Result " << (r.r().success() ? "success" : "failed") << " ("
             << hp::to_string(r.r().reason) << "), " << r.r().path.size() << " points, length "
             << io::short_number(r.r().length) << ">";
        return text.str();
      });

  py::class_<World>(m, "PreparedWorld", R"doc(
A map prepared for many plans (a robot that replans): the map and the settings are
checked, and the obstacle models built, once. plan() gives what homotopath.plan() gives
for the map with that query, bit for bit. Several threads may plan on one PreparedWorld
at once: plan() releases the GIL.)doc")
      .def(py::init([](const MapPtr& map, const std::vector<std::string>& settings,
                       py::handle robot_radius) {
             return make_world(map, settings,
                               robot_radius.is_none()
                                   ? std::nullopt
                                   : std::optional<double>(robot_radius.cast<double>()));
           }),
           "map"_a, "settings"_a = std::vector<std::string>{}, "robot_radius"_a = py::none())
      .def("plan", &plan_world, "start"_a, "goal"_a, "time_limit"_a = 1.0, R"doc(
Plans from start to goal (each (x, y)); time_limit in seconds (0 or None: no limit).
Raises InvalidInput for a start or goal the planner refuses (field 'start' or 'goal').)doc")
      .def_property_readonly(
          "map", [](const World& w) { return w.map; }, "The map.")
      .def_property_readonly(
          "parameters", [](const World& w) { return parameters_dict(w.parameters); },
          "The planner settings every plan uses.")
      .def_property_readonly(
          "robot_radius", [](const World& w) { return w.robot_radius; }, "The robot radius.")
      .def_property_readonly(
          "model",
          [](const World& w) { return model_list(w.world ? w.world->model() : w.grid_models); },
          "The obstacle models every plan uses.")
      .def("__repr__", [](const World& w) {
        return "<homotopath.PreparedWorld of " + map_repr(*w.map).substr(1);
      });

  py::class_<PathVerdict>(m, "PathCheck", R"doc(
The exact check of a path (check_path): ok, min_clearance (distance to the nearest true
obstacle, or blocked cell, minus the robot radius) and a message saying what failed.)doc")
      .def_readonly("ok", &PathVerdict::ok)
      .def_readonly("min_clearance", &PathVerdict::min_clearance)
      .def_readonly("closest_segment", &PathVerdict::closest_segment)
      .def_readonly("message", &PathVerdict::message)
      .def_readonly("starts_at_start", &PathVerdict::starts_at_start)
      .def_readonly("ends_at_goal", &PathVerdict::ends_at_goal)
      .def_readonly("collision_free", &PathVerdict::collision_free)
      .def_readonly("inside_bounds", &PathVerdict::inside_bounds)
      .def_readonly("closest_obstacle", &PathVerdict::closest_obstacle,
                    "JSON maps: the nearest obstacle's index (-1 without obstacles).")
      .def_readonly("failing_segment", &PathVerdict::failing_segment,
                    "Grids: the first segment that fails, or None.")
      .def_readonly("closest_cell", &PathVerdict::closest_cell,
                    "Grids: the nearest blocked cell (x, y), or None.")
      .def_readonly("outside_closest", &PathVerdict::outside_closest,
                    "Grids: the grid's outside is nearer than any blocked cell.")
      .def("__bool__", [](const PathVerdict& v) { return v.ok; })
      .def("__repr__", [](const PathVerdict& v) {
        return std::string("<homotopath.PathCheck ") + (v.ok ? "ok" : "failed") +
               ", min_clearance " + io::short_number(v.min_clearance) +
               (v.message.empty() ? "" : ": " + v.message) + ">";
      });

  m.def("_plan", &plan_map, "map"_a, "start"_a, "goal"_a, "robot_radius"_a, "settings"_a,
        "time_limit"_a);
  m.def("_check_path", &check_map_path, "map"_a, "path"_a, "robot_radius"_a);
  m.def("_time_world_plans", &time_world_plans, "world"_a, "start"_a, "goal"_a, "count"_a,
        "time_limit"_a = 1.0);
  m.def("_time_map_plans", &time_map_plans, "map"_a, "start"_a, "goal"_a, "count"_a,
        "time_limit"_a = 1.0);
  m.def("planner_keys", &planner_keys, R"doc(
The planner keys plan() and PreparedWorld take as keywords: [{'name', 'default',
'meaning', 'unit', 'range'}], as `homotopath plan --help` lists them.)doc");
}
