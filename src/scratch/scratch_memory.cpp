#include "scratch/scratch_memory.hpp"

#include <algorithm>
#include <cstdint>

#include "scratch/object_pool.hpp"

namespace homotopath::detail {

namespace {

thread_local ScratchArena* t_current_arena = nullptr;

// Arenas between plans (object_pool.hpp): up to 4 kept, for plans that run at once.
using ScratchArenaPool = ObjectPool<ScratchArena, 4>;

ScratchArenaPool& arena_pool() {
  static ScratchArenaPool pool;
  return pool;
}

std::uintptr_t address(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p);
}

}  // namespace

void* ScratchArena::allocate(std::size_t bytes, std::size_t alignment) {
  if (bytes == 0) bytes = 1;
  for (;;) {
    if (current_ < chunks_.size()) {
      Chunk& chunk = chunks_[current_];
      const std::uintptr_t base = address(chunk.data.get());
      const std::uintptr_t at = (base + used_ + alignment - 1) & ~(std::uintptr_t(alignment) - 1);
      if (at + bytes <= base + chunk.size) {
        used_ = at + bytes - base;
        last_ = reinterpret_cast<unsigned char*>(at);
        return last_;
      }
      if (current_ + 1 < chunks_.size()) {
        ++current_;
        used_ = 0;
        continue;
      }
    }
    // A new chunk, twice the last one's size and large enough for this block.
    const std::size_t last = chunks_.empty() ? kFirstChunk / 2 : chunks_.back().size;
    const std::size_t size = std::max(2 * last, bytes + alignment);
    chunks_.push_back({std::unique_ptr<unsigned char[]>(new unsigned char[size]), size});
    current_ = chunks_.size() - 1;
    used_ = 0;
  }
}

void ScratchArena::deallocate(void* p, std::size_t bytes) {
  if (p != last_ || current_ >= chunks_.size()) return;
  const std::uintptr_t base = address(chunks_[current_].data.get());
  if (address(p) + bytes - base == used_) used_ = address(p) - base;
  last_ = nullptr;
}

bool ScratchArena::owns(const void* p) const {
  const std::uintptr_t a = address(p);
  for (const Chunk& chunk : chunks_) {
    const std::uintptr_t base = address(chunk.data.get());
    if (a >= base && a < base + chunk.size) return true;
  }
  return false;
}

void ScratchArena::reset() {
  // Keep the chunks while they total at most kKeptBytes (the first always).
  std::size_t kept = 0, total = 0;
  while (kept < chunks_.size() && (kept == 0 || total + chunks_[kept].size <= kKeptBytes))
    total += chunks_[kept++].size;
  chunks_.resize(kept);
  current_ = 0;
  used_ = 0;
  last_ = nullptr;
}

ScratchArena* current_scratch_arena() {
  return t_current_arena;
}

ScratchScope::ScratchScope() : arena_(arena_pool().take()), previous_(t_current_arena) {
  t_current_arena = arena_.get();
}

ScratchScope::~ScratchScope() {
  t_current_arena = previous_;
  try {
    arena_->reset();
    arena_pool().give_back(std::move(arena_));
  } catch (...) {  // no memory or no lock: the arena is freed instead of kept
  }
}

}  // namespace homotopath::detail
