// Occupancy-grid files as ROS's map_server writes them: a YAML file naming an image
// (PGM P5 or P2, or PNG), its resolution, origin and thresholds. The reader follows
// map_server's conventions: the image's first row is the top of the map, cell (0, 0)
// of the grid is its bottom-left pixel, and each pixel becomes a nav_msgs/OccupancyGrid
// value (-1 unknown, 0 free .. 100 occupied) by the file's mode and thresholds.
// Errors are MapError (map_file.hpp), naming the file and the field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"

namespace homotopath::io {

namespace limits {
/// Cells (pixels) of one grid image: 10^8, e.g. 10000 x 10000 cells, a 500 m square at
/// 5 cm. Larger images are refused before their pixels are read.
inline constexpr std::size_t max_grid_cells = 100000000;
/// Pixels along either side of a grid image.
inline constexpr int max_grid_side = 65536;
}  // namespace limits

/// How map_server turns a pixel into an occupancy value (its `mode` key).
enum class GridImageMode {
  trinary,  ///< occupied (100), free (0) or unknown (-1) by the thresholds
  scale,    ///< like trinary, but between the thresholds a value 1..99, and unknown only
            ///< where a pixel's alpha is 0
  raw,      ///< the pixel's value itself, 0..255 (as int8: values over 127 read negative)
};
const char* to_string(GridImageMode mode);

/// The keys of a map_server YAML file. `image`, `resolution` and `origin` are required;
/// the others default to the values map_server's map_saver writes.
struct GridMetadata {
  std::string image;       ///< as written in the file
  std::string image_path;  ///< `image` resolved against the YAML file's folder
  double resolution = 0;   ///< metres (world units) per cell, > 0
  /// The pose of the grid's bottom-left corner: x, y and yaw (radians, counter-clockwise).
  double origin_x = 0, origin_y = 0, origin_yaw = 0;
  bool negate = false;  ///< white is occupied and black free
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  GridImageMode mode = GridImageMode::trinary;
};

/// An image with 8 bits per channel, rows from the top: `channels` is 1 (grey), 2 (grey
/// and alpha), 3 (RGB) or 4 (RGBA).
struct GridImage {
  int width = 0, height = 0, channels = 1;
  std::vector<std::uint8_t> pixels;  ///< width * height * channels, row-major from the top
};

/// A grid read from a map_server YAML file: its metadata and the grid, whose cells are
/// the image's occupancy values with the rows flipped (nav_msgs/OccupancyGrid's layout,
/// occupancy_grid.hpp), resolution, origin and yaw from the metadata.
struct GridFile {
  GridMetadata metadata;
  OccupancyGrid grid;
};

/// Reads a map_server YAML file and its image; the grid passes validate_grid(). Unknown keys, a
/// missing or unreadable image, an image that is neither PGM nor PNG or beyond `limits`, thresholds
/// outside [0, 1] or out of order (free_thresh must be below occupied_thresh) and a resolution
/// <= 0 are errors. Throws MapError.
GridFile read_grid_file(const std::string& yaml_path);

/// The metadata alone; `image_path` is resolved but the image is not read.
GridMetadata read_grid_metadata(const std::string& yaml_path);
/// The same on YAML text in memory, `source` naming it in messages and `folder` the
/// folder that a relative `image` is resolved against.
GridMetadata parse_grid_metadata(const std::string& text, const std::string& source,
                                 const std::string& folder = ".");

/// Reads a PGM (P5 or P2, any maxval up to 65535, scaled to 8 bits) or PNG image (any
/// colour type; palettes expanded, 16-bit samples reduced to 8). Throws MapError.
GridImage read_grid_image(const std::string& path);
/// The same on bytes in memory (`source` names it in messages). Throws MapError.
GridImage parse_grid_image(const std::string& bytes, const std::string& source = "<image>");
/// A PGM image from bytes in memory (`source` names it in messages). Throws MapError.
GridImage parse_pgm(const std::string& bytes, const std::string& source = "<pgm>");

/// The occupancy values of an image by map_server's rules: the mean of the pixel's
/// channels (in trinary mode and without alpha all of them, else all but alpha),
/// inverted by `negate`; occupancy p = (255 - mean) / 255; p > occupied_thresh is 100,
/// p < free_thresh is 0, else -1 (trinary) or 1 + 98 (p - free) / (occupied - free)
/// (scale, where alpha is not 0). Rows are flipped: the result's row 0 is the image's
/// last row.
std::vector<std::int8_t> occupancy_values(const GridImage& image, const GridMetadata& metadata);

}  // namespace homotopath::io
