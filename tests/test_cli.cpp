// The homotopath command-line tool, run as a process: exit codes, messages, files.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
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
#include "homotopath/parameter_table.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "independent_assertions.hpp"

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

  // Runs `homotopath ARGS` with the output of the shell command `producer` on its
  // standard input, stopped after 60 s (a reader without limits would not end).
  CliRun run_piped(const std::string& producer, const std::string& args) const {
    const std::string out = file("stdout.txt"), err = file("stderr.txt");
    const std::string command = "(" + producer + ") | timeout 60 " + quote(kCli) + " " + args +
                                " >" + quote(out) + " 2>" + quote(err);
    const int status = std::system(command.c_str());
    CliRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    return result;
  }

  // The names in the test's directory, but the captured output.
  std::vector<std::string> files_in_dir() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name != "stdout.txt" && name != "stderr.txt") names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string dir_;
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

#ifdef HOMOTOPATH_HAVE_RENDER
bool is_png(const std::string& path) {
  const std::string bytes = read_file(path);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}
#endif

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

// Pictures come from a module loaded only when a command draws: without it, commands
// that draw nothing work, and a picture fails at once, naming the module, before the
// plan runs (no result is written).
TEST_F(Cli, RenderModuleIsLoadedOnlyToDraw) {
#ifndef HOMOTOPATH_HAVE_RENDER
  GTEST_SKIP() << "built without cairo";
#else
  const std::string missing = file("no-such-module.so");
  ::setenv("HOMOTOPATH_RENDER_MODULE", missing.c_str(), 1);
  const CliRun plain = run("plan " + quote(kSmallMap) + " -o " + quote(file("r.json")));
  const CliRun drawn = run("plan " + quote(kSmallMap) + " -o " + quote(file("d.json")) + " --png " +
                           quote(file("a.png")));
  ::unsetenv("HOMOTOPATH_RENDER_MODULE");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(has(read_file(file("r.json")), "goal_reached"));
  EXPECT_EQ(drawn.exit_code, 2);
  EXPECT_TRUE(has(drawn.err, "--png: pictures need the render module " + missing)) << drawn.err;
  EXPECT_FALSE(std::filesystem::exists(file("d.json")));
  EXPECT_FALSE(std::filesystem::exists(file("a.png")));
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

// ---- subcommands and help ---------------------------------------------------------

TEST_F(Cli, UnknownSubcommandIsNamed) {
  const CliRun r = run("foo");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "unknown subcommand 'foo'")) << r.err;
  EXPECT_FALSE(has(r.err, "A subcommand is required")) << r.err;
}

TEST_F(Cli, HelpSubcommandPrintsTheHelp) {
  CliRun r = run("help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "plan")) << r.out;
  EXPECT_TRUE(has(r.out, "validate")) << r.out;
  r = run("help plan");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "--set")) << r.out;
}

TEST_F(Cli, UnknownGeneratorIsNamed) {
  const CliRun r = run("generate hexagons --count 3 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "unknown generator 'hexagons'")) << r.err;
}

TEST_F(Cli, PlanHelpListsEveryPlannerKeyWithItsDefaultAndTheExitCodes) {
  const CliRun r = run("plan --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto& keys = homotopath::io::planner_key_help();
  ASSERT_EQ(keys.size(), homotopath::kPlannerKeyCount);
  for (const homotopath::io::PlannerKeyHelp& key : keys) {
    EXPECT_FALSE(key.meaning.empty()) << key.name;
    EXPECT_TRUE(has(r.out, "  " + key.name + "=" + key.default_value + " ")) << key.name << "\n"
                                                                             << r.out;
    EXPECT_TRUE(has(
        r.out, key.meaning + " [" + key.range + (key.unit.empty() ? "" : ", " + key.unit) + "]\n"))
        << key.name << "\n"
        << r.out;
  }
  // The defaults are PlannerParameters{}'s.
  EXPECT_TRUE(has(r.out, "max_steps=100000 ")) << r.out;
  EXPECT_TRUE(has(r.out, "mode=auto ")) << r.out;
  EXPECT_TRUE(has(r.out, "m2=4 ")) << r.out;
  EXPECT_TRUE(has(r.out, "Exit codes")) << r.out;
  EXPECT_TRUE(has(r.out, "2  invalid input")) << r.out;
}

TEST_F(Cli, SetRefusesNumbersNotInDecimal) {
  for (const std::string assignment :
       {"max_steps=0x10", "r0=0x1p-7", "m1=inf", "m1=nan", "max_newton=1e", "r0=.", "m1=1,5"}) {
    const CliRun r = run("plan " + quote(kSmallMap) + " --set " + quote(assignment));
    EXPECT_EQ(r.exit_code, 2) << assignment << ": " << r.err;
    const std::string key = assignment.substr(0, assignment.find('='));
    EXPECT_TRUE(has(r.err, "planner." + key + ": ")) << r.err;
    EXPECT_TRUE(r.out.empty()) << assignment;
  }
  EXPECT_EQ(run("plan " + quote(kSmallMap) + " --set max_steps=1e4 --set r0=+5e-3").exit_code, 0);
}

// ---- output files ---------------------------------------------------------------

TEST_F(Cli, WrongOutputExtensionIsRefusedBeforePlanning) {
  const std::pair<std::string, std::string> cases[] = {
      {"--png", "x.jpg"}, {"--svg", "x.png"},    {"--csv", "x.txt"},
      {"-o", "r.csv"},    {"--trace", "t.json"}, {"--png", "png"},
  };
  for (const auto& [option, name] : cases) {
    const CliRun r = run("plan " + quote(kSmallMap) + " " + option + " " + quote(file(name)));
    EXPECT_EQ(r.exit_code, 2) << option << " " << name;
    EXPECT_TRUE(has(r.err, file(name))) << r.err;
    EXPECT_TRUE(has(r.err, "expected a file name ending in")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(files_in_dir().empty()) << option << " " << name;
  }
  // Upper case is the same extension.
  EXPECT_EQ(run("plan " + quote(kSmallMap) + " -o " + quote(file("R.JSON"))).exit_code, 0);
}

TEST_F(Cli, OutputInAMissingDirectoryIsRefusedBeforePlanning) {
  for (const std::string option : {"--png", "--svg", "--csv", "--trace", "-o"}) {
    const std::string extension = option == "--png"   ? ".png"
                                  : option == "--svg" ? ".svg"
                                  : option == "-o"    ? ".json"
                                                      : ".csv";
    const std::string target = "/nonexistent/x" + extension;
    const std::string result = option == "-o" ? "" : " -o " + quote(file("r.json"));
    const CliRun r = run("plan " + quote(kSmallMap) + result + " " + option + " " + target);
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_TRUE(has(r.err, target)) << r.err;
    EXPECT_TRUE(has(r.err, "does not exist")) << r.err;
    EXPECT_TRUE(r.out.empty()) << option << ": " << r.out;
    EXPECT_FALSE(has(r.err, "success")) << "planned before refusing: " << r.err;
    EXPECT_TRUE(files_in_dir().empty()) << option;
  }
  // Without -o the result would go to standard output: nothing goes there either.
  const CliRun r = run("plan " + quote(kSmallMap) + " --png /nonexistent/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(Cli, OutputThatIsADirectoryIsRefusedBeforeTheTraceIsWritten) {
  std::filesystem::create_directories(file("r.json"));
  const CliRun r = run("plan " + quote(kSmallMap) + " --set mode=paper --trace " +
                       quote(file("t.csv")) + " -o " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("r.json"))) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file("t.csv")));
}

TEST_F(Cli, UnwritableOutputDirectoryIsRefusedBeforePlanning) {
  std::string target = file("locked/r.json");
  if (::geteuid() == 0) {
    target = "/sys/homotopath-test-r.json";  // root may write anywhere, but not into sysfs
  } else {
    std::filesystem::create_directories(file("locked"));
    ::chmod(file("locked").c_str(), 0555);
  }
  // The trace is written while planning: it must not exist.
  const CliRun r = run("plan " + quote(kSmallMap) + " --set mode=paper --trace " +
                       quote(file("t.csv")) + " -o " + quote(target));
  ::chmod(file("locked").c_str(), 0755);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--output: " + target + ": ")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file("t.csv"))) << "planned before refusing";
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(Cli, OutputsReplaceAnOldFileWholeAndLeaveNoTemporaryFiles) {
  write_file(file("r.json"), "old");
  write_file(file("p.csv"), "old");
  struct stat before {};
  ASSERT_EQ(::stat(file("r.json").c_str(), &before), 0);
  const CliRun r = run("plan " + quote(kSmallMap) + " -o " + quote(file("r.json")) + " --csv " +
                       quote(file("p.csv")) + " --trace " + quote(file("t.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A new file renamed over the old one (a truncated and rewritten file keeps its inode).
  struct stat after {};
  ASSERT_EQ(::stat(file("r.json").c_str(), &after), 0);
  EXPECT_NE(before.st_ino, after.st_ino);
  EXPECT_EQ(nlohmann::json::parse(read_file(file("r.json")))["status"], "success");
  EXPECT_TRUE(has(read_file(file("p.csv")), "x,y,lambda"));
  EXPECT_EQ(files_in_dir(), (std::vector<std::string>{"p.csv", "r.json", "t.csv"}));
  // Written with the permissions a new file gets, not mkstemp's 0600.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(after.st_mode & 0777, 0666 & ~mask);
}

TEST_F(Cli, TwoOutputsNamingOneFileAreRefused) {
  const CliRun r = run("plan " + quote(kSmallMap) + " --csv " + quote(file("p.csv")) + " --trace " +
                       quote(file("p.csv")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--csv and --trace name the same file")) << r.err;
}

// ---- validate: path files of every kind ------------------------------------------

TEST_F(Cli, ValidateReadsTheCsvThatPlanWrites) {
  ASSERT_EQ(run("plan " + quote(kSmallMap) + " --csv " + quote(file("p.csv"))).exit_code, 0);
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("p.csv")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "path valid")) << r.out;
}

TEST_F(Cli, ValidateReadsABareJsonArrayAndHeaderlessCsv) {
  write_file(file("p.json"), "[[0, 0], [0.9, 0.1], [1, 1]]");
  CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("p.json")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "3 points")) << r.out;
  write_file(file("p.csv"), "0,0\r\n0.9, 0.1\r\n\r\n1,1\r\n");
  r = run("validate " + quote(kSmallMap) + " " + quote(file("p.csv")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "3 points")) << r.out;
}

TEST_F(Cli, ValidateNamesTheLineAndColumnOfABadCsvRow) {
  write_file(file("p.csv"), "x,y\n0,0\n0.5,abc\n1,1\n");
  CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("p.csv")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("p.csv") + ":3: y: expected a number")) << r.err;
  write_file(file("p.csv"), "0,0\n0x1,0\n");
  r = run("validate " + quote(kSmallMap) + " " + quote(file("p.csv")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("p.csv") + ":2: x: ")) << r.err;
  write_file(file("p.csv"), "0,0\n0.5\n");
  r = run("validate " + quote(kSmallMap) + " " + quote(file("p.csv")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("p.csv") + ":2: expected x,y")) << r.err;
}

TEST_F(Cli, ValidateReadsThePathFromStandardInput) {
  CliRun r =
      run_piped("echo '[[0, 0], [0.9, 0.1], [1, 1]]'", "validate " + quote(kSmallMap) + " -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_piped("printf '0,0\\n1,1\\n'", "validate " + quote(kSmallMap) + " -");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.err, "cuts obstacle 0")) << r.err;
  r = run_piped("cat " + quote(kSmallMap), "validate - -");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "both be standard input")) << r.err;
}

// Another planner's result file: its fields are not ours to check.
const char* kForeignResult = R"({"planner": "rrt", "path": [[0, 0], [0.9, 0.1], [1, 1]],
  "status": 1, "stats": {"steps": 1e300, "legs": -4, "time_ms": "fast"},
  "parameters": {"mode": "rrtconnect", "m1": "steep", "max_steps": 1e30, "r0": -1,
                 "range": 0.1}})";

TEST_F(Cli, ValidateIgnoresAnotherPlannersFields) {
  write_file(file("r.json"), kForeignResult);
  const CliRun r = run("validate " + quote(kSmallMap) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Cli, RenderIgnoresAnotherPlannersFields) {
#ifndef HOMOTOPATH_HAVE_RENDER
  GTEST_SKIP() << "built without cairo";
#else
  write_file(file("r.json"), kForeignResult);
  const CliRun r = run("render " + quote(kSmallMap) + " " + quote(file("r.json")) + " --png " +
                       quote(file("a.png")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(file("a.png")));
#endif
}

TEST_F(Cli, ValidateFailureMessageWritesTheClearanceShort) {
  write_file(file("far.json"), R"({"start": [0, 0], "goal": [4e14, 4e14],
    "obstacles": [{"type": "circle", "center": [2e14, 2e14], "radius": 1e14}]})");
  write_file(file("r.json"), R"({"path": [[0, 0], [4e14, 4e14]]})");
  const CliRun r = run("validate " + quote(file("far.json")) + " " + quote(file("r.json")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "cuts obstacle 0 (clearance -1e+14)")) << r.err;
}

// ---- time limit ---------------------------------------------------------------------

TEST_F(Cli, HugeTimeLimitMeansNoLimit) {
  for (const std::string limit : {"1e10", "1e300", "0"}) {
    const CliRun r = run("plan " + quote(kSmallMap) + " --time-limit " + limit);
    EXPECT_EQ(r.exit_code, 0) << limit << ": " << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["reason"], "goal_reached") << limit;
  }
}

// No false success from the tool: every shipped map planned by the CLI, its result's path
// checked by the independent verifier against the map the tool read.
TEST_F(Cli, EveryShippedMapsResultPassesTheIndependentVerifier) {
  int planned = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(HOMOTOPATH_SOURCE_DIR) + "/maps")) {
    if (entry.path().extension() != ".json") continue;
    const std::string map_path = entry.path().string();
    const CliRun r = run("plan " + quote(map_path));
    SCOPED_TRACE(map_path);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json result = nlohmann::json::parse(r.out);
    std::vector<homotopath::Vec2d> path;
    for (const auto& point : result["path"]) path.push_back({point[0], point[1]});
    EXPECT_TRUE(homotopath::independent::independently_valid(
        homotopath::io::read_map(map_path).problem, path));
    ++planned;
  }
  EXPECT_GE(planned, 6);
}

TEST_F(Cli, VerbosePrintsEachPhaseWithItsTime) {
  const CliRun quiet = run("plan " + quote(kSmallMap) + " --set mode=auto");
  EXPECT_FALSE(has(quiet.err, "route search")) << quiet.err;
  const CliRun r = run("plan " + quote(kSmallMap) + " --set mode=auto --verbose");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* phase : {"reading the map ", "validation ", "model ", "route search ", "legs ",
                            "blends ", "exact check ", "writing the outputs "})
    EXPECT_TRUE(has(r.err, std::string("homotopath: ") + phase)) << phase << "\n" << r.err;
  // Paper mode has no route search.
  const CliRun paper = run("plan " + quote(kSmallMap) + " --set mode=paper -v");
  EXPECT_TRUE(has(paper.err, "homotopath: tracking ")) << paper.err;
  EXPECT_FALSE(has(paper.err, "route search")) << paper.err;
}

TEST_F(Cli, TimeLimitMustBeADecimalNumber) {
  for (const std::string limit : {"''", "0x10", "inf", "nan", "' 1'", "1e999"}) {
    const CliRun r = run("plan " + quote(kSmallMap) + " --time-limit " + limit);
    EXPECT_EQ(r.exit_code, 2) << limit;
    EXPECT_TRUE(has(r.err, "--time-limit: ")) << limit << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << limit;
  }
}

// ---- input limits --------------------------------------------------------------------

TEST_F(Cli, DevZeroIsRefusedQuickly) {
  const auto begin = std::chrono::steady_clock::now();
  const CliRun r = run_piped("true", "plan /dev/zero");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "/dev/zero")) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(5));
}

TEST_F(Cli, MapFromAPipeIsReadUpToTheLimits) {
  // A map on standard input plans like the file.
  CliRun r = run_piped("cat " + quote(kSmallMap), "plan -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // An endless name ends at 1 KiB, an endless number at its token limit, an endless
  // stream of white space at 1 MiB.
  r = run_piped("printf '{\"name\": \"'; yes a | tr -d '\\n'", "plan -");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "<stdin>:1:")) << r.err;
  EXPECT_TRUE(has(r.err, "name: string longer than 1 KiB")) << r.err;
  r = run_piped("printf '{\"start\": [1'; yes 1 | tr -d '\\n'", "plan -");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "start[0]: token longer than")) << r.err;
  r = run_piped("printf '{\"start\": '; yes ' '", "plan -");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "start: more than 1 MiB of white space")) << r.err;
}

TEST_F(Cli, MapFileAboveTheSizeLimitIsRefusedWithoutReadingIt) {
  {
    std::ofstream big(file("big.json"), std::ios::binary);
    big << R"({"start": [0, 0], "goal": [1, 1]})";
  }
  // Sparse: no disk space, no time.
  std::filesystem::resize_file(file("big.json"), homotopath::io::limits::max_file_bytes + 1);
  const auto begin = std::chrono::steady_clock::now();
  const CliRun r = run("plan " + quote(file("big.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, file("big.json") + ": larger than 256 MiB")) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(5));
}

TEST_F(Cli, LongNameAndFarCoordinatesAreRefusedNamingTheField) {
  write_file(file("m.json"),
             R"({"name": ")" + std::string(1025, 'n') + R"(", "start": [0, 0], "goal": [1, 1]})");
  CliRun r = run("plan " + quote(file("m.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "name: string longer than 1 KiB")) << r.err;
  write_file(file("m.json"), R"({"start": [0, 0], "goal": [1, 2e300]})");
  r = run("plan " + quote(file("m.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "goal[1]: magnitude above 1e+300")) << r.err;
}

// ---- --start, --goal, --robot-radius ---------------------------------------------------

TEST_F(Cli, StartGoalAndRobotRadiusOverrideTheMap) {
  const CliRun r =
      run("plan " + quote(kSmallMap) + " --start 0.1 0.05 --goal 0.9 0.95 --robot-radius 0.03 -o " +
          quote(file("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(read_file(file("r.json")));
  EXPECT_EQ(result["path"].front(), nlohmann::json::array({0.1, 0.05}));
  EXPECT_EQ(result["path"].back(), nlohmann::json::array({0.9, 0.95}));
  // The clearance is the path's distance to the obstacles minus the new robot radius.
  homotopath::Problem problem = homotopath::io::read_map(kSmallMap).problem;
  problem.start = {0.1, 0.05};
  problem.goal = {0.9, 0.95};
  problem.robot_radius = 0.03;
  std::vector<homotopath::Vec2d> path;
  for (const auto& point : result["path"]) path.push_back({point[0], point[1]});
  EXPECT_TRUE(homotopath::independent::independently_valid(problem, path));
  const homotopath::PathCheck check = homotopath::check_path(problem, path);
  EXPECT_EQ(result["min_clearance"].get<double>(), check.min_clearance);
}

TEST_F(Cli, BadStartGoalOrRobotRadiusNamesTheOption) {
  const std::pair<std::string, std::string> cases[] = {
      {"--start 0.5 0.5", "--start: lies inside obstacle 0"},
      {"--goal 2 1", "--goal: lies outside the bounds"},
      {"--robot-radius -1", "--robot-radius: "},
      {"--robot-radius 0x1", "--robot-radius: expected a number"},
      {"--robot-radius ''", "--robot-radius: expected a number"},
      {"--start '' 0", "--start: expected a number"},
      {"--start 0 nan", "--start: expected a number"},
      {"--goal 1 1e301", "--goal: magnitude above 1e+300"},
      {"--start 0", "--start"},
  };
  for (const auto& [options, message] : cases) {
    const CliRun r = run("plan " + quote(kSmallMap) + " " + options);
    EXPECT_EQ(r.exit_code, 2) << options;
    EXPECT_TRUE(has(r.err, message)) << options << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << options;
  }
}

// ---- the library reads a map into what the CLI plans with --------------------------------

// indoor-room.json plans in paper mode (length 18.18); planning its problem with
// PlannerParameters{} (auto mode) gives another path (17.87).
TEST_F(Cli, LibraryAndCliPlanAMapWithAPlannerBlockAlike) {
  for (const std::string name : {"indoor-room", "paper-three-circles"}) {
    const std::string map_path = std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/" + name + ".json";
    const CliRun r = run("plan " + quote(map_path));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto result = nlohmann::json::parse(r.out);
    std::vector<homotopath::Vec2d> cli_path;
    for (const auto& point : result["path"]) cli_path.push_back({point[0], point[1]});

    const homotopath::io::MapFile map = homotopath::io::read_map(map_path);
    const homotopath::PlanResult library = homotopath::plan(map.problem, map.parameters);
    ASSERT_EQ(library.path.size(), cli_path.size()) << name;
    for (std::size_t i = 0; i < cli_path.size(); ++i) {
      EXPECT_EQ(library.path[i].x, cli_path[i].x) << name << " " << i;
      EXPECT_EQ(library.path[i].y, cli_path[i].y) << name << " " << i;
    }
    EXPECT_EQ(result["length"].get<double>(), library.length) << name;
    // The map's planner block matters: without it the path is another one.
    const homotopath::PlanResult defaults = homotopath::plan(map.problem, {});
    EXPECT_NE(defaults.length, library.length) << name;
  }
}

}  // namespace

// ---- occupancy grids -------------------------------------------------------------

// A 40 x 20 grid at 0.1 m: a wall across the middle with a door, written as a PGM and
// a map_server YAML in the test's directory.
class CliGrid : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    if (IsSkipped()) return;
    std::string pgm = "P5\n40 20\n255\n";
    for (int row = 0; row < 20; ++row)
      for (int col = 0; col < 40; ++col) {
        const bool wall = col >= 19 && col <= 20 && !(row >= 8 && row <= 12);
        const bool unknown = row == 0 && col < 4;  // the top-left corner of the image
        pgm += static_cast<char>(wall ? 0 : unknown ? 205 : 254);
      }
    write_file(file("room.pgm"), pgm);
    write_file(file("room.yaml"),
               "image: room.pgm\nresolution: 0.1\norigin: [10.0, 5.0, 0.0]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  }
  std::string yaml() const { return quote(file("room.yaml")); }
  // Start and goal on either side of the wall (world units).
  static std::string query() { return " --start 10.5 6 --goal 13.5 6 --robot-radius 0.15"; }
};

TEST_F(CliGrid, PlanOnAGridIsCheckedAgainstTheCells) {
  const CliRun r = run("plan " + yaml() + query() + " -o " + quote(file("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(read_file(file("r.json")));
  EXPECT_EQ(result["status"], "success");
  const auto& grid = result["grid"];
  EXPECT_EQ(grid["cells"], nlohmann::json::array({40, 20}));
  // The wall (2 x 15 cells) and the unknown corner (4 cells).
  EXPECT_EQ(grid["blocked_cells"], 34);
  EXPECT_EQ(grid["check"]["ok"], true);
  EXPECT_GT(grid["check"]["min_clearance"].get<double>(), 0);
  // The path goes through the door: image rows 8-12 are grid rows 7-11, y 5.7-6.2, so
  // where it crosses the wall (x 11.9-12.1) a disc of 0.15 keeps y within 5.85-6.05.
  int in_door = 0;
  for (const auto& p : result["path"]) {
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (x < 11.9 || x > 12.1) continue;
    ++in_door;
    EXPECT_GE(y, 5.85) << x;
    EXPECT_LE(y, 6.05) << x;
  }
  EXPECT_GT(in_door, 0) << read_file(file("r.json"));
}

TEST_F(CliGrid, ImportGridWritesAMapThatPlansWithAQuery) {
  CliRun r = run("import-grid " + yaml() + " -o " + quote(file("room.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "34 blocked in")) << r.err;
  const auto map = nlohmann::json::parse(read_file(file("room.json")));
  EXPECT_FALSE(map.contains("start"));
  // Without --start and --goal the map cannot be planned...
  r = run("plan " + quote(file("room.json")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "start")) << r.err;
  // ...with them it can, and the path passes the grid's own check too.
  r = run("plan " + quote(file("room.json")) + query() + " -o " + quote(file("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(read_file(file("r.json")));
  write_file(file("path.json"), result["path"].dump());
  r = run("validate " + quote(file("room.json")) + " " + quote(file("path.json")));
  EXPECT_EQ(r.exit_code, 2) << "validate needs the query: " << r.err;
}

TEST_F(CliGrid, UnknownCellsAreOccupiedUnlessToldOtherwise) {
  // A start in the unknown corner (top-left of the image: x 10.0-10.4, y 6.9-7.0).
  const std::string corner = " --start 10.1 6.95 --goal 13.5 6 --robot-radius 0";
  CliRun r = run("plan " + yaml() + corner);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "--start")) << r.err;
  r = run("plan " + yaml() + corner + " --unknown free");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(CliGrid, MinObstacleCellsRemovesSpeckleAndSaysSo) {
  // A lone occupied pixel in free space (not touching the edge).
  std::string pgm = read_file(file("room.pgm"));
  const std::size_t header = std::string("P5\n40 20\n255\n").size();
  pgm[header + 5 * 40 + 30] = 0;
  write_file(file("room.pgm"), pgm);
  CliRun r = run("plan " + yaml() + query() + " -o " + quote(file("a.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(file("a.json")))["grid"]["blocked_cells"], 35);
  r = run("plan " + yaml() + query() + " --min-obstacle-cells 2 -o " + quote(file("b.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto grid = nlohmann::json::parse(read_file(file("b.json")))["grid"];
  EXPECT_EQ(grid["removed_blobs"], 1);
  EXPECT_EQ(grid["removed_cells"], 1);
  EXPECT_EQ(grid["blocked_cells"], 34);
}

TEST_F(CliGrid, BadGridUsageExitsWithTwoAndNamesTheOption) {
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"plan " + yaml() + " --goal 13.5 6", "--start: required with an occupancy grid"},
      {"plan " + yaml() + query() + " --unknown maybe", "--unknown: expected free or occupied"},
      {"plan " + yaml() + query() + " --min-obstacle-cells -3", "--min-obstacle-cells"},
      {"plan " + yaml() + query() + " --min-obstacle-cells 2.5", "--min-obstacle-cells"},
      {"plan " + quote(kSmallMap) + " --unknown free", "--unknown: only for occupancy grids"},
      {"plan " + yaml() + " --start 12 5.3 --goal 13.5 6", "--start"},  // in the wall
      {"plan " + yaml() + " --start 1 1 --goal 13.5 6", "--start"},     // outside
      {"plan " + yaml() + " --start 10.5 6 --goal 13.5 6 --robot-radius -1", "robot"},
      {"import-grid " + yaml() + " --start 10.5 6", "--goal: give both"},
      {"import-grid " + quote(kSmallMap), "expected a map_server YAML"},
      {"plan " + quote(file("missing.yaml")) + query(), "missing.yaml"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_TRUE(has(r.err, c.expected)) << c.args << "\n" << r.err;
  }
}

TEST_F(CliGrid, ValidateChecksAPathAgainstTheCells) {
  CliRun r = run("plan " + yaml() + query() + " -o " + quote(file("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("validate " + yaml() + " " + quote(file("r.json")) + " --robot-radius 0.15");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "path valid against the grid's cells")) << r.out;
  // Straight through the wall (x 11.9-12.1, below the door).
  write_file(file("through.csv"), "10.5,5.3\n13.5,5.3\n");
  r = run("validate " + yaml() + " " + quote(file("through.csv")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has(r.err, "blocked cell")) << r.err;
  // Through the door, but a robot of 0.3 does not fit through its 0.5 m.
  write_file(file("door.csv"), "10.5,5.95\n13.5,5.95\n");
  EXPECT_EQ(run("validate " + yaml() + " " + quote(file("door.csv"))).exit_code, 0);
  EXPECT_EQ(
      run("validate " + yaml() + " " + quote(file("door.csv")) + " --robot-radius 0.3").exit_code,
      1);
  EXPECT_EQ(run("validate " + quote(kSmallMap) + " " + quote(file("door.csv")) + " --unknown free")
                .exit_code,
            2);
}

#ifdef HOMOTOPATH_HAVE_RENDER
TEST_F(CliGrid, PictureOfAGridPlan) {
  const CliRun r = run("plan " + yaml() + query() + " --png " + quote(file("p.png")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(file("p.png")));
}
#endif

TEST_F(Cli, ShippedGridsPlanTheirFirstQuery) {
  const auto queries = nlohmann::json::parse(
      read_file(std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/grids/queries.json"));
  const double radius = queries["robot_radius"].get<double>();
  for (const auto& [name, entries] : queries["maps"].items()) {
    const auto& q = entries[0];
    const CliRun r =
        run("plan " + quote(std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/grids/" + name) +
            " --start " + q["start"][0].dump() + " " + q["start"][1].dump() + " --goal " +
            q["goal"][0].dump() + " " + q["goal"][1].dump() + " --robot-radius " +
            std::to_string(radius) + " -o " + quote(file("r.json")));
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(nlohmann::json::parse(read_file(file("r.json")))["grid"]["check"]["ok"], true);
  }
}
