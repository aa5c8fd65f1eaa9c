// Internal: numbers in error messages and check verdicts, in six significant digits
// ("%.6g"), the same everywhere in the library (io::short_number writes them alike).
#pragma once

#include <cstdio>
#include <string>

namespace homotopath::detail {

inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace homotopath::detail
