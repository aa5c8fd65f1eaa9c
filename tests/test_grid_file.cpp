// map_server grid files: YAML metadata, PGM and PNG images, and the occupancy values
// map_server gives each pixel.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "homotopath/io/grid_file.hpp"

namespace {

namespace fs = std::filesystem;
using homotopath::io::GridFile;
using homotopath::io::GridImage;
using homotopath::io::GridImageMode;
using homotopath::io::GridMetadata;
using homotopath::io::MapError;

// A folder of its own per test, removed at the end.
class GridFolder {
 public:
  GridFolder() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("homotopath-grid-" + std::to_string(::getpid()) + "-" +
                                         info->test_suite_name() + "-" + info->name());
    fs::create_directories(path_);
  }
  ~GridFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
    return file.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string p5(int width, int height, const std::vector<int>& pixels, int maxval = 255) {
  std::string bytes = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n" +
                      std::to_string(maxval) + "\n";
  for (int v : pixels) {
    if (maxval > 255) bytes += static_cast<char>(v >> 8);
    bytes += static_cast<char>(v & 0xff);
  }
  return bytes;
}

std::string yaml_for(const std::string& image, const std::string& extra = "") {
  return "image: " + image + "\nresolution: 0.05\norigin: [1.5, -2.0, 0.0]\n" + extra;
}

// A PNG of the given channels (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA) written by libpng.
std::string write_png(const GridFolder& folder, const std::string& name, int width, int height,
                      int channels, const std::vector<std::uint8_t>& pixels) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(width);
  png.height = static_cast<png_uint_32>(height);
  png.format = (channels >= 3 ? PNG_FORMAT_FLAG_COLOR : 0) |
               (channels == 2 || channels == 4 ? PNG_FORMAT_FLAG_ALPHA : 0);
  const std::string path = folder.path(name);
  EXPECT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, pixels.data(), 0, nullptr))
      << png.message;
  return path;
}

TEST(GridFile, PgmRowsAreFlippedAndThresholdsFollowMapServer) {
  const GridFolder folder;
  // Occupancy p = (255 - v) / 255. Top row: black (p = 1, occupied), white (p = 0, free),
  // 128 (p = 0.498, unknown); bottom row: 89 (p = 0.651, just above 0.65: occupied), 206
  // (p = 0.192, just below 0.196: free), 90 (p = 0.647, just below 0.65: unknown).
  folder.write("room.pgm", p5(3, 2, {0, 255, 128, 89, 206, 90}));
  const std::string yaml = folder.write("room.yaml", yaml_for("room.pgm"));
  const GridFile grid = homotopath::io::read_grid_file(yaml);
  ASSERT_EQ(grid.grid.width, 3);
  ASSERT_EQ(grid.grid.height, 2);
  // Row 0 of the grid is the image's bottom row.
  EXPECT_EQ(grid.grid.cells, (std::vector<std::int8_t>{100, 0, -1, 100, 0, -1}));
  EXPECT_EQ(grid.grid.origin.x, 1.5);
  EXPECT_EQ(grid.grid.resolution, 0.05);
  EXPECT_EQ(grid.metadata.origin_x, 1.5);
  EXPECT_EQ(grid.metadata.origin_y, -2.0);
  EXPECT_EQ(grid.metadata.resolution, 0.05);
  EXPECT_EQ(grid.metadata.mode, GridImageMode::trinary);
  EXPECT_EQ(fs::path(grid.metadata.image_path), fs::path(folder.path("room.pgm")));
}

TEST(GridFile, ImageIsResolvedAgainstTheYamlFolderNotTheWorkingDirectory) {
  const GridFolder folder;
  folder.write("maps/images/a.pgm", p5(1, 1, {0}));
  const std::string yaml = folder.write("maps/a.yaml", yaml_for("images/a.pgm"));
  EXPECT_EQ(homotopath::io::read_grid_file(yaml).grid.cells, std::vector<std::int8_t>{100});
}

TEST(GridFile, NegateSwapsBlackAndWhite) {
  const GridFolder folder;
  folder.write("n.pgm", p5(2, 1, {0, 255}));
  const std::string yaml = folder.write("n.yaml", yaml_for("n.pgm", "negate: 1\n"));
  EXPECT_EQ(homotopath::io::read_grid_file(yaml).grid.cells, (std::vector<std::int8_t>{0, 100}));
}

TEST(GridFile, ScaleAndRawModes) {
  GridImage image;
  image.width = 4;
  image.height = 1;
  image.pixels = {0, 255, 128, 150};
  GridMetadata m;
  m.occupied_thresh = 0.65;
  m.free_thresh = 0.196;
  m.mode = GridImageMode::scale;
  // 128: p = 0.498, 1 + 98 (0.498 - 0.196) / (0.65 - 0.196) = 66.2 -> 66;
  // 150: p = 0.4118 -> 1 + 98 * 0.2158 / 0.454 = 47.6 -> 47.
  EXPECT_EQ(homotopath::io::occupancy_values(image, m), (std::vector<std::int8_t>{100, 0, 66, 47}));
  m.mode = GridImageMode::raw;
  // Raw: the byte itself, as nav_msgs' int8 holds it.
  EXPECT_EQ(homotopath::io::occupancy_values(image, m),
            (std::vector<std::int8_t>{0, -1, -128, -106}));
}

TEST(GridFile, AsciiPgmWithCommentsAndAnotherMaxval) {
  const GridFolder folder;
  folder.write("a.pgm", "P2\n# made by hand\n2 2 # size\n15\n0 15\n# between rows\n15 0\n");
  const GridImage image = homotopath::io::read_grid_image(folder.path("a.pgm"));
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{0, 255, 255, 0}));
}

TEST(GridFile, SixteenBitPgm) {
  const GridFolder folder;
  folder.write("w.pgm", p5(2, 1, {0, 65535}, 65535));
  const GridImage image = homotopath::io::read_grid_image(folder.path("w.pgm"));
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{0, 255}));
}

TEST(GridFile, PngOfEveryChannelCount) {
  const GridFolder folder;
  GridMetadata m;
  // Grey.
  {
    const GridImage image =
        homotopath::io::read_grid_image(write_png(folder, "g.png", 2, 2, 1, {0, 255, 255, 128}));
    EXPECT_EQ(image.channels, 1);
    EXPECT_EQ(homotopath::io::occupancy_values(image, m),
              (std::vector<std::int8_t>{0, -1, 100, 0}));
  }
  // RGB: the mean of the three channels.
  {
    const GridImage image = homotopath::io::read_grid_image(
        write_png(folder, "c.png", 2, 1, 3, {0, 0, 0, 255, 255, 60}));
    EXPECT_EQ(image.channels, 3);
    // (255 + 255 + 60) / 3 = 190, p = 0.255: unknown in trinary mode.
    EXPECT_EQ(homotopath::io::occupancy_values(image, m), (std::vector<std::int8_t>{100, -1}));
  }
  // Grey + alpha: trinary averages alpha in (as map_server does); scale leaves it out and
  // reads alpha 0 between the thresholds as unknown.
  {
    const GridImage image = homotopath::io::read_grid_image(
        write_png(folder, "ga.png", 3, 1, 2, {255, 255, 128, 0, 128, 255}));
    EXPECT_EQ(image.channels, 2);
    // (128 + 0) / 2 = 64: p = 0.749, occupied; (128 + 255) / 2: p = 0.249, unknown.
    EXPECT_EQ(homotopath::io::occupancy_values(image, m), (std::vector<std::int8_t>{0, 100, -1}));
    m.mode = GridImageMode::scale;
    EXPECT_EQ(homotopath::io::occupancy_values(image, m), (std::vector<std::int8_t>{0, -1, 66}));
  }
}

// ---- bad input: each error names the file and the field ----------------------

std::string error_of(const std::string& yaml_path) {
  try {
    homotopath::io::read_grid_file(yaml_path);
  } catch (const MapError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GridFileErrors, BadYamlNamesTheField) {
  const GridFolder folder;
  folder.write("ok.pgm", p5(1, 1, {0}));
  struct Case {
    std::string yaml, expected;
  };
  const std::vector<Case> cases = {
      {yaml_for("ok.pgm", "colour: blue\n"), "colour: unknown key"},
      {"resolution: 0.05\norigin: [0, 0, 0]\n", "image: is required"},
      {"image: ok.pgm\norigin: [0, 0, 0]\n", "resolution: is required"},
      {"image: ok.pgm\nresolution: 0.05\n", "origin: is required"},
      {"image: ok.pgm\nresolution: 0\norigin: [0, 0, 0]\n", "resolution: must be > 0"},
      {"image: ok.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "resolution: must be > 0"},
      {"image: ok.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", "resolution: must be a finite"},
      {"image: ok.pgm\nresolution: 0.05\norigin: [0, 0]\n", "origin: must be [x, y, yaw]"},
      {"image: ok.pgm\nresolution: 0.05\norigin: [0, zero, 0]\n", "origin[1]: must be a finite"},
      {yaml_for("ok.pgm", "occupied_thresh: 1.5\n"), "occupied_thresh: must be in [0, 1]"},
      {yaml_for("ok.pgm", "free_thresh: -0.1\n"), "free_thresh: must be in [0, 1]"},
      {yaml_for("ok.pgm", "free_thresh: 0.7\n"), "free_thresh: must be below occupied_thresh"},
      {yaml_for("ok.pgm", "negate: 2\n"), "negate: must be 0 or 1"},
      {yaml_for("ok.pgm", "mode: fuzzy\n"), "mode: must be trinary, scale or raw"},
      {"image: [ok.pgm\n", "YAML syntax"},
      {"- a\n- b\n", "must be a YAML mapping"},
      {yaml_for("missing.pgm"), "missing.pgm: cannot open the file"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string yaml = folder.write("case" + std::to_string(i) + ".yaml", cases[i].yaml);
    const std::string what = error_of(yaml);
    EXPECT_NE(what.find(cases[i].expected), std::string::npos)
        << "case " << i << ": " << cases[i].yaml << "\ngave: " << what;
    EXPECT_EQ(what.rfind(yaml, 0), 0u) << "the message names the file: " << what;
  }
}

TEST(GridFileErrors, BadImagesAreRefused) {
  const GridFolder folder;
  struct Case {
    std::string image, expected;
  };
  const std::vector<Case> cases = {
      {"GIF89a....", "not a PGM (P5, P2) or PNG image"},
      {"", "not a PGM (P5, P2) or PNG image"},
      {"P5\n2 2\n255\nab", "raster is shorter"},
      {"P5\n2 2\n0\nabcd", "maxval must be 1..65535"},
      {"P5\n0 2\n255\n", "has no pixels"},
      {"P5\n70000 1\n255\n", "beyond the limit"},
      {"P5\n20000 20000\n255\n", "beyond the limit"},
      {"P2\n2 1\n7\n3 9\n", "exceeds maxval"},
      {"P2\n2 2\n7\n3 1 2\n", "raster has 3 of 4 pixels"},
      {"P5\nx 2\n255\n", "expected the width"},
      {std::string("\x89PNG\r\n\x1a\n", 8) + "garbage", "not a readable PNG"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string name = "bad" + std::to_string(i) + ".img";
    folder.write(name, cases[i].image);
    const std::string yaml = folder.write("bad" + std::to_string(i) + ".yaml", yaml_for(name));
    const std::string what = error_of(yaml);
    EXPECT_NE(what.find(cases[i].expected), std::string::npos) << "case " << i << ": " << what;
    EXPECT_NE(what.find("image: "), std::string::npos) << what;
  }
}

TEST(GridFileErrors, ADirectoryIsNotAnImage) {
  const GridFolder folder;
  fs::create_directories(folder.path("dir.pgm"));
  const std::string yaml = folder.write("d.yaml", yaml_for("dir.pgm"));
  EXPECT_NE(error_of(yaml).find("is a directory"), std::string::npos) << error_of(yaml);
}

}  // namespace
