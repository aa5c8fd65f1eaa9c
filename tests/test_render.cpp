// Pictures: PNG and SVG files are written, well formed, and errors are reported.
#include <gtest/gtest.h>

#ifdef HOMOTOPATH_HAVE_RENDER

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

#include "homotopath/generators.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/render/render.hpp"

namespace {

namespace fs = std::filesystem;
using homotopath::Obstacle;
using homotopath::PlanResult;
using homotopath::Problem;
namespace render = homotopath::render;

/// A fresh directory per test, removed afterwards.
class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device seed;
    dir_ = fs::temp_directory_path() /
           ("homotopath_render_" + std::to_string(seed()) + "_" + std::to_string(seed()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

Problem small_problem() {
  Problem p;
  p.name = "render test";
  p.start = {0, 0};
  p.goal = {10, 6};
  p.robot_radius = 0.3;
  p.obstacles.push_back(Obstacle::circle({3.5, 2.5}, 1.2));
  p.obstacles.push_back(Obstacle::rectangle({7, 3.5}, {2.5, 1.2}, 30));
  return p;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

struct PngSize {
  std::uint32_t width = 0, height = 0;
};

/// Checks the signature and the IHDR chunk, which must come first, and returns its size.
PngSize png_size(const std::string& bytes) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  EXPECT_GE(bytes.size(), 33u);
  if (bytes.size() < 33) return {};
  EXPECT_EQ(bytes.substr(0, 8), signature);
  EXPECT_EQ(big_endian(bytes, 8), 13u);  // IHDR length
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  return {big_endian(bytes, 16), big_endian(bytes, 20)};
}

TEST_F(RenderTest, WritesPngAndSvgOfAPlan) {
  const Problem problem = small_problem();
  // The picture is wanted whether or not the plan succeeds.
  const PlanResult result = homotopath::plan(problem);
  render::RenderOptions options;
  options.width_px = 800;

  render::render_png(problem, &result, file("plan.png"), options);
  const PngSize size = png_size(read_all(file("plan.png")));
  EXPECT_EQ(size.width, 800u);
  // The map is 10 x 6: the plot is wider than tall, plus axes, legend and caption.
  EXPECT_GT(size.height, 800u * 6 / 10 * 0.8);
  EXPECT_LT(size.height, 800u);

  render::render_svg(problem, &result, file("plan.svg"), options);
  const std::string svg = read_all(file("plan.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST_F(RenderTest, WritesAMapWithoutAResult) {
  Problem problem = small_problem();
  problem.bounds = homotopath::Bounds{{-1, -1}, {11, 7}};
  render::render_png(problem, nullptr, file("map.png"));
  EXPECT_EQ(png_size(read_all(file("map.png"))).width, 900u);  // the default width
  render::render_svg(problem, nullptr, file("map.svg"));
  EXPECT_NE(read_all(file("map.svg")).find("<svg"), std::string::npos);
}

TEST_F(RenderTest, DrawsAFailedPlan) {
  const Problem problem = small_problem();
  homotopath::PlannerParameters parameters;
  parameters.max_steps = 3;  // stops early: a partial path
  const PlanResult result = homotopath::plan(problem, parameters);
  ASSERT_FALSE(result.success());
  render::render_png(problem, &result, file("failed.png"));
  EXPECT_GT(png_size(read_all(file("failed.png"))).height, 0u);
}

// How fast it draws is for a benchmark; this checks that a crowded map draws at all.
TEST_F(RenderTest, ManyCirclesRender) {
  homotopath::RandomCirclesOptions generator;
  generator.count = 250;
  const Problem problem = homotopath::random_circles(generator);
  const PlanResult result = homotopath::plan(problem);
  render::render_png(problem, &result, file("circles.png"));
  EXPECT_EQ(png_size(read_all(file("circles.png"))).width, 900u);
}

TEST_F(RenderTest, UnwritableFileThrowsNamingIt) {
  const Problem problem = small_problem();
  const std::string png = file("no-such-dir/plan.png"), svg = file("no-such-dir/plan.svg");
  for (const std::string& path : {png, svg}) {
    try {
      if (path == png)
        render::render_png(problem, nullptr, path);
      else
        render::render_svg(problem, nullptr, path);
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace

#else

TEST(Render, Disabled) {
  GTEST_SKIP() << "built without cairo";
}

#endif
