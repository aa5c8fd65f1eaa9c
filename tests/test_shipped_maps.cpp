// Every map shipped in maps/ plans in its own settings, and the reported path
// passes the independent verifier (tests/independent/) against the true shapes, with
// the clearance the planner reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "homotopath/io/map_file.hpp"
#include "homotopath/planner.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

std::vector<std::string> shipped_maps() {
  std::vector<std::string> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(HOMOTOPATH_SOURCE_DIR) + "/maps"))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedMaps, TheDocumentedMapsArePresent) {
  const std::vector<std::string> maps = shipped_maps();
  for (const char* name : {"paper-three-circles.json", "indoor-room.json", "corridor.json",
                           "random-circles-200.json"}) {
    bool found = false;
    for (const std::string& m : maps) found |= std::filesystem::path(m).filename() == name;
    EXPECT_TRUE(found) << name;
  }
}

class ShippedMap : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedMap, PlansAndPassesTheIndependentCheck) {
  const io::MapFile map = io::read_map_file(GetParam());
  PlanOptions o;
  o.time_limit_s = 60;  // generous: sanitizer builds are slow
  const PlanResult r = plan(map.problem, map.parameters, o);
  ASSERT_TRUE(r.success()) << GetParam() << ": " << to_string(r.reason) << ": " << r.detail;
  EXPECT_TRUE(independent::independently_valid(map.problem, r.path));
  EXPECT_EQ(r.path.front().x, map.problem.start.x);
  EXPECT_EQ(r.path.front().y, map.problem.start.y);
  EXPECT_EQ(r.path.back().x, map.problem.goal.x);
  EXPECT_EQ(r.path.back().y, map.problem.goal.y);
  // The reported clearance is the path's true one.
  EXPECT_NEAR(r.min_clearance,
              static_cast<double>(independent::independent_min_margin(map.problem, r.path)),
              1e-12 * independent::problem_scale(map.problem));
  EXPECT_GE(r.min_clearance, 0);
}

INSTANTIATE_TEST_SUITE_P(Maps, ShippedMap, ::testing::ValuesIn(shipped_maps()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string n = std::filesystem::path(param_info.param).stem().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace homotopath
