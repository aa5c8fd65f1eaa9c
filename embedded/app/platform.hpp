// What the firmware application needs from where it runs: the host build
// (host/host_main.cpp) or the MPS2 board (target/startup.cpp) provides these.
#pragma once

#include <cstddef>
#include <cstdint>

namespace homotopath::fw {

/// Writes one line of output; `text` has no newline.
void write_line(const char* text);

/// A free-running counter, and its period in nanoseconds; 0 when there is no clock.
std::uint32_t clock_ticks();
std::uint32_t clock_ns_per_tick();

/// Paints the free stack and returns its depth now; stack_used() then tells how deep
/// it has been since. Bytes from the top of the stack; 0 when unknown.
std::size_t stack_paint();
std::size_t stack_used();

/// Plans every built-in map and prints the results; 0 when all succeeded.
int run_application();

}  // namespace homotopath::fw
