// Map, result and CSV files: parsing, messages for bad input, round trips.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bad_map_cases.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/parameter_table.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"

namespace {

using homotopath::Obstacle;
using homotopath::PlannerParameters;
using homotopath::Problem;
using homotopath::io::MapError;
using homotopath::io::parse_map;

using homotopath::test::kDataDir;

using homotopath::test::BadMapCase;
using homotopath::test::read_bad_map_cases;

std::string case_name(const testing::TestParamInfo<BadMapCase>& info) {
  return info.param.name;
}

const char* kMinimalMap = R"({"start": [0, 0], "goal": [1, 1]})";

// Parses `text` expecting a MapError; returns it.
MapError parse_error_of(const std::string& text, const std::string& source = "test.json") {
  try {
    parse_map(text, source);
  } catch (const MapError& e) {
    return e;
  }
  ADD_FAILURE() << "no MapError for: " << text;
  return MapError("", "", "");
}

MapError set_error_of(const std::string& assignment) {
  PlannerParameters parameters;
  try {
    homotopath::io::set_parameter(parameters, assignment);
  } catch (const MapError& e) {
    return e;
  }
  ADD_FAILURE() << "no MapError for --set " << assignment;
  return MapError("", "", "");
}

// A temporary file, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("homotopath-io-") + std::to_string(::getpid()) + "-" +
                       info->test_suite_name() + "-" + info->name() + "-" +
                       std::to_string(counter_++) + ".json";
    for (char& ch : name)
      if (ch == '/') ch = '_';
    path_ = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path_) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

Problem mixed_problem() {
  Problem p;
  p.name = "round \"trip\" \xc3\xa9";
  p.start = {0.1 + 0.2, 1.0 / 3.0};
  p.goal = {9.87654321e-3 + 5, 7.0 / 3.0};
  p.robot_radius = 0.0123456789012345;
  p.bounds = homotopath::Bounds{{-1e-3, -0.5}, {6.1, 3.3}};
  p.obstacles.push_back(Obstacle::circle({2.5, 1.1}, 0.3));
  p.obstacles.push_back(Obstacle::circle({4.0, 0.2}, 0.1, -2.5e-4));
  p.obstacles.push_back(Obstacle::rectangle({1.2, 2.4}, {0.7, 0.2}, 33.3));
  p.obstacles.push_back(Obstacle::rectangle({5.0, 2.9}, {0.4, 0.1}, -12, 0.75));
  return p;
}

PlannerParameters unusual_parameters() {
  PlannerParameters k;
  k.mode = homotopath::PlannerMode::paper;
  k.m1 = 4.25;
  k.m2 = 1.0 / 7.0;
  k.r0 = 0.007;
  k.delta = 1.5;
  k.tolerance = 1e-9;
  k.max_newton = 17;
  k.rotation_deg = 30;
  k.variable_radius = false;
  k.eta = 3;
  k.max_steps = 1234567;
  k.rectangle_model = homotopath::RectangleModel::inscribed;
  k.reversal_angle_deg = 45.5;
  k.workspace_margin = 0.25;
  k.clearance = 0.0375;
  k.large_map_route_weight = 1.25;
  return k;
}

void expect_same_parameters(const PlannerParameters& a, const PlannerParameters& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.m1, b.m1);
  EXPECT_EQ(a.m2, b.m2);
  EXPECT_EQ(a.r0, b.r0);
  EXPECT_EQ(a.delta, b.delta);
  EXPECT_EQ(a.tolerance, b.tolerance);
  EXPECT_EQ(a.max_newton, b.max_newton);
  EXPECT_EQ(a.rotation_deg, b.rotation_deg);
  EXPECT_EQ(a.variable_radius, b.variable_radius);
  EXPECT_EQ(a.eta, b.eta);
  EXPECT_EQ(a.max_steps, b.max_steps);
  EXPECT_EQ(a.rectangle_model, b.rectangle_model);
  EXPECT_EQ(a.reversal_angle_deg, b.reversal_angle_deg);
  EXPECT_EQ(a.workspace_margin, b.workspace_margin);
  EXPECT_EQ(a.clearance, b.clearance);
  EXPECT_EQ(a.large_map_route_weight, b.large_map_route_weight);
}

// ---- good maps ------------------------------------------------------------

TEST(MapIo, RoundTripKeepsEveryValueExactly) {
  const Problem original = mixed_problem();
  const PlannerParameters parameters = unusual_parameters();
  const homotopath::io::MapFile map =
      parse_map(homotopath::io::map_to_json(original, &parameters), "round-trip");
  const Problem& p = map.problem;
  EXPECT_EQ(p.name, original.name);
  EXPECT_EQ(p.start.x, original.start.x);
  EXPECT_EQ(p.start.y, original.start.y);
  EXPECT_EQ(p.goal.x, original.goal.x);
  EXPECT_EQ(p.goal.y, original.goal.y);
  EXPECT_EQ(p.robot_radius, original.robot_radius);
  ASSERT_TRUE(p.bounds.has_value());
  EXPECT_EQ(p.bounds->min.x, original.bounds->min.x);
  EXPECT_EQ(p.bounds->max.y, original.bounds->max.y);
  ASSERT_EQ(p.obstacles.size(), original.obstacles.size());
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    SCOPED_TRACE(i);
    const Obstacle& a = p.obstacles[i];
    const Obstacle& b = original.obstacles[i];
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_EQ(a.center.x, b.center.x);
    EXPECT_EQ(a.center.y, b.center.y);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.size.x, b.size.x);
    EXPECT_EQ(a.size.y, b.size.y);
    EXPECT_EQ(a.angle_deg, b.angle_deg);
    EXPECT_EQ(a.repulsion, b.repulsion);
  }
  expect_same_parameters(map.parameters, parameters);
}

TEST(MapIo, WrittenMapIsIdenticalAfterASecondRoundTrip) {
  const std::string once = homotopath::io::map_to_json(mixed_problem());
  const std::string twice = homotopath::io::map_to_json(parse_map(once).problem);
  EXPECT_EQ(once, twice);
}

TEST(MapIo, OptionalValuesTakeTheirDefaults) {
  const homotopath::io::MapFile map = parse_map(
      R"({"start": [0, 0], "goal": [1, 1],
          "obstacles": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.1},
                        {"type": "rectangle", "center": [0.2, 0.7], "size": [0.1, 0.2]}]})");
  EXPECT_TRUE(map.problem.name.empty());
  EXPECT_EQ(map.problem.robot_radius, 0);
  EXPECT_FALSE(map.problem.bounds.has_value());
  ASSERT_EQ(map.problem.obstacles.size(), 2u);
  EXPECT_FALSE(map.problem.obstacles[0].repulsion.has_value());
  EXPECT_FALSE(map.problem.obstacles[1].repulsion.has_value());
  EXPECT_EQ(map.problem.obstacles[1].angle_deg, 0);
  expect_same_parameters(map.parameters, PlannerParameters{});
}

TEST(MapIo, ReadsTheReadmeExampleMap) {
  const homotopath::io::MapFile map = parse_map(R"({
    "name": "paper-three-circles",
    "start": [0, 0], "goal": [1, 1],
    "robot_radius": 0.0,
    "bounds": {"min": [0, 0], "max": [1, 1]},
    "obstacles": [
      {"type": "circle", "center": [0.2, 0.2], "radius": 0.1, "repulsion": 0.001},
      {"type": "rectangle", "center": [0.5, 0.5], "size": [0.3, 0.1], "angle_deg": 30, "repulsion": 1}
    ],
    "planner": {"mode": "paper", "m1": 4, "m2": 1, "r0": 0.01, "delta": 2,
                "tolerance": 1e-6, "max_newton": 40, "rotation_deg": 45,
                "variable_radius": true, "eta": 2, "max_steps": 100000,
                "rectangle_model": "paper", "reversal_angle_deg": 50, "workspace_margin": 0.1}
  })");
  EXPECT_EQ(map.problem.name, "paper-three-circles");
  EXPECT_EQ(map.problem.obstacles[0].repulsion, 0.001);
  EXPECT_EQ(map.problem.obstacles[1].shape, homotopath::ObstacleShape::rectangle);
  EXPECT_EQ(map.problem.obstacles[1].angle_deg, 30);
  EXPECT_EQ(map.parameters.mode, homotopath::PlannerMode::paper);
  EXPECT_EQ(map.parameters.m1, 4);
  EXPECT_EQ(map.parameters.m2, 1);
  EXPECT_EQ(map.parameters.max_steps, 100000);
  EXPECT_EQ(map.parameters.rectangle_model, homotopath::RectangleModel::inscribed);
  EXPECT_EQ(map.parameters.reversal_angle_deg, 50);
  EXPECT_EQ(map.parameters.workspace_margin, 0.1);
}

TEST(MapIo, IntegersWrittenAsWholeFloatsAreAccepted) {
  const homotopath::io::MapFile map = parse_map(
      R"({"start": [0, 0], "goal": [1, 1], "planner": {"max_steps": 1e5, "max_newton": 40.0}})");
  EXPECT_EQ(map.parameters.max_steps, 100000);
  EXPECT_EQ(map.parameters.max_newton, 40);
}

TEST(MapIo, ReadsTheShippedTestMap) {
  const homotopath::io::MapFile map = homotopath::io::read_map_file(kDataDir + "/small_map.json");
  EXPECT_EQ(map.problem.name, "test-small");
  EXPECT_EQ(map.problem.obstacles.size(), 2u);
}

// ---- bad maps: one test per file of tests/data/bad ---------------------------

class BadMapFile : public testing::TestWithParam<BadMapCase> {};

TEST_P(BadMapFile, IsRejectedNamingFileAndField) {
  const BadMapCase& c = GetParam();
  const std::string path = kDataDir + "/bad/" + c.name + ".json";
  try {
    homotopath::io::read_map_file(path);
    FAIL() << path << " was accepted";
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(MapIo, BadMapFile, testing::ValuesIn(read_bad_map_cases()), case_name);

TEST(MapIo, BadMapCaseListIsComplete) {
  // Every file in tests/data/bad is a case, and there are cases at all.
  const std::vector<BadMapCase> cases = read_bad_map_cases();
  EXPECT_GE(cases.size(), 40u);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDataDir + "/bad"))
    files += entry.path().extension() == ".json" ? 1 : 0;
  EXPECT_EQ(files, cases.size());
}

TEST(MapIo, MissingFileIsNamed) {
  const std::string path = kDataDir + "/does-not-exist.json";
  try {
    homotopath::io::read_map_file(path);
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(MapIo, DirectoryIsNotAMap) {
  try {
    homotopath::io::read_map_file(kDataDir);
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), kDataDir);
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

TEST(MapIo, SyntaxErrorHasLineAndColumn) {
  const MapError e = parse_error_of("{\n  \"start\": [0, 0],\n  \"goal\" [1, 1]\n}\n", "a.json");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 10);  // the '[' where ':' belongs
  EXPECT_EQ(std::string(e.what()).rfind("a.json:3:10: goal: ", 0), 0u) << e.what();
}

TEST(MapIo, SyntaxErrorLineAndColumnFromTheShippedBadFile) {
  try {
    homotopath::io::read_map_file(kDataDir + "/bad/malformed_json.json");
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 10);
  }
}

TEST(MapIo, NumberOverflowPointsAtTheNumber) {
  const MapError e = parse_error_of("{\"start\": [0, 0],\n \"goal\": [1e999, 1]}");
  EXPECT_EQ(e.field(), "goal[0]");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 11);
}

TEST(MapIo, TrailingGarbageIsASyntaxError) {
  const MapError e = parse_error_of(std::string(kMinimalMap) + "\n x");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 2);
}

TEST(MapIo, InvalidUtf8IsASyntaxError) {
  const MapError e = parse_error_of("{\"name\": \"\xff\", \"start\": [0, 0], \"goal\": [1, 1]}");
  EXPECT_EQ(e.line(), 1);
  EXPECT_GT(e.column(), 0);
}

TEST(MapIo, DeepNestingIsRejectedQuickly) {
  const std::size_t depth = 1000000;
  const MapError e = parse_error_of("{\"start\": " + std::string(depth, '[') +
                                    std::string(depth, ']') + ", \"goal\": [1, 1]}");
  EXPECT_NE(std::string(e.what()).find("nested deeper"), std::string::npos) << e.what();
}

TEST(MapIo, UnknownKeySuggestsTheNearestKnownOne) {
  const MapError e =
      parse_error_of(R"({"start": [0, 0], "goal": [1, 1], "planner": {"rotaton_deg": 30}})");
  EXPECT_EQ(e.field(), "planner.rotaton_deg");
  EXPECT_NE(std::string(e.what()).find("did you mean 'rotation_deg'"), std::string::npos)
      << e.what();
}

TEST(MapIo, UnknownKeyFarFromAnyListsTheKnownOnes) {
  const MapError e = parse_error_of(R"({"start": [0, 0], "goal": [1, 1], "zzzzzzzz": 1})");
  EXPECT_NE(std::string(e.what()).find("robot_radius"), std::string::npos) << e.what();
}

TEST(MapIo, IntegerOutOfRangeIsRejected) {
  const MapError e =
      parse_error_of(R"({"start": [0, 0], "goal": [1, 1], "planner": {"max_newton": 1e12}})");
  EXPECT_EQ(e.field(), "planner.max_newton");
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
}

TEST(MapIo, ValidationErrorsAreMapErrorsWithTheFileName) {
  const MapError e = parse_error_of(
      R"({"start": [0, 0], "goal": [1, 1], "planner": {"delta": 0.5}})", "maps/x.json");
  EXPECT_EQ(e.file(), "maps/x.json");
  EXPECT_EQ(e.field(), "planner.delta");
  EXPECT_EQ(std::string(e.what()).rfind("maps/x.json: planner.delta: must be >= 1", 0), 0u)
      << e.what();
}

TEST(MapIo, OverridesApplyBeforeValidation) {
  const std::string text = R"({"start": [0, 0], "goal": [1, 1], "planner": {"m1": 2, "m2": 2}})";
  EXPECT_THROW(parse_map(text), MapError);
  const homotopath::io::MapFile map = parse_map(text, "x.json", {"m2=3"});
  EXPECT_EQ(map.parameters.m2, 3);
}

TEST(MapIo, MapErrorMessageHasTheKnownParts) {
  EXPECT_STREQ(MapError("f.json", "obstacles[3].radius", "must be > 0").what(),
               "f.json: obstacles[3].radius: must be > 0");
  EXPECT_STREQ(MapError("f.json", "", "bad", 4, 7).what(), "f.json:4:7: bad");
  EXPECT_STREQ(MapError("", "planner.m1", "bad").what(), "planner.m1: bad");
}

// ---- --set ------------------------------------------------------------------

TEST(SetParameter, SetsEveryKindOfKey) {
  PlannerParameters k;
  homotopath::io::set_parameter(k, "m1=2.5");
  homotopath::io::set_parameter(k, "r0=5e-3");
  homotopath::io::set_parameter(k, "max_newton=12");
  homotopath::io::set_parameter(k, "max_steps=1e4");
  homotopath::io::set_parameter(k, "eta=3");
  homotopath::io::set_parameter(k, "rectangle_model=paper");
  homotopath::io::set_parameter(k, "mode=paper");
  EXPECT_EQ(k.mode, homotopath::PlannerMode::paper);
  homotopath::io::set_parameter(k, "mode=auto");
  EXPECT_EQ(k.mode, homotopath::PlannerMode::automatic);
  homotopath::io::set_parameter(k, "clearance=0.02");
  EXPECT_EQ(k.clearance, 0.02);
  homotopath::io::set_parameter(k, "workspace_margin=0");
  EXPECT_EQ(k.m1, 2.5);
  EXPECT_EQ(k.r0, 5e-3);
  EXPECT_EQ(k.max_newton, 12);
  EXPECT_EQ(k.max_steps, 10000);
  EXPECT_EQ(k.eta, 3);
  EXPECT_EQ(k.rectangle_model, homotopath::RectangleModel::inscribed);
  EXPECT_EQ(k.workspace_margin, 0);
}

TEST(SetParameter, BooleansAcceptTrueFalseOneZero) {
  PlannerParameters k;
  homotopath::io::set_parameter(k, "variable_radius=false");
  EXPECT_FALSE(k.variable_radius);
  homotopath::io::set_parameter(k, "variable_radius=1");
  EXPECT_TRUE(k.variable_radius);
  homotopath::io::set_parameter(k, "variable_radius=0");
  EXPECT_FALSE(k.variable_radius);
  homotopath::io::set_parameter(k, "variable_radius=true");
  EXPECT_TRUE(k.variable_radius);
  EXPECT_EQ(set_error_of("variable_radius=yes").field(), "planner.variable_radius");
}

TEST(SetParameter, UnknownKeyIsNamed) {
  const MapError e = set_error_of("m3=1");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "planner.m3");
  EXPECT_NE(std::string(e.what()).find("unknown planner key 'm3'"), std::string::npos);
}

TEST(SetParameter, BadValuesAreRejected) {
  EXPECT_EQ(set_error_of("m1=abc").field(), "planner.m1");
  EXPECT_EQ(set_error_of("m1=").field(), "planner.m1");
  EXPECT_EQ(set_error_of("m1=1x").field(), "planner.m1");
  EXPECT_EQ(set_error_of("m1= 1").field(), "planner.m1");
  EXPECT_EQ(set_error_of("r0=nan").field(), "planner.r0");
  EXPECT_EQ(set_error_of("r0=inf").field(), "planner.r0");
  EXPECT_EQ(set_error_of("r0=1e999").field(), "planner.r0");
  EXPECT_EQ(set_error_of("max_newton=2.5").field(), "planner.max_newton");
  EXPECT_EQ(set_error_of("max_newton=99999999999").field(), "planner.max_newton");
  EXPECT_EQ(set_error_of("rectangle_model=tight").field(), "planner.rectangle_model");
  EXPECT_EQ(set_error_of("mode=fast").field(), "planner.mode");
}

TEST(SetParameter, MissingEqualsSignIsRejected) {
  const MapError e = set_error_of("m1");
  EXPECT_NE(std::string(e.what()).find("key=value"), std::string::npos) << e.what();
}

// ---- result files -------------------------------------------------------------

homotopath::PlanResult sample_result() {
  homotopath::PlanResult r;
  r.reason = homotopath::PlanReason::goal_reached;
  r.detail = "reached";
  r.path = {{0, 0}, {0.5, 0.25}, {1, 1}};
  r.lambda = {0, 0.5, 1};
  r.length = homotopath::path_length(r.path);
  r.min_clearance = 0.125;
  r.stats.steps = 7;
  r.stats.newton_iterations = 21;
  r.stats.reversals = 1;
  r.stats.rotations = 2;
  r.stats.time_ms = 0.5;
  r.parameters = unusual_parameters();
  r.normalisation.offset = {1, 2};
  r.normalisation.scale = 0.5;
  homotopath::ModelObstacle model;
  model.repulsion = -3e-4;
  r.model = {model, model};
  r.model[1].repulsion = 1;
  r.legs = 2;
  r.attempts = {{"leg 1", homotopath::PlanReason::goal_reached, 5, 0.25},
                {"leg 2", homotopath::PlanReason::goal_reached, 2, 0.5}};
  return r;
}

TEST(ResultIo, ResultJsonHasEveryDocumentedField) {
  const auto document = nlohmann::json::parse(homotopath::io::result_to_json(sample_result()));
  EXPECT_EQ(document["status"], "success");
  EXPECT_EQ(document["reason"], "goal_reached");
  EXPECT_EQ(document["detail"], "reached");
  EXPECT_EQ(document["path"].size(), 3u);
  EXPECT_EQ(document["path"][1][0], 0.5);
  EXPECT_EQ(document["lambda"][2], 1.0);
  EXPECT_EQ(document["min_clearance"], 0.125);
  EXPECT_EQ(document["stats"]["steps"], 7);
  EXPECT_EQ(document["stats"]["newton_iterations"], 21);
  EXPECT_EQ(document["stats"]["reversals"], 1);
  EXPECT_EQ(document["stats"]["rotations"], 2);
  EXPECT_EQ(document["stats"]["time_ms"], 0.5);
  EXPECT_EQ(document["stats"]["legs"], 2);
  ASSERT_EQ(document["attempts"].size(), 2u);
  EXPECT_EQ(document["attempts"][1]["what"], "leg 2");
  EXPECT_EQ(document["attempts"][1]["reason"], "goal_reached");
  EXPECT_EQ(document["attempts"][1]["steps"], 2);
  const auto& parameters = document["parameters"];
  for (const char* key : {"mode", "m1", "m2", "r0", "delta", "tolerance", "max_newton",
                          "rotation_deg", "variable_radius", "eta", "max_steps", "rectangle_model",
                          "reversal_angle_deg", "workspace_margin"})
    EXPECT_TRUE(parameters.contains(key)) << key;
  EXPECT_EQ(parameters["rectangle_model"], "paper");
  EXPECT_EQ(parameters["max_steps"], 1234567);
  EXPECT_EQ(parameters["repulsions"], nlohmann::json::array({-3e-4, 1.0}));
  EXPECT_EQ(parameters["normalisation"]["offset"], nlohmann::json::array({1.0, 2.0}));
  EXPECT_EQ(parameters["normalisation"]["scale"], 0.5);
}

TEST(ResultIo, ResultSaysWhichEtaWasUsed) {
  homotopath::PlanResult r = sample_result();
  r.parameters.eta = 0;  // the mode's default
  r.parameters.mode = homotopath::PlannerMode::paper;
  EXPECT_EQ(nlohmann::json::parse(homotopath::io::result_to_json(r))["parameters"]["eta"],
            r.parameters.resolved_eta());
  r.parameters.mode = homotopath::PlannerMode::automatic;
  EXPECT_EQ(nlohmann::json::parse(homotopath::io::result_to_json(r))["parameters"]["eta"],
            r.parameters.resolved_eta());
}

TEST(MapIo, MapKeepsEtaZeroForTheModeDefault) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  PlannerParameters k;
  k.eta = 0;
  EXPECT_EQ(parse_map(homotopath::io::map_to_json(p, &k)).parameters.eta, 0);
}

TEST(ResultIo, FailedResultSaysFailed) {
  homotopath::PlanResult r;
  r.reason = homotopath::PlanReason::max_steps;
  const auto document = nlohmann::json::parse(homotopath::io::result_to_json(r));
  EXPECT_EQ(document["status"], "failed");
  EXPECT_EQ(document["reason"], "max_steps");
  EXPECT_TRUE(document["path"].empty());
}

TEST(ResultIo, InfiniteClearanceIsWrittenAsNull) {
  homotopath::PlanResult r = sample_result();
  r.min_clearance = std::numeric_limits<double>::infinity();
  const auto document = nlohmann::json::parse(homotopath::io::result_to_json(r));
  EXPECT_TRUE(document["min_clearance"].is_null());
}

TEST(ResultIo, ResultFileReadsBack) {
  const TempFile file(homotopath::io::result_to_json(sample_result()));
  const std::vector<homotopath::Vec2d> path = homotopath::io::read_result_path(file.path());
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1].x, 0.5);
  EXPECT_EQ(path[1].y, 0.25);
  const homotopath::PlanResult r = homotopath::io::read_result_file(file.path());
  EXPECT_TRUE(r.success());
  EXPECT_EQ(r.reason, homotopath::PlanReason::goal_reached);
  EXPECT_EQ(r.stats.steps, 7);
  EXPECT_EQ(r.lambda.size(), 3u);
  expect_same_parameters(r.parameters, unusual_parameters());
}

TEST(ResultIo, EveryReasonReadsBack) {
  for (int i = 0;
       std::string(homotopath::to_string(static_cast<homotopath::PlanReason>(i))) != "unknown";
       ++i) {
    homotopath::PlanResult r = sample_result();
    r.reason = static_cast<homotopath::PlanReason>(i);
    const TempFile file(homotopath::io::result_to_json(r));
    EXPECT_EQ(homotopath::io::read_result_file(file.path()).reason, r.reason) << i;
  }
}

TEST(ResultIo, ForeignResultFileNeedsOnlyAPath) {
  const TempFile file(R"({"planner": "rrt", "path": [[0, 0], [1, 1]], "cost": 1.4})");
  const homotopath::PlanResult r = homotopath::io::read_result_file(file.path());
  EXPECT_EQ(r.path.size(), 2u);
  EXPECT_FALSE(r.success());
  EXPECT_DOUBLE_EQ(r.length, std::sqrt(2.0));
}

TEST(ResultIo, ResultWithoutPathIsRejected) {
  const TempFile file(R"({"status": "success"})");
  try {
    homotopath::io::read_result_path(file.path());
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), file.path());
    EXPECT_EQ(e.field(), "path");
  }
}

TEST(ResultIo, BadPathPointIsNamed) {
  const TempFile file(R"({"path": [[0, 0], [1, "x"], [1, 1]]})");
  try {
    homotopath::io::read_result_path(file.path());
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.field(), "path[1][1]");
  }
}

TEST(ResultIo, ResultSyntaxErrorHasLineAndColumn) {
  const TempFile file("{\"path\": [[0, 0],\n [1, 1]]]\n");
  try {
    homotopath::io::read_result_path(file.path());
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 9);
  }
}

// ---- CSV ----------------------------------------------------------------------

TEST(CsvIo, PathCsvHasHeaderAndFullPrecision) {
  homotopath::PlanResult r = sample_result();
  r.path[1].x = 1.0 / 3.0;
  std::ostringstream out;
  homotopath::io::write_path_csv(out, r);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,lambda");
  std::getline(in, line);
  EXPECT_EQ(line, "0,0,0");
  std::getline(in, line);
  EXPECT_EQ(std::stod(line.substr(0, line.find(','))), 1.0 / 3.0);
  int rows = 2;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 3);
}

TEST(CsvIo, TraceHeaderAndRow) {
  std::ostringstream out;
  homotopath::io::write_trace_header(out);
  EXPECT_EQ(out.str(),
            "step,cx,cy,clambda,r,px,py,plambda,x,y,lambda,newton_iterations,reversal,rotations,"
            "mu\n");
  homotopath::StepRecord<double> record;
  record.step = 2;
  record.centre = {0.00693, 0.00915, 0.00737};
  record.radius = 0.013644;
  record.predictor = {0.013803, 0.018373, 0.014717};
  record.point = {1.0 / 3.0, 2, 3};
  record.newton_iterations = 4;
  record.reversal = true;
  record.rotations = 1;
  record.mu = -0.5;
  std::ostringstream row;
  homotopath::io::write_trace_row(row, record);
  std::vector<std::string> fields;
  std::istringstream in(row.str());
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  ASSERT_EQ(fields.size(), 15u);
  EXPECT_EQ(fields[0], "2");
  EXPECT_EQ(std::stod(fields[1]), 0.00693);
  EXPECT_EQ(std::stod(fields[4]), 0.013644);
  EXPECT_EQ(std::stod(fields[8]), 1.0 / 3.0);
  EXPECT_EQ(fields[11], "4");
  EXPECT_EQ(fields[12], "1");
  EXPECT_EQ(fields[13], "1");
  EXPECT_EQ(fields[14], "-0.5\n");
}

std::vector<std::pair<double, double>> as_pairs(const std::vector<homotopath::Vec2d>& path) {
  std::vector<std::pair<double, double>> pairs;
  for (const homotopath::Vec2d& p : path) pairs.emplace_back(p.x, p.y);
  return pairs;
}

// ---- read_map: the problem and the parameters, as the CLI plans them --------------------

const std::string kShippedMaps = std::string(HOMOTOPATH_SOURCE_DIR) + "/maps";

TEST(MapIo, ReadMapReturnsTheProblemAndTheMapsPlannerParameters) {
  const homotopath::io::MapFile map =
      homotopath::io::read_map(kShippedMaps + "/paper-three-circles.json");
  EXPECT_EQ(map.problem.obstacles.size(), 3u);
  EXPECT_EQ(map.parameters.mode, homotopath::PlannerMode::paper);
  EXPECT_EQ(map.parameters.m1, 4);
  EXPECT_EQ(map.parameters.m2, 1);
  // read_map_file is the same function.
  expect_same_parameters(
      homotopath::io::read_map_file(kShippedMaps + "/paper-three-circles.json").parameters,
      map.parameters);
}

// The README's C++ example, as printed there ("C++ API").
TEST(MapIo, ReadmeExampleReadsTheMapAndPlansWithItsParameters) {
  const homotopath::io::MapFile map =
      homotopath::io::read_map(kShippedMaps + "/paper-three-circles.json");
  const homotopath::PlanResult r = homotopath::plan(map.problem, map.parameters);
  EXPECT_TRUE(r.success()) << r.detail;
  EXPECT_EQ(r.parameters.mode, homotopath::PlannerMode::paper);
  // Paper mode uses the map's repulsions.
  ASSERT_EQ(r.model.size(), 3u);
  EXPECT_EQ(r.model[0].repulsion, 1e-3);
  EXPECT_EQ(r.model[1].repulsion, -1e-3);
}

// The README's second example: a problem built in code, planned by the paper's method.
TEST(MapIo, ReadmeInCodeExampleUsesItsRepulsionsInPaperMode) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = homotopath::Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::circle({0.2, 0.2}, 0.1, +1e-3), Obstacle::circle({0.5, 0.5}, 0.1, -1e-3),
                 Obstacle::rectangle({0.75, 0.3}, {0.2, 0.1}, 30)};
  PlannerParameters k = PlannerParameters::paper_mode();
  k.m1 = 4;
  k.m2 = 1;
  const homotopath::PlanResult r = homotopath::plan(p, k);
  EXPECT_TRUE(r.success()) << r.detail;
  ASSERT_EQ(r.model.size(), 3u);
  EXPECT_EQ(r.model[0].repulsion, 1e-3);
  EXPECT_EQ(r.model[1].repulsion, -1e-3);
  EXPECT_EQ(r.model[2].repulsion, 1);
}

TEST(MapIo, ReadMapAppliesOverridesBeforeValidation) {
  const TempFile file(R"({"start": [0, 0], "goal": [1, 1], "robot_radius": 0.1,
    "obstacles": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.1}],
    "planner": {"m1": 2}})");
  homotopath::io::MapOverrides overrides;
  overrides.start = homotopath::Vec2d{0.1, 0};
  overrides.goal = homotopath::Vec2d{1, 0.9};
  overrides.robot_radius = 0.05;
  overrides.planner = {"m2=2.5", "mode=paper"};
  const homotopath::io::MapFile map = homotopath::io::read_map(file.path(), overrides);
  EXPECT_EQ(as_pairs({map.problem.start, map.problem.goal}),
            (std::vector<std::pair<double, double>>{{0.1, 0}, {1, 0.9}}));
  EXPECT_EQ(map.problem.robot_radius, 0.05);
  EXPECT_EQ(map.parameters.m1, 2);
  EXPECT_EQ(map.parameters.m2, 2.5);
  EXPECT_EQ(map.parameters.mode, homotopath::PlannerMode::paper);

  // A value the command line gave is named by its option.
  homotopath::io::MapOverrides inside;
  inside.goal = homotopath::Vec2d{0.5, 0.45};
  try {
    homotopath::io::read_map(file.path(), inside);
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.field(), "--goal") << e.what();
  }
  homotopath::io::MapOverrides negative;
  negative.robot_radius = -1;
  try {
    homotopath::io::read_map(file.path(), negative);
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.field(), "--robot-radius") << e.what();
  }
}

TEST(MapIo, ParseDecimalReadsOnlyDecimalNumbers) {
  using homotopath::io::parse_decimal;
  EXPECT_EQ(parse_decimal("40"), 40);
  EXPECT_EQ(parse_decimal("-1.5"), -1.5);
  EXPECT_EQ(parse_decimal("+5e-3"), 5e-3);
  EXPECT_EQ(parse_decimal(".5"), 0.5);
  EXPECT_EQ(parse_decimal("1."), 1);
  EXPECT_EQ(parse_decimal("1E3"), 1000);
  for (const std::string text : {"", "0x10", "0X10", "0x1p3", "inf", "-infinity", "nan", " 1", "1 ",
                                 "1e", "1e+", ".", "+", "-", "1,5", "1e999", "--1", "1.2.3"})
    EXPECT_FALSE(parse_decimal(text).has_value()) << "'" << text << "'";
}

TEST(MapIo, SetRefusesNumbersNotInDecimal) {
  EXPECT_EQ(set_error_of("max_steps=0x10").field(), "planner.max_steps");
  EXPECT_EQ(set_error_of("r0=0x1p-7").field(), "planner.r0");
  EXPECT_EQ(set_error_of("m1=1e").field(), "planner.m1");
  const MapError e = set_error_of("max_newton=0x10");
  EXPECT_NE(std::string(e.what()).find("in decimal, got '0x10'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(set_error_of("r0=1e999").what()).find("out of range"), std::string::npos);
}

TEST(MapIo, MessagesEchoLongValuesShortened) {
  const std::string what = set_error_of("m1=" + std::string(100000, '9') + "x").what();
  EXPECT_LT(what.size(), 200u) << what;
  EXPECT_NE(what.find("(100001 bytes)"), std::string::npos) << what;
}

TEST(MapIo, MessagesWriteNumbersShort) {
  const MapError e =
      parse_error_of(R"({"start": [0, 0], "goal": [1, 1], "name": 0.30000000000000004})");
  EXPECT_EQ(e.field(), "name");
  EXPECT_NE(std::string(e.what()).find("got the number 0.3"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find("0.30000000000000004"), std::string::npos) << e.what();
}

TEST(MapIo, NulByteIsRefused) {
  const MapError e = parse_error_of(std::string("{\"start\": [0, 0], \"goal\": [1, 1]}\0 x", 36));
  EXPECT_NE(std::string(e.what()).find("NUL byte"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 34);
}

// ---- limits ----------------------------------------------------------------------

std::string map_with(const std::string& extra) {
  return R"({"start": [0, 0], "goal": [1, 1])" + extra + "}";
}

TEST(MapIoLimits, NameIsAtMostOneKibibyte) {
  EXPECT_EQ(
      parse_map(map_with(R"(, "name": ")" + std::string(1024, 'n') + "\"")).problem.name.size(),
      1024u);
  const MapError e = parse_error_of(map_with(R"(, "name": ")" + std::string(1025, 'n') + "\""));
  EXPECT_EQ(e.field(), "name");
  EXPECT_NE(std::string(e.what()).find("string longer than 1 KiB (the limit)"), std::string::npos)
      << e.what();
  // Escapes count as what they decode to: 1024 "\u0041" are 1024 bytes.
  std::string escaped;
  for (int i = 0; i < 1024; ++i) escaped += "\\u0041";
  EXPECT_EQ(parse_map(map_with(R"(, "name": ")" + escaped + "\"")).problem.name,
            std::string(1024, 'A'));
}

TEST(MapIoLimits, LongKeyIsRefused) {
  const MapError e = parse_error_of(map_with(", \"" + std::string(2000, 'k') + "\": 1"));
  EXPECT_NE(std::string(e.what()).find("string longer than 1 KiB"), std::string::npos) << e.what();
}

TEST(MapIoLimits, AtMostAMillionObstacles) {
  std::string items;
  items.reserve(2 * 1000001);
  for (std::size_t i = 0; i <= homotopath::io::limits::max_obstacles; ++i) items += i ? ",0" : "0";
  const MapError e = parse_error_of(map_with(", \"obstacles\": [" + items + "]"));
  EXPECT_EQ(e.field(), "obstacles");
  EXPECT_NE(std::string(e.what()).find("more than 1000000 items (the limit)"), std::string::npos)
      << e.what();
}

TEST(MapIoLimits, CoordinatesAreAtMostTenToTheThreeHundred) {
  EXPECT_EQ(parse_map(R"({"start": [-1e300, 0], "goal": [1e300, 1]})").problem.goal.x, 1e300);
  const std::pair<std::string, std::string> cases[] = {
      {R"({"start": [-2e300, 0], "goal": [1, 1]})", "start[0]"},
      {map_with(R"(, "robot_radius": 1e301)"), "robot_radius"},
      {map_with(R"(, "bounds": {"min": [0, 0], "max": [2e300, 1]})"), "bounds.max[0]"},
      {map_with(R"(, "obstacles": [{"type": "circle", "center": [5, 1e301], "radius": 1}])"),
       "obstacles[0].center[1]"},
      {map_with(R"(, "obstacles": [{"type": "circle", "center": [5, 5], "radius": 2e300}])"),
       "obstacles[0].radius"},
      {map_with(R"(, "obstacles": [{"type": "rectangle", "center": [5, 5], "size": [1, 3e300]}])"),
       "obstacles[0].size[1]"},
  };
  for (const auto& [text, field] : cases) {
    const MapError e = parse_error_of(text);
    EXPECT_EQ(e.field(), field) << text;
    EXPECT_NE(std::string(e.what()).find("magnitude above 1e+300 (the limit)"), std::string::npos)
        << e.what();
  }
}

TEST(MapIoLimits, DeepButShortDocumentsAndLongWhiteSpaceEndEarly) {
  const MapError e = parse_error_of("{\"start\": " + std::string(2 << 20, ' ') + "[0, 0]}");
  EXPECT_EQ(e.field(), "start");
  EXPECT_NE(std::string(e.what()).find("more than 1 MiB of white space"), std::string::npos)
      << e.what();
}

TEST(MapIoLimits, FileAboveTheSizeLimitIsRefusedBeforeItIsRead) {
  const TempFile file(kMinimalMap);
  std::filesystem::resize_file(file.path(), homotopath::io::limits::max_file_bytes + 1);
  try {
    homotopath::io::read_map(file.path());
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), file.path());
    EXPECT_NE(std::string(e.what()).find("larger than 256 MiB"), std::string::npos) << e.what();
  }
  // At the limit exactly, the file is read (white space after the map).
  std::filesystem::resize_file(file.path(), 0);
  {
    std::ofstream out(file.path(), std::ios::binary);
    out << kMinimalMap;
    for (int i = 0; i < 8; ++i) out << std::string(64 << 10, ' ') << '\n';
  }
  EXPECT_EQ(homotopath::io::read_map(file.path()).problem.goal.x, 1);
}

// ---- result files from other programs ----------------------------------------------

TEST(MapIoResult, CountsOutOfRangeAreIgnored) {
  const TempFile file(R"({"path": [[0, 0], [1, 1]],
    "stats": {"steps": 1e300, "newton_iterations": 1e18, "reversals": -3, "rotations": 2.5,
              "legs": 9.3e18, "time_ms": 4}})");
  const homotopath::PlanResult r = homotopath::io::read_result_file(file.path());
  EXPECT_EQ(r.stats.steps, 0);
  EXPECT_EQ(r.stats.newton_iterations, 1000000000000000000L);
  EXPECT_EQ(r.stats.reversals, 0);
  EXPECT_EQ(r.stats.rotations, 0);
  EXPECT_EQ(r.legs, 1);
  EXPECT_EQ(r.stats.time_ms, 4);
}

TEST(MapIoResult, AnotherPlannersParametersAreIgnoredWhereTheyAreNotOurs) {
  const TempFile file(R"({"path": [[0, 0], [1, 1]],
    "parameters": {"mode": "rrtconnect", "m1": "steep", "max_steps": 1e30, "m2": 2.5,
                   "range": 0.1}})");
  PlannerParameters given;
  given.m1 = 3;
  const homotopath::PlanResult r = homotopath::io::read_result_file(file.path(), given);
  EXPECT_EQ(r.parameters.mode, homotopath::PlannerMode::automatic);
  EXPECT_EQ(r.parameters.m1, 3);
  EXPECT_EQ(r.parameters.max_steps, PlannerParameters{}.max_steps);
  EXPECT_EQ(r.parameters.m2, 2.5);  // one of ours, well-formed: used
  // Map files stay strict.
  EXPECT_EQ(parse_error_of(map_with(R"(, "planner": {"range": 0.1})")).field(), "planner.range");
}

// ---- path files: result, bare array, CSV ---------------------------------------------

TEST(MapIoPathFile, ReadsEveryFormat) {
  const std::vector<homotopath::Vec2d> expected = {{0, 0}, {0.5, -0.25}, {1, 1}};
  for (const std::string text :
       {R"({"status": "success", "path": [[0, 0], [0.5, -0.25], [1, 1]]})",
        "  [[0, 0], [0.5, -0.25], [1, 1]]\n", "x,y,lambda\n0,0,0\n0.5,-0.25,0.5\n1,1,\n",
        "0,0\r\n\r\n0.5 , -0.25\r\n1,1", "px,py\n0,0,7,8\n0.5,-0.25,x\n1,1\n"}) {
    const TempFile file(text);
    EXPECT_EQ(as_pairs(homotopath::io::read_path_file(file.path())), as_pairs(expected)) << text;
  }
}

TEST(MapIoPathFile, ReadsTheCsvThatWritePathCsvWrites) {
  homotopath::PlanResult r = sample_result();
  std::ostringstream out;
  homotopath::io::write_path_csv(out, r);
  const TempFile file(out.str());
  EXPECT_EQ(as_pairs(homotopath::io::read_path_file(file.path())), as_pairs(r.path));
}

TEST(MapIoPathFile, BadInputIsNamed) {
  const std::tuple<std::string, std::string, int, std::string> cases[] = {
      {"", "", 0, "empty file"},
      {"  \n ", "", 0, "empty file"},
      {"x,y\n0,0\n0.5,abc\n", "y", 3, "expected a number, got 'abc'"},
      {"0,0\n0x1,1\n", "x", 2, "expected a number"},
      {"0,0\n1\n", "", 2, "expected x,y"},
      {"0,0\n1,2e300\n", "y", 2, "magnitude above 1e+300"},
      {"[[0, 0], [1]]", "[1]", 0, "expected [x, y]"},
      {"[[0, 0], [1, 1e301]]", "[1][1]", 0, "magnitude above"},
  };
  for (const auto& [text, field, line, fragment] : cases) {
    const TempFile file(text);
    try {
      homotopath::io::read_path_file(file.path());
      ADD_FAILURE() << "no error for: " << text;
    } catch (const MapError& e) {
      EXPECT_EQ(e.file(), file.path());
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

TEST(MapIoPathFile, LongCsvLineIsRefused) {
  const TempFile file("0,0\n" + std::string(100000, '1') + "\n");
  try {
    homotopath::io::read_path_file(file.path());
    FAIL();
  } catch (const MapError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("line longer than 64 KiB"), std::string::npos) << e.what();
  }
}

TEST(MapIo, PlannerKeyHelpCoversEveryKeyWithItsDefault) {
  const auto& keys = homotopath::io::planner_key_help();
  ASSERT_EQ(keys.size(), homotopath::kPlannerKeyCount);
  // Setting every listed default, as printed, onto parameters that differ in every key
  // gives PlannerParameters{}: the list is complete and its defaults are true.
  PlannerParameters k = unusual_parameters();
  for (const auto& key : keys) {
    EXPECT_FALSE(key.meaning.empty()) << key.name;
    homotopath::io::set_parameter(k, key.name + "=" + key.default_value);
  }
  expect_same_parameters(k, PlannerParameters{});
}

}  // namespace
