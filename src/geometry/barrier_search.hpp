// Internal: find_barrier() that stops when asked (the planner's time budget).
#pragma once

#include <functional>

#include "homotopath/barrier.hpp"

namespace homotopath::detail {

/// find_barrier(problem), asking `stop` (when set) every 1024 cells of the overlap
/// search: when it returns true the search ends with `stopped` set and no barrier.
Barrier find_barrier(const Problem& problem, const std::function<bool()>& stop, bool& stopped);

}  // namespace homotopath::detail
