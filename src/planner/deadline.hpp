// Internal: a plan's wall-clock budget, shared by its phases (validation, models, the
// route search, widening, tracking, the exact check). No I/O.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "homotopath/planner.hpp"

namespace homotopath::detail {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // Budgets this long or longer are no budget: a steady clock's time point cannot
  // hold begin + 1e10 s in nanoseconds (the cast would overflow), and a plan never
  // runs for 11 days.
  static constexpr double kLongestLimitS = 1e6;

  // No budget.
  Deadline() = default;
  // `limit_s` seconds from `begin`; <= 0, non-finite or >= kLongestLimitS: none.
  // `stop` (PlanOptions::should_stop, or null): asked wherever the clock is read; true
  // ends the budget as the clock would. It must outlive the deadline.
  Deadline(Clock::time_point begin, double limit_s, const std::function<bool()>* stop = nullptr)
      : stop_(stop && *stop ? stop : nullptr) {
    if (limit_s > 0 && limit_s < kLongestLimitS)
      at_ = begin +
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
  }

  bool limited() const { return at_ != Clock::time_point::max() || stop_; }
  // Reads the clock (~25 ns) only when there is a budget.
  bool passed() const {
    return (at_ != Clock::time_point::max() && Clock::now() > at_) || (stop_ && (*stop_)());
  }
  Clock::time_point at() const { return at_; }
  const std::function<bool()>* stop() const { return stop_; }

 private:
  Clock::time_point at_ = Clock::time_point::max();
  const std::function<bool()>* stop_ = nullptr;
};

// Checks a deadline once every `stride` calls: loops whose iterations cost far less
// than a clock read.
class DeadlinePoll {
 public:
  DeadlinePoll(const Deadline& deadline, unsigned stride) : deadline_(deadline), stride_(stride) {}
  // Reads the clock at the first call and every `stride` calls after it.
  bool passed() {
    if (!deadline_.limited() || count_++ % stride_ != 0) return false;
    return deadline_.passed();
  }

 private:
  const Deadline& deadline_;
  unsigned stride_, count_ = 0;
};

// Adds the time since `since` to the phase's entry of `phases` (made on its first run);
// returns the time now, the next phase's start.
inline Deadline::Clock::time_point add_phase_time(std::vector<PhaseTime>& phases, const char* phase,
                                                  Deadline::Clock::time_point since) {
  const auto now = Deadline::Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - since).count();
  for (PhaseTime& entry : phases)
    if (entry.phase == phase) {
      entry.ms += ms;
      return now;
    }
  phases.push_back({phase, ms});
  return now;
}

// The detail of a plan whose budget ran out in `phase`.
inline std::string out_of_time(const char* phase, const std::string& what = {}) {
  return std::string("the time budget ran out in the ") + phase + " phase" +
         (what.empty() ? "" : ": " + what);
}

}  // namespace homotopath::detail
