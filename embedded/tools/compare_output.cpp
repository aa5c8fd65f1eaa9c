// Compares the firmware's output with the host build's, line by line:
//   homotopath_fw_compare EXPECTED ACTUAL --rel R --abs A [--skip KEY]...
// Lines starting with '#' (target-only measurements) are ignored. Every other
// line must have the same key and tokens; numbers must satisfy
// |a - b| <= A + R * max(|a|, |b|), other tokens must be equal. Values of a
// skipped key are not compared (the key and the line count still are).
// Exit code 0 when the outputs agree, 1 when not, 2 on usage errors.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> read_lines(const char* path, bool& ok) {
  std::ifstream in(path);
  ok = static_cast<bool>(in);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool parse_number(const std::string& s, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: homotopath_fw_compare EXPECTED ACTUAL --rel R --abs A [--skip KEY]...\n";
    return 2;
  }
  double rel = 0, abs_tol = 0;
  std::vector<std::string> skip;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--rel") {
      rel = std::atof(argv[i + 1]);
    } else if (flag == "--abs") {
      abs_tol = std::atof(argv[i + 1]);
    } else if (flag == "--skip") {
      skip.push_back(argv[i + 1]);
    } else {
      std::cerr << "homotopath_fw_compare: unknown option " << flag << "\n";
      return 2;
    }
  }
  bool ok_expected = false, ok_actual = false;
  const std::vector<std::string> expected = read_lines(argv[1], ok_expected);
  const std::vector<std::string> actual = read_lines(argv[2], ok_actual);
  if (!ok_expected || !ok_actual) {
    std::cerr << "homotopath_fw_compare: cannot read " << (ok_expected ? argv[2] : argv[1]) << "\n";
    return 2;
  }

  int mismatches = 0;
  double max_abs = 0, max_rel = 0;
  const auto report = [&](std::size_t line, const std::string& why) {
    if (++mismatches <= 10)
      std::cerr << "line " << line + 1 << ": " << why << "\n  expected: " << expected[line]
                << "\n  actual:   " << actual[line] << "\n";
  };
  if (expected.size() != actual.size())
    std::cerr << "line count differs: expected " << expected.size() << ", actual " << actual.size()
              << "\n";
  const std::size_t n = std::min(expected.size(), actual.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<std::string> e = tokens(expected[i]), a = tokens(actual[i]);
    if (e.empty() || a.empty() || e[0] != a[0] || e.size() != a.size()) {
      report(i, "different keys or token counts");
      continue;
    }
    if (std::find(skip.begin(), skip.end(), e[0]) != skip.end()) continue;
    for (std::size_t k = 1; k < e.size(); ++k) {
      double x, y;
      if (parse_number(e[k], x) && parse_number(a[k], y)) {
        const double d = std::fabs(x - y), scale = std::max(std::fabs(x), std::fabs(y));
        max_abs = std::max(max_abs, d);
        if (scale > 0) max_rel = std::max(max_rel, d / scale);
        if (!(d <= abs_tol + rel * scale)) {
          report(i, "number " + std::to_string(k) + " out of tolerance");
          break;
        }
      } else if (e[k] != a[k]) {
        report(i, "token " + std::to_string(k) + " differs");
        break;
      }
    }
  }
  const bool same = mismatches == 0 && expected.size() == actual.size();
  std::printf("%s: %zu lines, max |a-b| %.3g, max relative %.3g (tolerance %.3g + %.3g * |a|)\n",
              same ? "agree" : "DIFFER", n, max_abs, max_rel, abs_tol, rel);
  return same ? 0 : 1;
}
