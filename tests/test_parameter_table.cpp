// The table of planner keys (parameter_table.hpp) against PlannerParameters itself,
// validate(), the map file's reader and writer, the help texts and README.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "homotopath/io/map_file.hpp"
#include "homotopath/parameter_table.hpp"
#include "homotopath/problem.hpp"

namespace {

using homotopath::InvalidInput;
using homotopath::kPlannerKeys;
using homotopath::PlannerKey;
using homotopath::PlannerKeyKind;
using homotopath::PlannerParameters;
using homotopath::Problem;

// Which members of PlannerParameters differ between `a` and `b`, one flag per member in
// declaration order. The structured bindings need exactly one name per member, so a
// member added to the struct stops this from compiling until it is counted here, and
// then EveryMemberIsInTheTableExactlyOnce asks the table for it.
constexpr std::size_t kMemberCount = 16;
std::vector<bool> differing_members(const PlannerParameters& a, const PlannerParameters& b) {
  const auto& [a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15] = a;
  const auto& [b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10, b11, b12, b13, b14, b15] = b;
  return {a0 != b0,   a1 != b1,   a2 != b2,   a3 != b3,  a4 != b4,   a5 != b5,
          a6 != b6,   a7 != b7,   a8 != b8,   a9 != b9,  a10 != b10, a11 != b11,
          a12 != b12, a13 != b13, a14 != b14, a15 != b15};
}

bool same_parameters(const PlannerParameters& a, const PlannerParameters& b) {
  for (const bool differs : differing_members(a, b))
    if (differs) return false;
  return true;
}

// Sets `key` in `k` to a value other than its default that validate() accepts: one
// sweep step from the default, a flipped boolean, the next choice.
void set_unusual(const PlannerKey& key, PlannerParameters& k) {
  const PlannerParameters defaults{};
  switch (key.kind) {
    case PlannerKeyKind::number: {
      const double value = defaults.*key.number + key.sweep.step;
      k.*key.number = key.numeric.contains(value) ? value : defaults.*key.number - key.sweep.step;
      break;
    }
    case PlannerKeyKind::integer: {
      const long long step = static_cast<long long>(key.sweep.step);
      const long long value = key.integer_value(defaults) + step;
      key.set_integer(k, key.numeric.contains(static_cast<double>(value))
                             ? value
                             : key.integer_value(defaults) - step);
      break;
    }
    case PlannerKeyKind::boolean: k.*key.boolean = !(defaults.*key.boolean); break;
    case PlannerKeyKind::choice:
      key.set_choice(k, (key.get_choice(defaults) + 1) % static_cast<int>(key.choice_count));
      break;
  }
}

// A problem every parameter set below is checked on: no obstacles, the start off the
// line L1 through the goal for the slopes used.
Problem small_problem() {
  Problem p;
  p.start = {0.1, 0.1};
  p.goal = {0.9, 0.9};
  p.robot_radius = 0.01;
  return p;
}

homotopath::io::MapFile round_trip(const PlannerParameters& k) {
  return homotopath::io::parse_map(homotopath::io::map_to_json(small_problem(), &k), "round-trip");
}

TEST(ParameterTable, EveryMemberIsInTheTableExactlyOnce) {
  ASSERT_EQ(homotopath::kPlannerKeyCount, kMemberCount);
  std::set<std::string> names;
  std::set<std::size_t> members;
  for (const PlannerKey& key : kPlannerKeys) {
    SCOPED_TRACE(key.name);
    EXPECT_TRUE(names.insert(key.name).second) << "listed twice";
    EXPECT_EQ(homotopath::find_planner_key(key.name), &key);
    const int access_fields = (key.number != nullptr) + (key.int_member != nullptr) +
                              (key.long_member != nullptr) + (key.boolean != nullptr) +
                              (key.set_choice != nullptr);
    EXPECT_EQ(access_fields, 1);
    PlannerParameters k{};
    set_unusual(key, k);
    // Setting the key changes exactly one member, and no other key changes that one.
    const std::vector<bool> differs = differing_members(k, PlannerParameters{});
    std::size_t changed = 0;
    for (std::size_t i = 0; i < differs.size(); ++i) {
      if (!differs[i]) continue;
      ++changed;
      EXPECT_TRUE(members.insert(i).second) << "member " << i << " has two keys";
    }
    EXPECT_EQ(changed, 1u);
    // The map file keeps it, alone or with the others.
    EXPECT_NO_THROW(homotopath::validate(small_problem(), k));
    EXPECT_TRUE(same_parameters(round_trip(k).parameters, k));
  }
  EXPECT_EQ(members.size(), kMemberCount);
  EXPECT_EQ(homotopath::find_planner_key("m3"), nullptr);
  // The large-map key's meaning names the threshold the planner uses.
  EXPECT_NE(std::string(homotopath::find_planner_key("large_map_route_weight")->doc)
                .find(std::to_string(homotopath::kLargeMapObstacles) + " obstacles"),
            std::string::npos);
}

TEST(ParameterTable, MapFilesKeepEveryKeyAtOnce) {
  PlannerParameters k{};
  for (const PlannerKey& key : kPlannerKeys) set_unusual(key, k);
  for (const bool differs : differing_members(k, PlannerParameters{})) EXPECT_TRUE(differs);
  EXPECT_TRUE(same_parameters(round_trip(k).parameters, k));
}

// The planner block of a map file, as map files are written.
TEST(ParameterTable, TheWriterWritesEveryKeyInTheTablesOrder) {
  const PlannerParameters defaults{};
  const std::string text = homotopath::io::map_to_json(small_problem(), &defaults);
  EXPECT_NE(text.find(R"("planner": {)"
                      "\n"
                      R"(    "mode": "auto",)"
                      "\n"
                      R"(    "m1": 1.0,)"
                      "\n"
                      R"(    "m2": 4.0,)"
                      "\n"
                      R"(    "r0": 0.01,)"
                      "\n"
                      R"(    "delta": 2.0,)"
                      "\n"
                      R"(    "tolerance": 1e-06,)"
                      "\n"
                      R"(    "max_newton": 40,)"
                      "\n"
                      R"(    "rotation_deg": 45.0,)"
                      "\n"
                      R"(    "variable_radius": true,)"
                      "\n"
                      R"(    "eta": 0,)"
                      "\n"
                      R"(    "max_steps": 100000,)"
                      "\n"
                      R"(    "rectangle_model": "contain",)"
                      "\n"
                      R"(    "reversal_angle_deg": 60.0,)"
                      "\n"
                      R"(    "workspace_margin": 0.5,)"
                      "\n"
                      R"(    "clearance": 0.01,)"
                      "\n"
                      R"(    "large_map_route_weight": 1.05)"
                      "\n  }"),
            std::string::npos)
      << text;
}

// validate() on the defaults with `key` set by `set`: "" when accepted, otherwise the
// field its InvalidInput names.
template <class Set>
std::string field_refusing_set(const Set& set) {
  PlannerParameters k{};
  set(k);
  try {
    homotopath::validate(small_problem(), k);
  } catch (const InvalidInput& e) {
    return e.field().empty() ? "(no field)" : e.field();
  }
  return "";
}
std::string field_refusing(const PlannerKey& key, double value) {
  return field_refusing_set([&](PlannerParameters& k) { k.*key.number = value; });
}
std::string field_refusing_integer(const PlannerKey& key, long long value) {
  return field_refusing_set([&](PlannerParameters& k) { key.set_integer(k, value); });
}
// A number or integer key at `value` (a whole number for integer keys).
std::string field_refusing_value(const PlannerKey& key, double value) {
  return key.kind == PlannerKeyKind::number
             ? field_refusing(key, value)
             : field_refusing_integer(key, static_cast<long long>(value));
}

TEST(ParameterTable, NumericRangesAreTheOnesValidateChecks) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  int ends_checked = 0;
  for (const PlannerKey& key : kPlannerKeys) {
    if (key.kind != PlannerKeyKind::number && key.kind != PlannerKeyKind::integer) continue;
    SCOPED_TRACE(key.name);
    const std::string field = std::string("planner.") + key.name;
    const bool integer = key.kind == PlannerKeyKind::integer;
    // Each end: the last value inside is accepted, the first outside refused naming the key.
    for (const int side : {-1, +1}) {
      const double bound = side < 0 ? key.numeric.lowest : key.numeric.highest;
      const bool open = side < 0 ? key.numeric.lowest_open : key.numeric.highest_open;
      const double inward = -side * kInfinity;
      if (std::isinf(bound)) {
        ASSERT_TRUE(open) << "an infinite end is open";
        if (integer) {  // the integer type's own limit is the last value
          EXPECT_EQ(
              field_refusing_integer(key, side < 0 ? key.integer_lowest() : key.integer_highest()),
              "");
        } else {
          EXPECT_EQ(field_refusing(key, std::nextafter(bound, inward)), "") << bound;
          EXPECT_EQ(field_refusing(key, bound), field) << bound;
        }
        continue;
      }
      const double inside = open ? (integer ? bound - side : std::nextafter(bound, inward)) : bound;
      const double outside =
          open ? bound : (integer ? bound + side : std::nextafter(bound, -inward));
      EXPECT_TRUE(key.numeric.contains(inside)) << inside;
      EXPECT_FALSE(key.numeric.contains(outside)) << outside;
      EXPECT_EQ(field_refusing_value(key, inside), "") << inside;
      EXPECT_EQ(field_refusing_value(key, outside), field) << outside;
      ++ends_checked;
    }
    if (!integer) {
      EXPECT_EQ(field_refusing(key, std::numeric_limits<double>::quiet_NaN()), field);
    }
    // The sweep (OMPL's range suggestion) stays inside.
    EXPECT_GT(key.sweep.step, 0);
    EXPECT_LE(key.sweep.low, key.sweep.high);
    EXPECT_EQ(field_refusing_value(key, key.sweep.low), "") << key.sweep.low;
    EXPECT_EQ(field_refusing_value(key, key.sweep.high), "") << key.sweep.high;
    EXPECT_NE(std::string(key.range), "");
  }
  // r0, delta, tolerance, max_newton, rotation_deg (2), eta (2), max_steps,
  // reversal_angle_deg (2), workspace_margin, clearance, large_map_route_weight.
  EXPECT_EQ(ends_checked, 14);
}

TEST(ParameterTable, ChoicesAreTheNamesToStringGives) {
  for (const PlannerKey& key : kPlannerKeys) {
    if (key.kind != PlannerKeyKind::choice) continue;
    SCOPED_TRACE(key.name);
    for (std::size_t i = 0; i < key.choice_count; ++i) {
      EXPECT_NE(std::string(key.range).find(key.choices[i]), std::string::npos) << key.choices[i];
      PlannerParameters k{};
      ASSERT_TRUE(key.choose(k, key.choices[i]));
      EXPECT_STREQ(key.choice_name(k), key.choices[i]);
      EXPECT_EQ(key.get_choice(k), static_cast<int>(i));
    }
    PlannerParameters k{};
    EXPECT_FALSE(key.choose(k, "neither"));
    EXPECT_TRUE(same_parameters(k, PlannerParameters{}));
    // The reader refuses a name that is not a choice, naming the key.
    try {
      homotopath::io::set_parameter(k, std::string(key.name) + "=neither");
      ADD_FAILURE() << "accepted";
    } catch (const homotopath::io::MapError& e) {
      EXPECT_EQ(e.field(), std::string("planner.") + key.name);
    }
  }
  PlannerParameters k{};
  ASSERT_TRUE(homotopath::find_planner_key("mode")->choose(k, "paper"));
  EXPECT_EQ(k.mode, homotopath::PlannerMode::paper);
  EXPECT_STREQ(homotopath::to_string(homotopath::PlannerMode::automatic), "auto");
  EXPECT_STREQ(homotopath::to_string(homotopath::PlannerMode::paper), "paper");
  ASSERT_TRUE(homotopath::find_planner_key("rectangle_model")->choose(k, "paper"));
  EXPECT_EQ(k.rectangle_model, homotopath::RectangleModel::inscribed);
  EXPECT_STREQ(homotopath::to_string(homotopath::RectangleModel::contain), "contain");
  EXPECT_STREQ(homotopath::to_string(homotopath::RectangleModel::inscribed), "paper");
}

TEST(ParameterTable, UnknownKeysAreRefusedListingTheKnownOnes) {
  try {
    homotopath::io::parse_map(R"({"start": [0, 0], "goal": [1, 1], "planner": {"speed": 2}})");
    ADD_FAILURE() << "accepted";
  } catch (const homotopath::io::MapError& e) {
    EXPECT_EQ(e.field(), "planner.speed");
    std::string expected = "unknown planner key 'speed' (expected one of:";
    for (const PlannerKey& key : kPlannerKeys) expected += std::string(" ") + key.name;
    EXPECT_NE(std::string(e.what()).find(expected + ")"), std::string::npos) << e.what();
  }
}

TEST(ParameterTable, TheHelpsDefaultsArePlannerParametersDefaults) {
  const auto& help = homotopath::io::planner_key_help();
  ASSERT_EQ(help.size(), homotopath::kPlannerKeyCount);
  // Every default as printed, set onto parameters that differ in every key, gives
  // PlannerParameters{} back.
  PlannerParameters k{};
  for (const PlannerKey& key : kPlannerKeys) set_unusual(key, k);
  for (std::size_t i = 0; i < help.size(); ++i) {
    SCOPED_TRACE(help[i].name);
    EXPECT_EQ(help[i].name, kPlannerKeys[i].name);
    EXPECT_EQ(help[i].meaning, kPlannerKeys[i].doc);
    EXPECT_EQ(help[i].unit, kPlannerKeys[i].unit);
    EXPECT_EQ(help[i].range, kPlannerKeys[i].range);
    homotopath::io::set_parameter(k, help[i].name + "=" + help[i].default_value);
  }
  EXPECT_TRUE(same_parameters(k, PlannerParameters{}));
}

// README's "### Planner keys" table is planner_keys_markdown()'s text between two
// markers; on a difference this prints the text to paste there.
TEST(ParameterTable, ReadmeTableIsTheTables) {
  std::ifstream readme(std::string(HOMOTOPATH_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(readme) << "cannot read README.md";
  std::stringstream buffer;
  buffer << readme.rdbuf();
  const std::string text = buffer.str();
  const std::string begin_marker =
      "<!-- planner keys: begin (tests/test_parameter_table.cpp checks this table) -->\n";
  const std::string end_marker = "<!-- planner keys: end -->\n";
  const std::size_t begin = text.find(begin_marker);
  ASSERT_NE(begin, std::string::npos) << "README.md has no line " << begin_marker;
  const std::size_t first = begin + begin_marker.size();
  const std::size_t end = text.find(end_marker, first);
  ASSERT_NE(end, std::string::npos) << "README.md has no line " << end_marker;
  const std::string expected = homotopath::io::planner_keys_markdown();
  EXPECT_EQ(text.substr(first, end - first), expected)
      << "README.md's table of planner keys differs from kPlannerKeys; between its markers "
         "it should read:\n"
      << expected;
  for (const PlannerKey& key : kPlannerKeys)
    EXPECT_NE(expected.find(std::string("| `") + key.name + "` |"), std::string::npos) << key.name;
}

}  // namespace
