// The bad map files of tests/data/bad/, listed in cases.txt (name, field, message
// fragment, tab-separated), shared by the parser tests and the CLI tests.
#pragma once

#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace homotopath::test {

inline const std::string kDataDir = std::string(HOMOTOPATH_SOURCE_DIR) + "/tests/data";

struct BadMapCase {
  std::string name;      // tests/data/bad/NAME.json
  std::string field;     // the field MapError names; empty for none
  std::string fragment;  // part of the message
};

// Test names and failure messages show the case by its name.
inline void PrintTo(const BadMapCase& c, std::ostream* out) {
  *out << c.name;
}

inline std::vector<BadMapCase> read_bad_map_cases() {
  std::vector<BadMapCase> cases;
  std::ifstream in(kDataDir + "/bad/cases.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    BadMapCase c;
    std::getline(fields, c.name, '\t');
    std::getline(fields, c.field, '\t');
    std::getline(fields, c.fragment, '\t');
    if (c.field == "-") c.field.clear();
    cases.push_back(c);
  }
  return cases;
}

}  // namespace homotopath::test
