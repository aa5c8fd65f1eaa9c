#include "homotopath/io/map_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <utility>

#include "homotopath/path_check.hpp"

namespace homotopath::io {

namespace {

// Ordered, so that written files keep a readable key order and the first
// unknown key reported is the first one in the file.
using Json = nlohmann::ordered_json;

// Written JSON puts a value on one line when it fits in this width.
constexpr std::size_t kLineWidth = 100;

std::string compose_what(const std::string& file, const std::string& field,
                         const std::string& message, int line, int column) {
  std::string what;
  if (!file.empty()) {
    what += file;
    if (line > 0) {
      what += ":" + std::to_string(line);
      if (column > 0) what += ":" + std::to_string(column);
    }
    what += ": ";
  }
  if (!field.empty()) what += field + ": ";
  return what + message;
}

std::string join_key(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

std::string join_index(const std::string& field, std::size_t index) {
  return field + "[" + std::to_string(index) + "]";
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string dump_compact(const Json& value);

// A short rendering of a JSON value for messages.
std::string describe(const Json& value) {
  const char* kind = value.is_string()    ? "a string"
                     : value.is_boolean() ? "a boolean"
                     : value.is_null()    ? "null"
                     : value.is_array()   ? "an array"
                     : value.is_object()  ? "an object"
                                          : "the number";
  std::string text = dump_compact(value);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  if (value.is_null()) return kind;
  return std::string(kind) + " " + text;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed,
                                const std::string& what) {
  std::string message = "unknown " + what + " '" + key + "'";
  std::string best;
  std::size_t best_distance = 3;  // suggest only near misses (typos)
  for (const std::string& candidate : allowed) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) best_distance = distance, best = candidate;
  }
  if (!best.empty()) return message + " (did you mean '" + best + "'?)";
  message += " (expected one of:";
  for (const std::string& candidate : allowed) message += " " + candidate;
  return message + ")";
}

// Line and column (1-based) of the character at `offset`.
std::pair<int, int> line_and_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') ++line, line_start = i + 1;
  }
  return {line, static_cast<int>(offset - line_start) + 1};
}

// nlohmann's messages begin "[json.exception.parse_error.101] parse error at
// line 3, column 7: "; keep only what went wrong (we compute the position ourselves).
std::string bare_json_message(const std::string& what) {
  std::string message = what;
  const std::size_t bracket = message.find("] ");
  if (message.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
    message = message.substr(bracket + 2);
  if (message.rfind("parse error", 0) == 0) {
    const std::size_t colon = message.find(": ");
    if (colon != std::string::npos) message = message.substr(colon + 2);
  }
  // "; last read: '...'" quotes the lexer's buffer, which often begins well
  // before the error: the line and column say more.
  const std::string last_read = "; last read: '";
  const std::size_t quote_start = message.find(last_read);
  if (quote_start != std::string::npos) {
    const std::size_t quote_end = message.find("'; ", quote_start + last_read.size());
    message.erase(quote_start,
                  quote_end == std::string::npos ? std::string::npos : quote_end + 1 - quote_start);
  }
  return message;
}

// Builds the document from SAX events so that syntax errors (and number
// overflow, which nlohmann reports without a position otherwise) get a line and
// column and the field being read, and duplicate keys are caught.
class DocumentBuilder {
 public:
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  bool null() { return add(nullptr); }
  bool boolean(bool value) { return add(value); }
  bool number_integer(Json::number_integer_t value) { return add(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return add(value); }
  bool number_float(Json::number_float_t value, const string_t&) { return add(value); }
  bool string(string_t& value) { return add(value); }
  bool binary(binary_t& value) { return add(Json::binary(value)); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& name) {
    Frame& frame = frames_.back();
    if (frame.container->contains(name)) {
      error_field_ = join_key(frame.field, name);
      error_message_ = "duplicate key '" + name + "'";
      return false;
    }
    frame.key = name;
    frame.key_pending = true;
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::json::exception& e) {
    // The position counts the characters read, so the offending one is the
    // last; a number overflow (error 406) is found after the whole number.
    constexpr int kNumberOverflow = 406;
    const std::size_t back =
        e.id == kNumberOverflow ? std::max<std::size_t>(token.size(), 1) : std::size_t{1};
    error_offset_ = position >= back ? position - back : 0;
    error_offset_known_ = true;
    // Name the value being read: a key was read but not its value, or an array item.
    if (!frames_.empty()) {
      const Frame& frame = frames_.back();
      error_field_ = frame.container->is_array() || frame.key_pending ? next_field() : frame.field;
    }
    error_message_ = bare_json_message(e.what());
    return false;
  }

  Json& document() { return document_; }
  bool error_offset_known() const { return error_offset_known_; }
  std::size_t error_offset() const { return error_offset_; }
  const std::string& error_field() const { return error_field_; }
  const std::string& error_message() const { return error_message_; }

 private:
  struct Frame {
    Json* container;
    std::string field;  // path of the container
    std::string key;    // objects: the key of the next value
    std::size_t count = 0;
    bool key_pending = false;  // objects: `key` was read, its value not yet
  };

  // Path of the value about to be added.
  std::string next_field() const {
    if (frames_.empty()) return "";
    const Frame& frame = frames_.back();
    return frame.container->is_object() ? join_key(frame.field, frame.key)
                                        : join_index(frame.field, frame.count);
  }

  Json* insert(Json value) {
    if (frames_.empty()) {
      document_ = std::move(value);
      return &document_;
    }
    Frame& frame = frames_.back();
    ++frame.count;
    frame.key_pending = false;
    if (frame.container->is_object()) {
      Json& slot = (*frame.container)[frame.key];
      slot = std::move(value);
      return &slot;
    }
    frame.container->push_back(std::move(value));
    return &frame.container->back();
  }

  bool add(Json value) {
    insert(std::move(value));
    return true;
  }
  bool open(Json container) {
    std::string field = next_field();
    if (frames_.size() >= kMaxDepth) {  // maps need a few levels; this bounds time and memory
      error_field_ = field;
      error_message_ = "nested deeper than " + std::to_string(kMaxDepth) + " levels";
      return false;
    }
    // The parent is not modified while this child is open, so the pointer stays valid.
    Json* slot = insert(std::move(container));
    frames_.push_back({slot, std::move(field), {}, 0, false});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  static constexpr std::size_t kMaxDepth = 64;

  Json document_;
  std::vector<Frame> frames_;
  std::size_t error_offset_ = 0;
  bool error_offset_known_ = false;
  std::string error_field_, error_message_;
};

Json parse_json(const std::string& text, const std::string& source) {
  DocumentBuilder builder;
  bool ok = false;
  try {
    ok = Json::sax_parse(text, &builder);
  } catch (const nlohmann::json::exception& e) {
    throw MapError(source, "", bare_json_message(e.what()));
  }
  if (ok) return std::move(builder.document());
  if (!builder.error_offset_known())  // duplicate key or nesting: no position, but the field
    throw MapError(source, builder.error_field(), builder.error_message());
  const auto [line, column] = line_and_column(text, builder.error_offset());
  throw MapError(source, builder.error_field(), builder.error_message(), line, column);
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw MapError(path, "", "cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw MapError(path, "", std::string("cannot read: ") + std::strerror(errno));
  return text.str();
}

// Typed access to the values of one document, with messages naming the field.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw MapError(source_, field, message);
  }

  const Json& object(const Json& value, const std::string& field) const {
    if (!value.is_object()) fail(field, "expected an object, got " + describe(value));
    return value;
  }

  const Json& array(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "expected an array, got " + describe(value));
    return value;
  }

  const Json& required(const Json& object_value, const char* key, const std::string& field,
                       const std::string& hint = "") const {
    const auto it = object_value.find(key);
    if (it == object_value.end())
      fail(join_key(field, key), "missing" + (hint.empty() ? "" : " (" + hint + ")"));
    return *it;
  }

  const Json* optional(const Json& object_value, const char* key) const {
    const auto it = object_value.find(key);
    return it == object_value.end() ? nullptr : &*it;
  }

  void check_keys(const Json& object_value, const std::string& field,
                  const std::vector<std::string>& allowed, const std::string& what = "key") const {
    for (const auto& item : object_value.items()) {
      bool known = false;
      for (const std::string& name : allowed) known = known || item.key() == name;
      if (!known) fail(join_key(field, item.key()), unknown_key_message(item.key(), allowed, what));
    }
  }

  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "expected a number, got " + describe(value));
    const double number_value = value.get<double>();
    if (!std::isfinite(number_value)) fail(field, "expected a finite number");
    return number_value;
  }

  long long integer(const Json& value, const std::string& field, long long lowest,
                    long long highest) const {
    if (!value.is_number()) fail(field, "expected an integer, got " + describe(value));
    long long integer_value = 0;
    if (value.is_number_integer() && !value.is_number_unsigned()) {
      integer_value = value.get<long long>();
    } else if (value.is_number_unsigned()) {
      const auto unsigned_value = value.get<unsigned long long>();
      if (unsigned_value > static_cast<unsigned long long>(highest))
        fail(field, "integer out of range (at most " + std::to_string(highest) + ")");
      integer_value = static_cast<long long>(unsigned_value);
    } else {
      // 40.0 or 1e5 are integers written as floats: accept them, reject 2.5.
      const double float_value = value.get<double>();
      if (!std::isfinite(float_value) || std::floor(float_value) != float_value)
        fail(field, "expected an integer, got " + describe(value));
      if (float_value < static_cast<double>(lowest) || float_value > static_cast<double>(highest))
        fail(field, "integer out of range [" + std::to_string(lowest) + ", " +
                        std::to_string(highest) + "]");
      integer_value = static_cast<long long>(float_value);
    }
    if (integer_value < lowest || integer_value > highest)
      fail(field, "integer out of range [" + std::to_string(lowest) + ", " +
                      std::to_string(highest) + "]");
    return integer_value;
  }

  bool boolean(const Json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, "expected true or false, got " + describe(value));
    return value.get<bool>();
  }

  std::string text(const Json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, "expected a string, got " + describe(value));
    return value.get<std::string>();
  }

  Vec2d point(const Json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 2)
      fail(field, "expected [x, y] (an array of two numbers), got " + describe(value));
    return {number(value[0], join_index(field, 0)), number(value[1], join_index(field, 1))};
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// ---- planner keys: one table for map files, --set and result files --------

enum class KeyKind { number, integer, boolean, choice };

struct PlannerKey {
  const char* name;
  KeyKind kind;
};

constexpr PlannerKey kPlannerKeys[] = {
    {"mode", KeyKind::choice},
    {"m1", KeyKind::number},
    {"m2", KeyKind::number},
    {"r0", KeyKind::number},
    {"delta", KeyKind::number},
    {"tolerance", KeyKind::number},
    {"max_newton", KeyKind::integer},
    {"rotation_deg", KeyKind::number},
    {"variable_radius", KeyKind::boolean},
    {"eta", KeyKind::integer},
    {"max_steps", KeyKind::integer},
    {"rectangle_model", KeyKind::choice},
    {"reversal_angle_deg", KeyKind::number},
    {"workspace_margin", KeyKind::number},
    {"clearance", KeyKind::number},
};

const std::vector<std::string>& planner_key_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const PlannerKey& key : kPlannerKeys) result.emplace_back(key.name);
    return result;
  }();
  return names;
}

const PlannerKey* find_planner_key(const std::string& name) {
  for (const PlannerKey& key : kPlannerKeys)
    if (name == key.name) return &key;
  return nullptr;
}

// Sets one planner key from a JSON value; `field` names it in messages.
void apply_planner_key(PlannerParameters& parameters, const std::string& name, const Json& value,
                       const Reader& reader, const std::string& field) {
  if (name == "mode") {
    const std::string mode = reader.text(value, field);
    if (mode == "auto") {
      parameters.mode = PlannerMode::automatic;
    } else if (mode == "paper") {
      parameters.mode = PlannerMode::paper;
    } else {
      reader.fail(field, "unknown mode '" + mode + "' (expected \"auto\" or \"paper\")");
    }
  } else if (name == "m1") {
    parameters.m1 = reader.number(value, field);
  } else if (name == "m2") {
    parameters.m2 = reader.number(value, field);
  } else if (name == "r0") {
    parameters.r0 = reader.number(value, field);
  } else if (name == "delta") {
    parameters.delta = reader.number(value, field);
  } else if (name == "tolerance") {
    parameters.tolerance = reader.number(value, field);
  } else if (name == "max_newton") {
    parameters.max_newton = static_cast<int>(reader.integer(value, field, INT_MIN, INT_MAX));
  } else if (name == "rotation_deg") {
    parameters.rotation_deg = reader.number(value, field);
  } else if (name == "variable_radius") {
    parameters.variable_radius = reader.boolean(value, field);
  } else if (name == "eta") {
    parameters.eta = static_cast<int>(reader.integer(value, field, INT_MIN, INT_MAX));
  } else if (name == "max_steps") {
    parameters.max_steps = static_cast<long>(reader.integer(
        value, field, std::numeric_limits<long>::min(), std::numeric_limits<long>::max()));
  } else if (name == "rectangle_model") {
    const std::string model = reader.text(value, field);
    if (model == "contain") {
      parameters.rectangle_model = RectangleModel::contain;
    } else if (model == "paper") {
      parameters.rectangle_model = RectangleModel::paper;
    } else {
      reader.fail(field,
                  "unknown rectangle model '" + model + "' (expected \"contain\" or \"paper\")");
    }
  } else if (name == "reversal_angle_deg") {
    parameters.reversal_angle_deg = reader.number(value, field);
  } else if (name == "workspace_margin") {
    parameters.workspace_margin = reader.number(value, field);
  } else if (name == "clearance") {
    parameters.clearance = reader.number(value, field);
  } else {
    reader.fail(field, unknown_key_message(name, planner_key_names(), "planner key"));
  }
}

// Map files keep eta = 0 ("the mode's default"); result files say which eta was used.
enum class EtaOutput { as_set, resolved };

Json planner_to_json(const PlannerParameters& parameters, EtaOutput eta_output) {
  Json planner = Json::object();
  planner["mode"] = to_string(parameters.mode);
  planner["m1"] = parameters.m1;
  planner["m2"] = parameters.m2;
  planner["r0"] = parameters.r0;
  planner["delta"] = parameters.delta;
  planner["tolerance"] = parameters.tolerance;
  planner["max_newton"] = parameters.max_newton;
  planner["rotation_deg"] = parameters.rotation_deg;
  planner["variable_radius"] = parameters.variable_radius;
  planner["eta"] = eta_output == EtaOutput::resolved ? parameters.resolved_eta() : parameters.eta;
  planner["max_steps"] = parameters.max_steps;
  planner["rectangle_model"] = to_string(parameters.rectangle_model);
  planner["reversal_angle_deg"] = parameters.reversal_angle_deg;
  planner["workspace_margin"] = parameters.workspace_margin;
  planner["clearance"] = parameters.clearance;
  return planner;
}

// ---- map files ------------------------------------------------------------

const std::vector<std::string> kMapKeys = {"name",   "start",     "goal",   "robot_radius",
                                           "bounds", "obstacles", "planner"};
const std::vector<std::string> kCircleKeys = {"type", "center", "radius", "repulsion"};
const std::vector<std::string> kRectangleKeys = {"type", "center", "size", "angle_deg",
                                                 "repulsion"};

Obstacle read_obstacle(const Json& value, const std::string& field, const Reader& reader) {
  reader.object(value, field);
  const std::string type =
      reader.text(reader.required(value, "type", field, "\"circle\" or \"rectangle\""),
                  join_key(field, "type"));
  Obstacle obstacle;
  if (type == "circle") {
    reader.check_keys(value, field, kCircleKeys, "circle key");
    obstacle.shape = ObstacleShape::circle;
    obstacle.radius =
        reader.number(reader.required(value, "radius", field), join_key(field, "radius"));
  } else if (type == "rectangle") {
    reader.check_keys(value, field, kRectangleKeys, "rectangle key");
    obstacle.shape = ObstacleShape::rectangle;
    obstacle.size = reader.point(reader.required(value, "size", field, "[width, height]"),
                                 join_key(field, "size"));
    if (const Json* angle = reader.optional(value, "angle_deg"))
      obstacle.angle_deg = reader.number(*angle, join_key(field, "angle_deg"));
  } else {
    reader.fail(join_key(field, "type"),
                "unknown obstacle type '" + type + "' (expected \"circle\" or \"rectangle\")");
  }
  obstacle.center =
      reader.point(reader.required(value, "center", field), join_key(field, "center"));
  if (const Json* repulsion = reader.optional(value, "repulsion"))
    obstacle.repulsion = reader.number(*repulsion, join_key(field, "repulsion"));
  return obstacle;
}

void read_planner(const Json& value, PlannerParameters& parameters, const Reader& reader) {
  reader.object(value, "planner");
  reader.check_keys(value, "planner", planner_key_names(), "planner key");
  for (const auto& item : value.items())
    apply_planner_key(parameters, item.key(), item.value(), reader,
                      join_key("planner", item.key()));
}

MapFile read_map_document(const Json& document, const Reader& reader) {
  reader.object(document, "");
  reader.check_keys(document, "", kMapKeys);
  MapFile map;
  Problem& problem = map.problem;
  if (const Json* name = reader.optional(document, "name"))
    problem.name = reader.text(*name, "name");
  problem.start = reader.point(reader.required(document, "start", "", "[x, y]"), "start");
  problem.goal = reader.point(reader.required(document, "goal", "", "[x, y]"), "goal");
  if (const Json* radius = reader.optional(document, "robot_radius"))
    problem.robot_radius = reader.number(*radius, "robot_radius");
  if (const Json* bounds = reader.optional(document, "bounds")) {
    reader.object(*bounds, "bounds");
    reader.check_keys(*bounds, "bounds", {"min", "max"});
    problem.bounds = Bounds{reader.point(reader.required(*bounds, "min", "bounds"), "bounds.min"),
                            reader.point(reader.required(*bounds, "max", "bounds"), "bounds.max")};
  }
  if (const Json* obstacles = reader.optional(document, "obstacles")) {
    reader.array(*obstacles, "obstacles");
    problem.obstacles.reserve(obstacles->size());
    for (std::size_t i = 0; i < obstacles->size(); ++i)
      problem.obstacles.push_back(
          read_obstacle((*obstacles)[i], join_index("obstacles", i), reader));
  }
  if (const Json* planner = reader.optional(document, "planner"))
    read_planner(*planner, map.parameters, reader);
  return map;
}

// InvalidInput's what() is "field: message"; MapError adds the field itself.
std::string message_without_field(const InvalidInput& e) {
  const std::string what = e.what();
  const std::string prefix = e.field() + ": ";
  if (!e.field().empty() && what.rfind(prefix, 0) == 0) return what.substr(prefix.size());
  return what;
}

void validate_map(const MapFile& map, const std::string& source) {
  try {
    validate(map.problem, map.parameters);
  } catch (const InvalidInput& e) {
    throw MapError(source, e.field(), message_without_field(e));
  }
}

// ---- writing --------------------------------------------------------------

// One line, with a space after ',' and ':' (nlohmann's compact form has none).
std::string dump_compact(const Json& value) {
  if (!value.is_structured()) return value.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out = value.is_object() ? "{" : "[";
  bool first = true;
  for (const auto& item : value.items()) {
    if (!first) out += ", ";
    first = false;
    if (value.is_object())
      out += Json(item.key()).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
    out += dump_compact(item.value());
  }
  return out + (value.is_object() ? "}" : "]");
}

// Writes `value` on one line when it fits in kLineWidth from `column`, and
// items of arrays (obstacles, path points) always on one line each; larger
// objects get one key per line.
void write_json(std::string& out, const Json& value, std::size_t indent, std::size_t column,
                bool array_item) {
  const std::string compact = dump_compact(value);
  if (!value.is_structured() || value.empty() || array_item ||
      column + compact.size() <= kLineWidth) {
    out += compact;
    return;
  }
  const std::string inner(indent + 2, ' ');
  out += value.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (const auto& item : value.items()) {
    if (!first) out += ",\n";
    first = false;
    out += inner;
    std::size_t item_column = inner.size();
    if (value.is_object()) {
      const std::string key = Json(item.key()).dump() + ": ";
      out += key;
      item_column += key.size();
    }
    write_json(out, item.value(), indent + 2, item_column + 1, value.is_array());  // + 1: comma
  }
  out += "\n" + std::string(indent, ' ') + (value.is_object() ? "}" : "]");
}

std::string to_text(const Json& document) {
  std::string out;
  write_json(out, document, 0, 0, false);
  out += "\n";
  return out;
}

Json point_json(Vec2d p) {
  return Json::array({p.x, p.y});
}

void write_csv_number(std::ostream& out, double value) {
  out << format_number(value);
}

}  // namespace

MapError::MapError(std::string file, std::string field, const std::string& message, int line,
                   int column)
    : std::runtime_error(compose_what(file, field, message, line, column)),
      file_(std::move(file)),
      field_(std::move(field)),
      line_(line),
      column_(column) {}

MapFile parse_map(const std::string& text, const std::string& source,
                  const std::vector<std::string>& overrides) {
  const Reader reader(source);
  MapFile map = read_map_document(parse_json(text, source), reader);
  for (const std::string& assignment : overrides) set_parameter(map.parameters, assignment);
  validate_map(map, source);
  return map;
}

MapFile parse_map(const std::string& text, const std::string& source) {
  return parse_map(text, source, {});
}

MapFile read_map_file(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_map(read_text_file(path), path, overrides);
}

MapFile read_map_file(const std::string& path) {
  return read_map_file(path, {});
}

void set_parameter(PlannerParameters& parameters, const std::string& assignment) {
  const Reader reader("--set");
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) reader.fail("", "expected key=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  const std::string field = join_key("planner", key);
  const PlannerKey* planner_key = find_planner_key(key);
  if (planner_key == nullptr)
    reader.fail(field, unknown_key_message(key, planner_key_names(), "planner key"));

  Json value;
  switch (planner_key->kind) {
    case KeyKind::choice: value = text; break;
    case KeyKind::boolean:
      if (text == "true" || text == "1") {
        value = true;
      } else if (text == "false" || text == "0") {
        value = false;
      } else {
        reader.fail(field, "expected true, false, 1 or 0, got '" + text + "'");
      }
      break;
    case KeyKind::number:
    case KeyKind::integer: {
      // strtod accepts "nan" and "inf": Reader::number rejects them below.
      char* end = nullptr;
      errno = 0;
      const double number_value = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || std::isspace(text[0]))
        reader.fail(field, std::string("expected ") +
                               (planner_key->kind == KeyKind::integer ? "an integer" : "a number") +
                               ", got '" + text + "'");
      if (errno == ERANGE && std::isinf(number_value))
        reader.fail(field, "number out of range: '" + text + "'");
      value = number_value;
      break;
    }
  }
  apply_planner_key(parameters, key, value, reader, field);
}

std::string map_to_json(const Problem& problem, const PlannerParameters* parameters) {
  Json map = Json::object();
  if (!problem.name.empty()) map["name"] = problem.name;
  map["start"] = point_json(problem.start);
  map["goal"] = point_json(problem.goal);
  map["robot_radius"] = problem.robot_radius;
  if (problem.bounds)
    map["bounds"] = {{"min", point_json(problem.bounds->min)},
                     {"max", point_json(problem.bounds->max)}};
  Json obstacles = Json::array();
  for (const Obstacle& obstacle : problem.obstacles) {
    Json item = Json::object();
    item["type"] = to_string(obstacle.shape);
    item["center"] = point_json(obstacle.center);
    if (obstacle.shape == ObstacleShape::circle) {
      item["radius"] = obstacle.radius;
    } else {
      item["size"] = point_json(obstacle.size);
      item["angle_deg"] = obstacle.angle_deg;
    }
    if (obstacle.repulsion) item["repulsion"] = *obstacle.repulsion;
    obstacles.push_back(std::move(item));
  }
  map["obstacles"] = std::move(obstacles);
  if (parameters != nullptr) map["planner"] = planner_to_json(*parameters, EtaOutput::as_set);
  return to_text(map);
}

std::string result_to_json(const PlanResult& result) {
  Json document = Json::object();
  document["status"] = result.success ? "success" : "failed";
  document["reason"] = to_string(result.reason);
  document["detail"] = result.detail;
  Json path = Json::array();
  for (const Vec2d& p : result.path) path.push_back(point_json(p));
  document["path"] = std::move(path);
  document["lambda"] = result.lambda;
  document["length"] = result.length;
  // Non-finite numbers (min_clearance is +infinity without obstacles) become null.
  document["min_clearance"] = result.min_clearance;
  document["stats"] = {
      {"steps", result.stats.steps},         {"newton_iterations", result.stats.newton_iterations},
      {"reversals", result.stats.reversals}, {"rotations", result.stats.rotations},
      {"time_ms", result.stats.time_ms},     {"legs", result.legs}};
  Json attempts = Json::array();
  for (const PlanAttempt& attempt : result.attempts)
    attempts.push_back({{"what", attempt.what},
                        {"reason", to_string(attempt.reason)},
                        {"steps", attempt.steps},
                        {"time_ms", attempt.time_ms}});
  document["attempts"] = std::move(attempts);
  Json parameters = planner_to_json(result.parameters, EtaOutput::resolved);
  // Auto mode chooses the repulsions per leg, so the map's values were not used.
  if (result.parameters.mode == PlannerMode::paper) {
    Json repulsions = Json::array();
    for (const ModelObstacle& model : result.model) repulsions.push_back(model.repulsion);
    parameters["repulsions"] = std::move(repulsions);
  } else {
    parameters["repulsions"] = nullptr;
  }
  parameters["normalisation"] = {{"offset", point_json(result.normalisation.offset)},
                                 {"scale", result.normalisation.scale}};
  document["parameters"] = std::move(parameters);
  return to_text(document);
}

std::vector<Vec2d> read_result_path(const std::string& path) {
  return read_result_file(path).path;
}

PlanResult read_result_file(const std::string& path, const PlannerParameters& parameters) {
  const Reader reader(path);
  const Json document = parse_json(read_text_file(path), path);
  reader.object(document, "");
  PlanResult result;
  result.parameters = parameters;
  const Json& points = reader.array(reader.required(document, "path", "", "[[x, y], ...]"), "path");
  result.path.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    result.path.push_back(reader.point(points[i], join_index("path", i)));
  result.length = path_length(result.path);

  // The rest is optional and may come from another planner: use what is well-formed.
  if (const Json* status = reader.optional(document, "status"); status && status->is_string())
    result.success = status->get<std::string>() == "success";
  result.reason = result.success ? PlanReason::goal_reached : PlanReason::corrector_failed;
  if (const Json* reason = reader.optional(document, "reason"); reason && reason->is_string()) {
    // PlanReason has no "count": walk the enumerators until to_string stops knowing them.
    constexpr int kMaxReasons = 256;
    for (int i = 0; i < kMaxReasons; ++i) {
      const auto candidate = static_cast<PlanReason>(i);
      const std::string name = to_string(candidate);
      if (name == "unknown") break;
      if (reason->get<std::string>() == name) result.reason = candidate;
    }
  }
  if (const Json* detail = reader.optional(document, "detail"); detail && detail->is_string())
    result.detail = detail->get<std::string>();
  if (const Json* lambda = reader.optional(document, "lambda"); lambda && lambda->is_array()) {
    for (const Json& value : *lambda)
      result.lambda.push_back(value.is_number() ? value.get<double>()
                                                : std::numeric_limits<double>::quiet_NaN());
  }
  const auto number_or = [&](const Json& object_value, const char* key, double fallback) {
    const Json* value = reader.optional(object_value, key);
    return value && value->is_number() ? value->get<double>() : fallback;
  };
  result.min_clearance = number_or(document, "min_clearance", result.min_clearance);
  if (const Json* stats = reader.optional(document, "stats"); stats && stats->is_object()) {
    result.stats.steps = static_cast<long>(number_or(*stats, "steps", 0));
    result.stats.newton_iterations = static_cast<long>(number_or(*stats, "newton_iterations", 0));
    result.stats.reversals = static_cast<long>(number_or(*stats, "reversals", 0));
    result.stats.rotations = static_cast<long>(number_or(*stats, "rotations", 0));
    result.stats.time_ms = number_or(*stats, "time_ms", 0);
    result.legs = static_cast<long>(number_or(*stats, "legs", 1));
  }
  if (const Json* used = reader.optional(document, "parameters"); used && used->is_object()) {
    for (const auto& item : used->items()) {
      if (find_planner_key(item.key()) != nullptr)
        apply_planner_key(result.parameters, item.key(), item.value(), reader,
                          join_key("parameters", item.key()));
    }
  }
  return result;
}

void write_path_csv(std::ostream& out, const PlanResult& result) {
  out << "x,y,lambda\n";
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    write_csv_number(out, result.path[i].x);
    out << ',';
    write_csv_number(out, result.path[i].y);
    out << ',';
    if (i < result.lambda.size()) write_csv_number(out, result.lambda[i]);
    out << '\n';
  }
}

void write_trace_header(std::ostream& out) {
  out << "step,cx,cy,clambda,r,px,py,plambda,x,y,lambda,newton_iterations,reversal,rotations,mu\n";
}

void write_trace_row(std::ostream& out, const StepRecord<double>& record) {
  out << record.step;
  for (const double value : {record.centre.x, record.centre.y, record.centre.lambda, record.radius,
                             record.predictor.x, record.predictor.y, record.predictor.lambda,
                             record.point.x, record.point.y, record.point.lambda}) {
    out << ',';
    write_csv_number(out, value);
  }
  out << ',' << record.newton_iterations << ',' << (record.reversal ? 1 : 0) << ','
      << record.rotations << ',';
  write_csv_number(out, record.mu);
  out << '\n';
}

}  // namespace homotopath::io
