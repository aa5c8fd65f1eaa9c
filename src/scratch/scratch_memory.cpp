#include "scratch/scratch_memory.hpp"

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

std::size_t ScratchArena::size_class(std::size_t bytes) {
  if (bytes <= 64) return bytes <= 16 ? 0 : (bytes - 1) / 16;
  // 2^(b-1) < bytes <= 2^b: steps of 2^(b-3), the class m * 2^(b-3) with m in 5..8.
  std::size_t b = 7;
  while ((std::size_t(1) << b) < bytes) ++b;
  const std::size_t step = std::size_t(1) << (b - 3);
  const std::size_t m = (bytes + step - 1) / step;
  return 4 + (b - 7) * 4 + (m - 5);
}

std::size_t ScratchArena::class_bytes(std::size_t size_class) {
  if (size_class < 4) return (size_class + 1) * 16;
  const std::size_t b = 7 + (size_class - 4) / 4, m = 5 + (size_class - 4) % 4;
  return m << (b - 3);
}

void* ScratchArena::allocate(std::size_t bytes) {
  const std::size_t c = size_class(bytes);
  if (void* block = free_[c]) {
    free_[c] = *static_cast<void**>(block);
    return block;
  }
  return bump(class_bytes(c));
}

// Every class's size is a multiple of kAlignment, and so is every chunk's start.
void* ScratchArena::bump(std::size_t bytes) {
  for (;;) {
    if (current_ < chunks_.size()) {
      Chunk& chunk = chunks_[current_];
      if (used_ + bytes <= chunk.size) {
        void* block = chunk.data.get() + used_;
        used_ += bytes;
        return block;
      }
      if (current_ + 1 < chunks_.size()) {
        ++current_;
        used_ = 0;
        continue;
      }
    }
    // A new chunk, twice the last one's size (a block is smaller than the first), while
    // they total at most kMaxBytes.
    const std::size_t size = chunks_.empty() ? kFirstChunk : 2 * chunks_.back().size;
    std::size_t total = size;
    for (const Chunk& chunk : chunks_) total += chunk.size;
    if (total > kMaxBytes) return nullptr;
    chunks_.push_back({std::unique_ptr<unsigned char[]>(new unsigned char[size]), size});
    current_ = chunks_.size() - 1;
    used_ = 0;
  }
}

void ScratchArena::deallocate(void* p, std::size_t bytes) {
  const std::size_t c = size_class(bytes);
  *static_cast<void**>(p) = free_[c];
  free_[c] = p;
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
  if (chunks_.size() > 1) chunks_.resize(1);
  current_ = 0;
  used_ = 0;
  for (void*& head : free_) head = nullptr;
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
