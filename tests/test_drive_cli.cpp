// `homotopath drive`, run as a process: the room and a grid driven in both modes, the
// trajectory file, the figures printed, the picture, and the exit codes (0 reached, 1 no
// path, 2 bad input naming the option, 3 the drive failed).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifdef HOMOTOPATH_CLI
namespace {

const std::string kTool = HOMOTOPATH_CLI;
const std::string kMaps = std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/";

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class DriveCli : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (std::filesystem::temp_directory_path() /
            ("homotopath-drive-cli-" + std::to_string(::getpid()) + "-" + info->name()))
               .string();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // `homotopath drive ARGS` (ARGS shell-quoted by the caller where needed).
  Outcome drive(const std::string& args) const {
    const std::string command = "'" + kTool + "' drive " + args + " >'" + path("out") + "' 2>'" +
                                path("err") + "' </dev/null";
    const int status = std::system(command.c_str());
    Outcome o;
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.out = slurp(path("out"));
    o.err = slurp(path("err"));
    return o;
  }

 private:
  std::string dir_;
};

// The rows of a trajectory CSV: t, x, y, theta, v, omega.
std::vector<std::vector<double>> csv_rows(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST_F(DriveCli, IndoorRoomRotateWritesTheTrajectoryAndFigures) {
  const Outcome o =
      drive("'" + kMaps + "indoor-room.json' --robot p3dx -o '" + path("t.csv") + "'");
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  for (const char* figure :
       {"time to goal: ", "max cross-track error: ", "min clearance of the driven trajectory: ",
        "largest curvature: ", "reached: yes", "mode rotate"})
    EXPECT_NE(o.out.find(figure), std::string::npos) << figure << "\n" << o.out;
  std::string header;
  const auto rows = csv_rows(slurp(path("t.csv")), &header);
  EXPECT_EQ(header, "t,x,y,theta,v,omega");
  ASSERT_GT(rows.size(), 100u);
  EXPECT_EQ(rows.front()[0], 0);
  EXPECT_EQ(rows.front()[1], 6);  // A = (6, 2)
  EXPECT_EQ(rows.front()[2], 2);
  EXPECT_LE(std::hypot(rows.back()[1] - 19, rows.back()[2] - 13), 0.1);  // B = (19, 13)
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 6u);
    EXPECT_LE(std::abs(row[4]), 1.2 + 1e-12);
  }
}

TEST_F(DriveCli, FieldSmoothWithAPicture) {
  const Outcome o =
      drive("'" + kMaps + "field-200-20m.json' --mode smooth --simulator kinematic -o '" +
            path("t.csv") + "' --png '" + path("drive.png") + "'");
#ifdef HOMOTOPATH_HAVE_RENDER
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  EXPECT_GT(std::filesystem::file_size(path("drive.png")), 10000u);
  EXPECT_EQ(slurp(path("drive.png")).substr(1, 3), "PNG");
#else
  EXPECT_EQ(o.code, 2);
#endif
  EXPECT_NE(o.out.find("mode smooth, simulator kinematic"), std::string::npos) << o.out;
}

TEST_F(DriveCli, OfficeGridQueryInBothModes) {
  for (const char* mode : {"rotate", "smooth"}) {
    const Outcome o = drive("'" + kMaps + "grids/office.yaml' --start -15.975 -17.475 --goal " +
                            "16.025 17.525 --mode " + mode + " -o '" + path("t.csv") + "'");
    EXPECT_EQ(o.code, 0) << mode << ": " << o.err << o.out;
    EXPECT_NE(o.out.find("reached: yes"), std::string::npos) << o.out;
  }
}

TEST_F(DriveCli, BadInputIsExitTwoNamingTheOption) {
  const std::string room = "'" + kMaps + "indoor-room.json' ";
  const std::string out = " -o '" + path("t.csv") + "'";
  const struct {
    std::string args, named;
  } cases[] = {
      {room + "--mode fly" + out, "--mode"},
      {room + "--robot r2d2" + out, "--robot"},
      {room + "--dt 0" + out, "--dt"},
      {room + "--timeout -1" + out, "--timeout"},
      {room + "--noise nan" + out, "--noise"},
      {room + "--seed -3" + out, "--seed"},
      {room + "--simulator gazebo" + out, "--simulator"},
      {room + "--robot-radius -0.1" + out, "--robot-radius"},
      {room + "-o '" + path("t.txt") + "'", "--output"},
      {room + "--start 6 2", "--output"},  // -o is required
      {"'" + kMaps + "grids/office.yaml'" + out, "--start"},
      {room + "--start 100 100" + out, "start"},
  };
  for (const auto& c : cases) {
    const Outcome o = drive(c.args);
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.err;
    EXPECT_NE(o.err.find(c.named), std::string::npos) << c.args << "\n" << o.err;
    EXPECT_FALSE(std::filesystem::exists(path("t.csv"))) << c.args;
  }
}

TEST_F(DriveCli, NoPathIsExitOneAndAShortTimeoutExitThree) {
  // A wall across the whole room: no path.
  std::ofstream(path("walled.json")) << R"({"start": [1, 5], "goal": [9, 5], "robot_radius": 0.25,
             "bounds": {"min": [0, 0], "max": [10, 10]},
             "obstacles": [{"type": "rectangle", "center": [5, 5], "size": [0.4, 12]}]})";
  const Outcome none = drive("'" + path("walled.json") + "' -o '" + path("t.csv") + "'");
  EXPECT_EQ(none.code, 1) << none.err << none.out;
  EXPECT_FALSE(std::filesystem::exists(path("t.csv")));
  // Ten simulated seconds are not enough for the room.
  const Outcome short_drive =
      drive("'" + kMaps + "indoor-room.json' --timeout 10 -o '" + path("t.csv") + "'");
  EXPECT_EQ(short_drive.code, 3) << short_drive.err << short_drive.out;
  EXPECT_NE(short_drive.out.find("reached: no"), std::string::npos) << short_drive.out;
  EXPECT_TRUE(std::filesystem::exists(path("t.csv")));  // the trajectory so far
}

TEST_F(DriveCli, HelpDocumentsTheExitCodes) {
  const Outcome o = drive("--help");
  EXPECT_EQ(o.code, 0);
  EXPECT_NE(o.out.find("3  the drive did not reach the goal"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("--mode"), std::string::npos);
}

}  // namespace
#endif
