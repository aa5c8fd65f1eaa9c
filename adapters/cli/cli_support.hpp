// What the tool's subcommands share (main.cpp defines the functions): exit codes, the
// usage error, output files written whole or not at all, command-line numbers and
// points, and reading occupancy grids.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopath/io/grid_file.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitNoPath = 1;
inline constexpr int kExitInvalid = 2;

// Bad usage or an output that cannot be written: exit 2 with this message.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- output files ------------------------------------------------------------

inline std::string lower_case(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return text;
}

// An output file named by `option`: checked before any work is done (the extension,
// and that its directory exists and is writable), written to a temporary file in
// the same directory and renamed over the target only when complete, so that a
// failure never leaves a half-written file. "" is no output; "-" (where allowed)
// is standard output.
class OutputFile {
 public:
  OutputFile(std::string option, std::string path, std::string extension, bool stdout_allowed)
      : option_(std::move(option)), path_(std::move(path)) {
    if (path_.empty()) return;
    if (path_ == "-") {
      if (!stdout_allowed) throw UsageError(option_ + ": cannot write to standard output");
      return;
    }
    const std::filesystem::path target(path_);
    if (lower_case(target.extension().string()) != extension)
      throw UsageError(option_ + ": " + path_ + ": expected a file name ending in " + extension);
    std::error_code ec;
    if (std::filesystem::is_directory(target, ec))
      throw UsageError(option_ + ": " + path_ + ": is a directory");
    directory_ = target.has_parent_path() ? target.parent_path().string() : std::string(".");
    if (!std::filesystem::is_directory(directory_, ec))
      throw UsageError(option_ + ": " + path_ + ": directory " + directory_ + " does not exist");
    if (::access(directory_.c_str(), W_OK | X_OK) != 0)
      throw UsageError(option_ + ": " + path_ + ": directory " + directory_ +
                       " is not writable: " + std::strerror(errno));
    // The temporary file now: where even root cannot create one (sysfs, a read-only
    // mount), that is found before any work too.
    temporary();
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() {
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
  }

  bool wanted() const { return !path_.empty(); }
  bool to_stdout() const { return path_ == "-"; }
  const std::string& path() const { return path_; }
  const std::string& option() const { return option_; }

  // Creates the temporary file and returns its name.
  const std::string& temporary() {
    if (!temporary_.empty()) return temporary_;
    std::string name = (std::filesystem::path(directory_) /
                        ("." + std::filesystem::path(path_).filename().string() + ".XXXXXX"))
                           .string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
      throw UsageError(option_ + ": " + path_ + ": cannot create a file in " + directory_ + ": " +
                       std::strerror(errno));
    // mkstemp makes the file private; give it the permissions a new file would get.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    const int chmod_status = ::fchmod(fd, 0666 & ~mask);
    ::close(fd);
    temporary_ = name;
    if (chmod_status != 0)
      throw UsageError(path_ + ": cannot set permissions: " + std::strerror(errno));
    return temporary_;
  }

  void write(const std::string& text) {
    if (to_stdout()) {
      std::cout << text << std::flush;
      if (!std::cout) throw UsageError("cannot write to standard output");
      return;
    }
    std::ofstream out(temporary(), std::ios::binary | std::ios::trunc);
    if (!out) throw UsageError(path_ + ": cannot open for writing: " + std::strerror(errno));
    out << text;
    out.close();
    if (!out) throw UsageError(path_ + ": cannot write: " + std::strerror(errno));
  }

  // Renames the complete temporary file over the target.
  void commit() {
    if (temporary_.empty()) return;
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
      throw UsageError(path_ + ": cannot write: " + std::strerror(errno));
    temporary_.clear();
  }

 private:
  std::string option_, path_, directory_, temporary_;
};

// Two outputs naming one file would overwrite each other: UsageError.
void require_distinct(const std::vector<const OutputFile*>& outputs);
// UsageError when a picture is wanted and the tool was built without cairo.
void require_pictures_available(const OutputFile& png, const OutputFile& svg);
// A number in its shortest round-trip decimal form.
std::string format_short(double value);
// A number given on the command line, in decimal; `option` names it in messages.
double command_line_number(const std::string& option, const std::string& text);
// Two numbers X Y of an option.
homotopath::Vec2d command_line_point(const std::string& option,
                                     const std::vector<std::string>& values);
// --time-limit in seconds (0: none).
double time_limit_seconds(const std::string& text);

// A map_server YAML file (its image is read through it); anything else is a JSON map.
bool is_grid_map(const std::string& path);
// --unknown free|occupied and --min-obstacle-cells N.
homotopath::GridOptions grid_options(const std::string& unknown, const std::string& min_cells);
// UsageError when grid options are given for a JSON map.
void refuse_grid_options_for_json(const std::string& map, const std::string& unknown,
                                  const std::string& min_cells);
// InvalidInput from the grid library as a MapError naming the file, and the command
// line's option for a start or goal.
homotopath::io::MapError grid_error(const std::string& file, const homotopath::InvalidInput& e);

// A grid read and modelled, with the time it took.
struct LoadedGrid {
  homotopath::io::GridFile file;
  homotopath::GridModel model;
  double read_ms = 0;
};
LoadedGrid load_grid(const std::string& path, const homotopath::GridOptions& options);

}  // namespace homotopath::cli
