// A progress bar with the remaining time for the bench tools' long runs, drawn on stderr
// only when stderr is a terminal (a log file or CI gets nothing).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace homotopath::bench {

class ProgressBar {
 public:
  /// `total` units of work (maps, runs) named `unit`.
  ProgressBar(std::size_t total, std::string unit)
      : total_(total), unit_(std::move(unit)), shown_(isatty(fileno(stderr)) != 0) {}
  ~ProgressBar() { clear(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void advance(std::size_t n = 1) {
    done_ += n;
    if (!shown_) return;
    const Clock::time_point now = Clock::now();
    if (done_ < total_ && now - drawn_ < std::chrono::milliseconds(100)) return;
    drawn_ = now;
    const double elapsed = std::chrono::duration<double>(now - begin_).count();
    const double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1;
    const double left = done_ ? elapsed * (1 - fraction) / fraction : 0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu %s, %d:%02d left  ", bar.c_str(), done_, total_,
                 unit_.c_str(), static_cast<int>(left) / 60, static_cast<int>(left) % 60);
    std::fflush(stderr);
  }

  /// Wipes the bar, e.g. before printing a line of its own.
  void clear() {
    if (shown_ && done_ > 0) std::fprintf(stderr, "\r%*s\r", 72, "");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_, done_ = 0;
  std::string unit_;
  bool shown_;
  Clock::time_point begin_ = Clock::now(), drawn_{};
};

}  // namespace homotopath::bench
