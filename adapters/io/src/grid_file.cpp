// map_server grid files: the YAML metadata (yaml-cpp), PGM images (read here) and PNG
// images (libpng), and map_server's rules from pixels to occupancy values.
#include "homotopath/io/grid_file.hpp"

#include <png.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

namespace homotopath::io {

namespace {

namespace fs = std::filesystem;

// A YAML file is a few lines; anything larger is not one.
constexpr std::size_t kMaxYamlBytes = 1 << 20;

std::string read_bytes(const std::string& path, const std::string& field, std::size_t limit,
                       const std::string& file_for_messages) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw MapError(file_for_messages, field, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw MapError(file_for_messages, field,
                   std::string("cannot open the file (") + std::strerror(errno) + ")");
  std::string bytes;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > limit)
      throw MapError(file_for_messages, field,
                     "is larger than " + std::to_string(limit) + " bytes");
  }
  if (in.bad()) throw MapError(file_for_messages, field, "cannot read the file");
  return bytes;
}

void check_image_size(long long width, long long height, const std::string& source) {
  if (width <= 0 || height <= 0)
    throw MapError(
        source, "",
        "the image has no pixels (" + std::to_string(width) + " x " + std::to_string(height) + ")");
  if (width > limits::max_grid_side || height > limits::max_grid_side ||
      static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height) >
          limits::max_grid_cells)
    throw MapError(source, "",
                   "the image is " + std::to_string(width) + " x " + std::to_string(height) +
                       " pixels, beyond the limit of " + std::to_string(limits::max_grid_cells) +
                       " cells (" + std::to_string(limits::max_grid_side) + " a side)");
}

// ---- PGM ---------------------------------------------------------------------

// Reads the header's fields: whitespace and '#' comments between them.
class PgmHeader {
 public:
  PgmHeader(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  long long number(const char* what) {
    skip_space_and_comments();
    if (at_ >= bytes_.size() || !std::isdigit(static_cast<unsigned char>(bytes_[at_])))
      throw MapError(source_, "", std::string("PGM header: expected the ") + what);
    long long value = 0;
    while (at_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[at_]))) {
      value = value * 10 + (bytes_[at_++] - '0');
      if (value > 1000000000LL)
        throw MapError(source_, "", std::string("PGM header: ") + what + " too large");
    }
    return value;
  }
  // After maxval: exactly one whitespace byte, then the raster.
  std::size_t raster_start() {
    if (at_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[at_])))
      throw MapError(source_, "", "PGM header: expected whitespace after maxval");
    return at_ + 1;
  }
  std::size_t& position() { return at_; }

  void skip_space_and_comments() {
    while (at_ < bytes_.size()) {
      if (std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
        ++at_;
      } else if (bytes_[at_] == '#') {
        while (at_ < bytes_.size() && bytes_[at_] != '\n' && bytes_[at_] != '\r') ++at_;
      } else {
        break;
      }
    }
  }

 private:
  const std::string& bytes_;
  const std::string& source_;
  std::size_t at_ = 2;  // after the magic number
};

std::uint8_t to_8_bits(long long sample, long long maxval) {
  if (maxval == 255) return static_cast<std::uint8_t>(sample);
  return static_cast<std::uint8_t>((sample * 255 + maxval / 2) / maxval);
}

// ---- PNG ---------------------------------------------------------------------

GridImage parse_png(const std::string& bytes, const std::string& source) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw MapError(source, "", std::string("not a readable PNG image: ") + png.message);
  // png_image_free on every way out.
  struct Release {
    png_image* image;
    ~Release() { png_image_free(image); }
  } release{&png};
  check_image_size(png.width, png.height, source);
  GridImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  // The file's own channels (map_server averages what the file has), 8 bits each.
  const bool colour = png.format & PNG_FORMAT_FLAG_COLOR;
  const bool alpha = png.format & PNG_FORMAT_FLAG_ALPHA;
  png.format = (colour ? PNG_FORMAT_FLAG_COLOR : 0) | (alpha ? PNG_FORMAT_FLAG_ALPHA : 0);
  image.channels = (colour ? 3 : 1) + (alpha ? 1 : 0);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr))
    throw MapError(source, "", std::string("cannot decode the PNG image: ") + png.message);
  return image;
}

// ---- YAML --------------------------------------------------------------------

int line_of(const YAML::Node& node) {
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}
int column_of(const YAML::Node& node) {
  return node.Mark().column >= 0 ? node.Mark().column + 1 : 0;
}

double number_of(const YAML::Node& node, const std::string& field, const std::string& source) {
  if (!node.IsScalar())
    throw MapError(source, field, "must be a number", line_of(node), column_of(node));
  const std::optional<double> value = parse_decimal(node.Scalar());
  if (!value || !std::isfinite(*value))
    throw MapError(source, field, "must be a finite number (got '" + node.Scalar() + "')",
                   line_of(node), column_of(node));
  return *value;
}

bool flag_of(const YAML::Node& node, const std::string& field, const std::string& source) {
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    if (text == "0" || text == "false" || text == "False") return false;
    if (text == "1" || text == "true" || text == "True") return true;
  }
  throw MapError(source, field, "must be 0 or 1 (or false or true)", line_of(node),
                 column_of(node));
}

}  // namespace

const char* to_string(GridImageMode mode) {
  switch (mode) {
    case GridImageMode::trinary: return "trinary";
    case GridImageMode::scale: return "scale";
    case GridImageMode::raw: return "raw";
  }
  return "unknown";
}

GridImage parse_pgm(const std::string& bytes, const std::string& source) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2'))
    throw MapError(source, "", "not a PGM image (P5 or P2)");
  const bool binary = bytes[1] == '5';
  PgmHeader header(bytes, source);
  const long long width = header.number("width");
  const long long height = header.number("height");
  const long long maxval = header.number("maxval");
  if (maxval < 1 || maxval > 65535)
    throw MapError(source, "", "PGM maxval must be 1..65535 (got " + std::to_string(maxval) + ")");
  check_image_size(width, height, source);
  GridImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = 1;
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  // A raster too short for its header is refused before the pixels are allocated: one or
  // two bytes a sample in P5, a digit and a separator in P2 (the last needs none).
  const std::size_t start = binary ? header.raster_start() : header.position();
  const std::size_t sample_bytes = binary ? (maxval > 255 ? 2 : 1) : 2;
  const std::size_t raster_bytes = bytes.size() - std::min(start, bytes.size());
  if (raster_bytes + (binary ? 0 : 1) < count * sample_bytes)
    throw MapError(source, "",
                   "the PGM raster is shorter than " + std::to_string(width) + " x " +
                       std::to_string(height) + " pixels");
  image.pixels.resize(count);
  if (binary) {
    const auto* raster = reinterpret_cast<const unsigned char*>(bytes.data() + start);
    for (std::size_t i = 0; i < count; ++i) {
      const long long sample =
          sample_bytes == 2 ? (raster[2 * i] << 8) | raster[2 * i + 1] : raster[i];
      if (sample > maxval)
        throw MapError(source, "", "PGM pixel " + std::to_string(i) + " exceeds maxval");
      image.pixels[i] = to_8_bits(sample, maxval);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      header.skip_space_and_comments();
      if (header.position() >= bytes.size())
        throw MapError(
            source, "",
            "the PGM raster has " + std::to_string(i) + " of " + std::to_string(count) + " pixels");
      const long long sample = header.number("pixel value");
      if (sample > maxval)
        throw MapError(source, "", "PGM pixel " + std::to_string(i) + " exceeds maxval");
      image.pixels[i] = to_8_bits(sample, maxval);
    }
  }
  return image;
}

GridImage parse_grid_image(const std::string& bytes, const std::string& source) {
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0)
    return parse_png(bytes, source);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2'))
    return parse_pgm(bytes, source);
  throw MapError(source, "", "not a PGM (P5, P2) or PNG image");
}

GridImage read_grid_image(const std::string& path) {
  // A P2 PGM of the largest size takes two bytes a pixel or more, plus its header.
  const std::size_t limit = 8 * limits::max_grid_cells + 4096;
  return parse_grid_image(read_bytes(path, "", limit, path), path);
}

GridMetadata parse_grid_metadata(const std::string& text, const std::string& source,
                                 const std::string& folder) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw MapError(source, "", "YAML syntax: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                   e.mark.column >= 0 ? e.mark.column + 1 : 0);
  }
  if (!root.IsMap()) throw MapError(source, "", "must be a YAML mapping of map_server's keys");
  GridMetadata m;
  bool has_image = false, has_resolution = false, has_origin = false;
  for (const auto& entry : root) {
    if (!entry.first.IsScalar()) throw MapError(source, "", "keys must be plain names");
    const std::string key = entry.first.Scalar();
    const YAML::Node& value = entry.second;
    if (key == "image") {
      if (!value.IsScalar() || value.Scalar().empty())
        throw MapError(source, key, "must name an image file", line_of(value), column_of(value));
      m.image = value.Scalar();
      has_image = true;
    } else if (key == "resolution") {
      m.resolution = number_of(value, key, source);
      if (!(m.resolution > 0))
        throw MapError(source, key, "must be > 0 (got " + short_number(m.resolution) + ")",
                       line_of(value), column_of(value));
      has_resolution = true;
    } else if (key == "origin") {
      if (!value.IsSequence() || value.size() != 3)
        throw MapError(source, key, "must be [x, y, yaw]", line_of(value), column_of(value));
      m.origin_x = number_of(value[0], "origin[0]", source);
      m.origin_y = number_of(value[1], "origin[1]", source);
      m.origin_yaw = number_of(value[2], "origin[2]", source);
      if (std::fabs(m.origin_x) > limits::max_coordinate ||
          std::fabs(m.origin_y) > limits::max_coordinate)
        throw MapError(source, key, "is beyond the supported range", line_of(value),
                       column_of(value));
      has_origin = true;
    } else if (key == "negate") {
      m.negate = flag_of(value, key, source);
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      const double t = number_of(value, key, source);
      if (t < 0 || t > 1)
        throw MapError(source, key, "must be in [0, 1] (got " + short_number(t) + ")",
                       line_of(value), column_of(value));
      (key == "occupied_thresh" ? m.occupied_thresh : m.free_thresh) = t;
    } else if (key == "mode") {
      const std::string mode = value.IsScalar() ? value.Scalar() : "";
      if (mode == "trinary")
        m.mode = GridImageMode::trinary;
      else if (mode == "scale")
        m.mode = GridImageMode::scale;
      else if (mode == "raw")
        m.mode = GridImageMode::raw;
      else
        throw MapError(source, key, "must be trinary, scale or raw", line_of(value),
                       column_of(value));
    } else {
      throw MapError(source, key,
                     "unknown key (known: image, resolution, origin, negate, occupied_thresh, "
                     "free_thresh, mode)",
                     line_of(entry.first), column_of(entry.first));
    }
  }
  if (!has_image) throw MapError(source, "image", "is required");
  if (!has_resolution) throw MapError(source, "resolution", "is required");
  if (!has_origin) throw MapError(source, "origin", "is required");
  if (!(m.free_thresh < m.occupied_thresh))
    throw MapError(source, "free_thresh",
                   "must be below occupied_thresh (" + short_number(m.free_thresh) +
                       " >= " + short_number(m.occupied_thresh) + ")");
  const fs::path image(m.image);
  m.image_path = image.is_absolute() ? image.string() : (fs::path(folder) / image).string();
  return m;
}

GridMetadata read_grid_metadata(const std::string& yaml_path) {
  const std::string text = read_bytes(yaml_path, "", kMaxYamlBytes, yaml_path);
  const fs::path folder = fs::path(yaml_path).parent_path();
  return parse_grid_metadata(text, yaml_path, folder.empty() ? "." : folder.string());
}

std::vector<std::int8_t> occupancy_values(const GridImage& image, const GridMetadata& metadata) {
  const int n = image.channels;
  const bool has_alpha = n == 2 || n == 4;
  // map_server averages every channel in trinary mode, and all but alpha otherwise.
  const int averaged = metadata.mode == GridImageMode::trinary || !has_alpha ? n : n - 1;
  const double occupied = metadata.occupied_thresh, free = metadata.free_thresh;
  std::vector<std::int8_t> cells(static_cast<std::size_t>(image.width) * image.height);
  for (int row = 0; row < image.height; ++row) {
    // The image's first row is the top of the map, the grid's row 0 its bottom.
    std::int8_t* out =
        cells.data() + static_cast<std::size_t>(image.height - 1 - row) * image.width;
    const std::uint8_t* in = image.pixels.data() + static_cast<std::size_t>(row) * image.width * n;
    for (int col = 0; col < image.width; ++col, in += n) {
      int sum = 0;
      for (int c = 0; c < averaged; ++c) sum += in[c];
      double mean = static_cast<double>(sum) / averaged;
      if (metadata.negate) mean = 255 - mean;
      if (metadata.mode == GridImageMode::raw) {
        out[col] = static_cast<std::int8_t>(static_cast<int>(mean));
        continue;
      }
      const double p = (255 - mean) / 255;
      const bool transparent = has_alpha && in[n - 1] == 0;
      if (p > occupied)
        out[col] = 100;
      else if (p < free)
        out[col] = 0;
      else if (metadata.mode == GridImageMode::trinary || transparent)
        out[col] = -1;
      else
        out[col] = static_cast<std::int8_t>(1 + 98 * (p - free) / (occupied - free));
    }
  }
  return cells;
}

GridFile read_grid_file(const std::string& yaml_path) {
  GridFile file;
  file.metadata = read_grid_metadata(yaml_path);
  GridImage image;
  try {
    image = read_grid_image(file.metadata.image_path);
  } catch (const MapError& e) {
    // The image's own message, under the YAML file's field that named it.
    throw MapError(yaml_path, "image", e.what());
  }
  OccupancyGrid& grid = file.grid;
  grid.width = image.width;
  grid.height = image.height;
  grid.resolution = file.metadata.resolution;
  grid.origin = {file.metadata.origin_x, file.metadata.origin_y};
  grid.yaw = file.metadata.origin_yaw;
  grid.cells = occupancy_values(image, file.metadata);
  if (file.metadata.mode == GridImageMode::raw)
    // Raw values are the image's bytes, not occupancies: the planner cannot read them.
    throw MapError(yaml_path, "mode",
                   "raw images hold pixel values, not occupancies; use trinary or scale to plan");
  try {
    validate_grid(grid);
  } catch (const InvalidInput& e) {
    throw MapError(yaml_path, e.field(), message_without_field(e));
  }
  return file;
}

}  // namespace homotopath::io
