// printf("%.*g") for doubles without the C library: newlib's printf converts
// floating point with a heap-allocating dtoa, and the firmware has no heap.
// The conversion is exact (a fixed-size big integer), so the firmware and the
// host build print the same text for the same bits.
#pragma once

#include <cstddef>

namespace homotopath::fw {

/// Writes `value` as printf("%.*g", precision, value) does with glibc
/// (round-half-even on the exact decimal expansion; "inf", "nan"), 1 <= precision <= 40.
/// Returns the length written, excluding the terminating NUL; `out` needs
/// precision + 10 bytes.
std::size_t format_g(double value, int precision, char* out);

}  // namespace homotopath::fw
