// The homotopath command-line tool, run as a process: exit codes, messages, files.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "bad_map_cases.hpp"
#include "homotopath/io/map_file.hpp"

namespace {

const std::string kCli = HOMOTOPATH_CLI;
using homotopath::test::kDataDir;
const std::string kSmallMap = kDataDir + "/small_map.json";

std::string quote(const std::string& text) {
  std::string quoted = "'";
  for (char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

// Each test gets its own directory, so that tests can run in parallel.
class Cli : public testing::Test {
 protected:
  void SetUp() override {
    if (kCli.empty()) GTEST_SKIP() << "the homotopath CLI is not built";
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("homotopath-cli-") + std::to_string(::getpid()) + "-" +
                       info->test_suite_name() + "-" + info->name();
    for (char& ch : name)
      if (ch == '/') ch = '_';
    dir_ = (std::filesystem::temp_directory_path() / name).string();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
  }

  std::string file(const std::string& name) const { return dir_ + "/" + name; }

  // Runs `homotopath ARGS` (ARGS already quoted as needed).
  CliRun run(const std::string& args) const {
    const std::string out = file("stdout.txt"), err = file("stderr.txt");
    const std::string command =
        quote(kCli) + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
    const int status = std::system(command.c_str());
    CliRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    return result;
  }

  std::string dir_;
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool is_png(const std::string& path) {
  const std::string bytes = read_file(path);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// ---- bad maps: one test per file of tests/data/bad ------------------------------

using homotopath::test::BadMapCase;
using homotopath::test::read_bad_map_cases;

class CliBadMap : public Cli, public testing::WithParamInterface<BadMapCase> {};

TEST_P(CliBadMap, PlanExitsWithTwoNamingFileAndField) {
  const BadMapCase& c = GetParam();
  const std::string path = kDataDir + "/bad/" + c.name + ".json";
  const CliRun r = run("plan " + quote(path));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, path)) << r.err;
  if (!c.field.empty()) {
    EXPECT_TRUE(has(r.err, c.field + ": ")) << r.err;
  }
  EXPECT_TRUE(has(r.err, c.fragment)) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_P(CliBadMap, ValidateExitsWithTwo) {
  const std::string path = kDataDir + "/bad/" + GetParam().name + ".json";
  write_file(file("r.json"), R"({"path": [[0, 0], [1, 1]]})");
  const CliRun r = run("validate " + quote(path) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, path)) << r.err;
}

std::string case_name(const testing::TestParamInfo<BadMapCase>& param_info) {
  return param_info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Cli, CliBadMap, testing::ValuesIn(read_bad_map_cases()), case_name);

TEST_F(Cli, MissingMapFileIsNamed) {
  const CliRun r = run("plan " + quote(file("nothing.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("nothing.json") + ": cannot open")) << r.err;
}

TEST_F(Cli, DirectoryAsMapIsRejected) {
  const CliRun r = run("plan " + quote(dir_));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "directory")) << r.err;
}

TEST_F(Cli, SyntaxErrorMessageHasLineAndColumn) {
  const std::string path = kDataDir + "/bad/malformed_json.json";
  const CliRun r = run("plan " + quote(path));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, path + ":3:10: ")) << r.err;
}

// ---- plan ---------------------------------------------------------------------

TEST_F(Cli, PaperModeReportsTheRepulsionsUsed) {
  const CliRun r =
      run("plan " + quote(kSmallMap) + " --set mode=paper -o " + quote(file("r.json")));
  ASSERT_NE(r.exit_code, 2) << r.err;
  const auto result = nlohmann::json::parse(read_file(file("r.json")));
  EXPECT_EQ(result["parameters"]["repulsions"], nlohmann::json::array({1e-4, 1.0}));
}

TEST_F(Cli, PlanFindsAVerifiedPath) {
  const CliRun r = run("plan " + quote(kSmallMap) + " -o " + quote(file("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(read_file(file("r.json")));
  EXPECT_EQ(result["status"], "success");
  EXPECT_EQ(result["reason"], "goal_reached");
  ASSERT_GE(result["path"].size(), 2u);
  EXPECT_EQ(result["path"].front(), nlohmann::json::array({0.0, 0.0}));
  EXPECT_EQ(result["path"].back(), nlohmann::json::array({1.0, 1.0}));
  EXPECT_GE(result["min_clearance"].get<double>(), 0);
  // Auto mode chooses the repulsions per leg: the map's are not reported as used.
  EXPECT_TRUE(result["parameters"]["repulsions"].is_null());
  EXPECT_EQ(result["parameters"]["mode"], "auto");
  EXPECT_TRUE(has(r.err, "success")) << r.err;
  EXPECT_TRUE(has(r.err, "steps")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(Cli, PlanWritesTheResultToStdoutWithoutOutputFile) {
  const CliRun r = run("plan " + quote(kSmallMap));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "success");
}

TEST_F(Cli, PlanThatRunsOutOfStepsExitsWithOne) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --set mode=paper --set max_steps=3");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto result = nlohmann::json::parse(r.out);
  EXPECT_EQ(result["status"], "failed");
  EXPECT_EQ(result["reason"], "max_steps");
  EXPECT_EQ(result["parameters"]["max_steps"], 3);
  EXPECT_EQ(result["parameters"]["mode"], "paper");
  EXPECT_TRUE(has(r.err, "failed (max_steps)")) << r.err;
}

TEST_F(Cli, SeveralSetOptionsAllApply) {
  const CliRun r = run("plan " + quote(kSmallMap) +
                       " --set variable_radius=0 --set r0=0.005 --set rectangle_model=paper");
  ASSERT_NE(r.exit_code, 2) << r.err;
  const auto parameters = nlohmann::json::parse(r.out)["parameters"];
  EXPECT_EQ(parameters["variable_radius"], false);
  EXPECT_EQ(parameters["r0"], 0.005);
  EXPECT_EQ(parameters["rectangle_model"], "paper");
}

TEST_F(Cli, PlanWithoutObstaclesWritesNullClearance) {
  write_file(file("empty.json"), R"({"start": [0, 0], "goal": [2, 1]})");
  const CliRun r = run("plan " + quote(file("empty.json")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(r.out);
  EXPECT_TRUE(result["min_clearance"].is_null());
}

TEST_F(Cli, SetUnknownKeyIsAUsageError) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --set m3=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "planner.m3")) << r.err;
}

TEST_F(Cli, SetBadValueIsAUsageError) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --set max_newton=many");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "planner.max_newton")) << r.err;
}

TEST_F(Cli, SetValueFailingValidationNamesTheFieldAndMap) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --set r0=-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, kSmallMap + ": planner.r0")) << r.err;
}

TEST_F(Cli, SetWithoutEqualsIsAUsageError) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --set m1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "key=value")) << r.err;
}

TEST_F(Cli, NegativeTimeLimitIsAUsageError) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --time-limit -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--time-limit")) << r.err;
}

TEST_F(Cli, NonNumericTimeLimitIsAUsageError) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --time-limit soon");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "time-limit")) << r.err;
}

TEST_F(Cli, UnwritableOutputFileIsNamed) {
  const std::string output = file("missing-dir/r.json");
  const CliRun r = run("plan " + quote(kSmallMap) + " -o " + quote(output));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, output)) << r.err;
}

TEST_F(Cli, UnwritableTraceFileIsNamed) {
  const std::string trace = file("missing-dir/t.csv");
  const CliRun r = run("plan " + quote(kSmallMap) + " --trace " + quote(trace));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, trace)) << r.err;
}

TEST_F(Cli, WritesPathAndTraceCsv) {
  // Paper mode traces one curve, so every step reaches the trace.
  const CliRun r =
      run("plan " + quote(kSmallMap) + " --set mode=paper -o " + quote(file("r.json")) + " --csv " +
          quote(file("p.csv")) + " --trace " + quote(file("t.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(read_file(file("r.json")));

  std::istringstream path_csv(read_file(file("p.csv")));
  std::string line;
  std::getline(path_csv, line);
  EXPECT_EQ(line, "x,y,lambda");
  std::size_t rows = 0;
  while (std::getline(path_csv, line)) ++rows;
  EXPECT_EQ(rows, result["path"].size());

  std::istringstream trace_csv(read_file(file("t.csv")));
  std::getline(trace_csv, line);
  EXPECT_EQ(
      line,
      "step,cx,cy,clambda,r,px,py,plambda,x,y,lambda,newton_iterations,reversal,rotations,mu");
  rows = 0;
  while (std::getline(trace_csv, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 14) << line;
  }
  EXPECT_GE(rows, 1u);
}

// ---- validate -------------------------------------------------------------------

TEST_F(Cli, ValidateAcceptsOurOwnResult) {
  ASSERT_EQ(run("plan " + quote(kSmallMap) + " -o " + quote(file("r.json"))).exit_code, 0);
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "valid")) << r.out;
}

TEST_F(Cli, ValidateAcceptsAnotherPlannersPath) {
  write_file(file("r.json"), R"({"path": [[0, 0], [0.9, 0.1], [1, 1]], "planner": "other"})");
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Cli, ValidateRejectsAPathThroughAnObstacle) {
  write_file(file("r.json"), R"({"status": "success", "path": [[0, 0], [1, 1]]})");
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "obstacle 0")) << r.err;
}

TEST_F(Cli, ValidateRejectsAPathMissingTheGoal) {
  write_file(file("r.json"), R"({"path": [[0, 0], [0.9, 0.1]]})");
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "goal")) << r.err;
}

TEST_F(Cli, ValidateRejectsAnEmptyPath) {
  write_file(file("r.json"), R"({"status": "failed", "path": []})");
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "empty")) << r.err;
}

TEST_F(Cli, ValidateNeedsAPathInTheResult) {
  write_file(file("r.json"), R"({"status": "success"})");
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("r.json") + ": path: missing")) << r.err;
}

TEST_F(Cli, ValidateNamesABadPathPoint) {
  write_file(file("r.json"), R"({"path": [[0, 0], [0.5, null], [1, 1]]})");
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "path[1][1]")) << r.err;
}

// ---- generate -------------------------------------------------------------------

TEST_F(Cli, GenerateWritesAMapThatParsesAndPlans) {
  const CliRun r = run("generate random-circles --count 20 --seed 7 -o " + quote(file("m.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const homotopath::io::MapFile map = homotopath::io::read_map_file(file("m.json"));
  EXPECT_EQ(map.problem.obstacles.size(), 20u);
  ASSERT_TRUE(map.problem.bounds.has_value());
  for (const homotopath::Obstacle& o : map.problem.obstacles) {
    EXPECT_GE(o.radius, 0.002);
    EXPECT_LE(o.radius, 0.05);
  }
  EXPECT_NE(run("plan " + quote(file("m.json"))).exit_code, 2);
}

TEST_F(Cli, GenerateIsDeterministicAndWritesStdoutWithoutOutputFile) {
  ASSERT_EQ(run("generate random-circles --count 5 --seed 3 --rmin 0.01 --rmax 0.02 -o " +
                quote(file("m.json")))
                .exit_code,
            0);
  const CliRun r = run("generate random-circles --count 5 --seed 3 --rmin 0.01 --rmax 0.02");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, read_file(file("m.json")));
}

TEST_F(Cli, GenerateRejectsBadRadii) {
  CliRun r = run("generate random-circles --count 5 --seed 3 --rmin 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--rmin")) << r.err;
  r = run("generate random-circles --count 5 --seed 3 --rmin 0.03 --rmax 0.02");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--rmax")) << r.err;
  r = run("generate random-circles --count 5 --seed 3 --rmax 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--rmax")) << r.err;
}

TEST_F(Cli, GenerateRejectsBadCount) {
  CliRun r = run("generate random-circles --count -1 --seed 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "count")) << r.err;
  r = run("generate random-circles --seed 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "count")) << r.err;
}

TEST_F(Cli, GenerateRejectsANegativeSeed) {
  const CliRun r = run("generate random-circles --count 3 --seed -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--seed")) << r.err;
}

TEST_F(Cli, GenerateNeedsAGenerator) {
  EXPECT_EQ(run("generate").exit_code, 2);
  EXPECT_EQ(run("generate hexagons --count 3 --seed 1").exit_code, 2);
}

// ---- usage ----------------------------------------------------------------------

TEST_F(Cli, VersionPrintsTheVersion) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(has(r.out, "homotopath")) << r.out;
}

TEST_F(Cli, HelpExitsWithZero) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(has(r.out, "plan")) << r.out;
}

TEST_F(Cli, NoCommandIsAUsageError) {
  EXPECT_EQ(run("").exit_code, 2);
}

TEST_F(Cli, UnknownCommandIsAUsageError) {
  EXPECT_EQ(run("fly " + quote(kSmallMap)).exit_code, 2);
}

TEST_F(Cli, UnknownOptionIsAUsageError) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --fast");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--fast")) << r.err;
}

TEST_F(Cli, PlanNeedsAMap) {
  EXPECT_EQ(run("plan").exit_code, 2);
}

// ---- pictures -------------------------------------------------------------------

TEST_F(Cli, PlanWritesPngAndSvg) {
#ifndef HOMOTOPATH_HAVE_RENDER
  GTEST_SKIP() << "built without cairo";
#else
  const CliRun r = run("plan " + quote(kSmallMap) + " -o " + quote(file("r.json")) + " --png " +
                       quote(file("a.png")) + " --svg " + quote(file("a.svg")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(file("a.png")));
  EXPECT_TRUE(has(read_file(file("a.svg")), "<svg"));
#endif
}

TEST_F(Cli, RenderDrawsAMapAndAResult) {
#ifndef HOMOTOPATH_HAVE_RENDER
  GTEST_SKIP() << "built without cairo";
#else
  CliRun r = run("render " + quote(kSmallMap) + " --png " + quote(file("map.png")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(file("map.png")));

  ASSERT_EQ(run("plan " + quote(kSmallMap) + " -o " + quote(file("r.json"))).exit_code, 0);
  r = run("render " + quote(kSmallMap) + " " + quote(file("r.json")) + " --png " +
          quote(file("plan.png")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(file("plan.png")));

  write_file(file("other.json"), R"({"path": [[0, 0], [1, 1]]})");
  r = run("render " + quote(kSmallMap) + " " + quote(file("other.json")) + " --svg " +
          quote(file("other.svg")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(read_file(file("other.svg")), "<svg"));
#endif
}

TEST_F(Cli, RenderNeedsAPictureFile) {
  const CliRun r = run("render " + quote(kSmallMap));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--png")) << r.err;
}

TEST_F(Cli, UnwritablePictureIsNamed) {
#ifndef HOMOTOPATH_HAVE_RENDER
  GTEST_SKIP() << "built without cairo";
#else
  const std::string png = file("missing-dir/a.png");
  const CliRun r = run("render " + quote(kSmallMap) + " --png " + quote(png));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, png)) << r.err;
#endif
}

TEST_F(Cli, PicturesWithoutCairoAreUsageErrors) {
#ifdef HOMOTOPATH_HAVE_RENDER
  GTEST_SKIP() << "built with cairo";
#else
  const CliRun r = run("plan " + quote(kSmallMap) + " --png " + quote(file("a.png")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "built without cairo")) << r.err;
#endif
}

}  // namespace
