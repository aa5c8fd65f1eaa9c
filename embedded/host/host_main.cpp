// The host build of the firmware application: same plans, same lines, on stdout.
#include <cstdio>

#include "platform.hpp"

namespace homotopath::fw {

void write_line(const char* text) {
  std::puts(text);
}

// The host has no instruction-accurate clock: the '#' measurement lines are not printed.
std::uint32_t clock_ticks() {
  return 0;
}
std::uint32_t clock_ns_per_tick() {
  return 0;
}
std::size_t stack_paint() {
  return 0;
}
std::size_t stack_used() {
  return 0;
}

}  // namespace homotopath::fw

int main() {
  return homotopath::fw::run_application();
}
