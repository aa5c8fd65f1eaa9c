// libFuzzer target for the map parser: any byte string either parses into a
// valid map or is rejected with MapError. Nothing else may escape, crash or hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "homotopath/io/map_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const homotopath::io::MapFile map = homotopath::io::parse_map(text, "<fuzz>");
    // A parsed map must survive a round trip through the writer.
    const homotopath::io::MapFile again = homotopath::io::parse_map(
        homotopath::io::map_to_json(map.problem, &map.parameters), "<again>");
    if (again.problem.obstacles.size() != map.problem.obstacles.size()) __builtin_trap();
  } catch (const homotopath::io::MapError&) {
  }
  return 0;
}
