// The native side of the speed comparison: the page's hp_plan() compiled for the host,
// run on a map file the same way the page runs it. Prints hp_plan()'s JSON answer.
//   homotopath-web-native MAP.json [REPEAT] [OVERRIDES_JSON]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "web_api.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: homotopath-web-native MAP.json [REPEAT] [OVERRIDES_JSON]\n";
    return 2;
  }
  std::ifstream file(argv[1], std::ios::binary);
  if (!file) {
    std::cerr << "homotopath-web-native: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::ostringstream text;
  text << file.rdbuf();
  const int repeat = argc >= 3 ? std::atoi(argv[2]) : 1;
  const char* overrides = argc >= 4 ? argv[3] : "";
  std::cout << hp_plan(text.str().c_str(), argv[1], overrides, repeat) << "\n";
  return 0;
}
