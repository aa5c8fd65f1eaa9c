// libFuzzer target for the grid readers: the first byte picks the reader (even: the
// map_server YAML metadata, odd: a PGM or PNG image), the rest is its input. Any byte
// string either reads or is rejected with MapError; nothing else may escape, crash or
// hang. An image that reads has as many pixels as its size says, and its occupancy
// values (every mode, negate or not) are one per pixel, within nav_msgs' range in
// trinary and scale modes.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "homotopath/io/grid_file.hpp"

namespace {

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "grid reader: %s\n", what);
  std::abort();
}

void check_values(const homotopath::io::GridImage& image) {
  using homotopath::io::GridImageMode;
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image.pixels.size() != pixels * image.channels) bug("pixel count differs from the size");
  for (const GridImageMode mode :
       {GridImageMode::trinary, GridImageMode::scale, GridImageMode::raw})
    for (const bool negate : {false, true}) {
      homotopath::io::GridMetadata m;
      m.mode = mode;
      m.negate = negate;
      const auto cells = homotopath::io::occupancy_values(image, m);
      if (cells.size() != pixels) bug("one occupancy value per pixel");
      if (mode == GridImageMode::raw) continue;
      for (const std::int8_t v : cells)
        if (v < -1 || v > 100) bug("occupancy value outside -1..100");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      const homotopath::io::GridMetadata m = homotopath::io::parse_grid_metadata(input, "<fuzz>");
      if (!(m.resolution > 0)) bug("accepted a resolution <= 0");
      if (!(m.free_thresh < m.occupied_thresh)) bug("accepted thresholds out of order");
      if (m.image.empty()) bug("accepted an empty image");
    } else {
      check_values(homotopath::io::parse_grid_image(input, "<fuzz>"));
    }
  } catch (const homotopath::io::MapError&) {
    // Rejected with a message: fine.
  }
  return 0;
}
