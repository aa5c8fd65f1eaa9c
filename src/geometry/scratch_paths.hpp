// Internal: path_check.hpp's path tests for paths held in scratch memory
// (scratch_memory.hpp), with the same results as the std::vector overloads.
#pragma once

#include "homotopath/path_check.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath {

bool path_is_clear(const Problem& problem, const detail::ScratchVector<Vec2d>& path);
double path_length(const detail::ScratchVector<Vec2d>& path);

}  // namespace homotopath
