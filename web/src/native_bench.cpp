// The native side of the speed comparison (web/bench.mjs): the page's hp_plan() compiled
// for the host and called the way the page calls it, one plan per call.
//   homotopath-web-native MAP.json [CALLS [WARM [OVERRIDES_JSON]]]
// makes WARM calls, then CALLS timed ones, and prints
//   {"plan_ms": [PlanStats::time_ms of each], "call_ms": [each whole call], "answer": the last}
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "web_api.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 5) {
    std::cerr << "usage: homotopath-web-native MAP.json [CALLS [WARM [OVERRIDES_JSON]]]\n";
    return 2;
  }
  std::ifstream file(argv[1], std::ios::binary);
  if (!file) {
    std::cerr << "homotopath-web-native: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::ostringstream text_stream;
  text_stream << file.rdbuf();
  const std::string text = text_stream.str();
  const int calls = argc >= 3 ? std::atoi(argv[2]) : 1;
  const int warm = argc >= 4 ? std::atoi(argv[3]) : 0;
  const char* overrides = argc >= 5 ? argv[4] : "";

  for (int i = 0; i < warm; ++i) hp_plan(text.c_str(), argv[1], overrides, 1);
  std::string plan_ms, call_ms, answer;
  for (int i = 0; i < calls; ++i) {
    const auto begin = std::chrono::steady_clock::now();
    answer = hp_plan(text.c_str(), argv[1], overrides, 1);
    const std::chrono::duration<double, std::milli> call = std::chrono::steady_clock::now() - begin;
    // The answer's "runs_ms":[x] holds this call's plan time.
    const std::size_t at = answer.find("\"runs_ms\":[");
    const std::string plan =
        at == std::string::npos ? "null" : answer.substr(at + 11, answer.find(']', at) - at - 11);
    plan_ms += (i ? "," : "") + plan;
    call_ms += (i ? "," : "") + std::to_string(call.count());
  }
  std::cout << "{\"plan_ms\":[" << plan_ms << "],\"call_ms\":[" << call_ms
            << "],\"answer\":" << (answer.empty() ? "null" : answer) << "}\n";
  return 0;
}
