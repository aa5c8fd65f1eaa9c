// Internal: the memory a plan works in. Each plan() takes a ScratchArena from a small
// process-wide pool (ScratchScope) and its working containers (ScratchVector) allocate
// in it: a freed block of the same size class, else by bumping a pointer. At the end of
// the plan the arena is reset and handed back, so the next plan, on any thread, works in
// the same few hundred kilobytes again. Blocks of kDirectBytes and more (large maps
// only) come from operator new.
//
// Why: a plan makes hundreds of short-lived allocations. Through malloc they land
// wherever the heap has room. On a new thread whose malloc arena another thread left
// fragmented (OMPL's benchmark runs every solve on a new thread, after planners that
// grew and freed trees of a million nodes), they scatter over tens of megabytes, and a
// plan runs 35-50 % slower than on a fresh heap (docs/ompl-comparison.md, "The harness's
// own costs"). In one reused block they stay in cache.
//
// Outside a ScratchScope a ScratchVector allocates with operator new, so the code that
// uses them also runs, unchanged, when nothing set up an arena. A ScratchVector must not
// outlive the scope it was filled in, nor move to another thread: the public result
// types use std::vector, so whatever leaves a plan is copied out of the arena.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace homotopath::detail {

/// Bump allocation in chunks (the first kept when the arena is reset), with the freed
/// blocks of each size class kept for reuse.
class ScratchArena {
 public:
  ScratchArena() = default;
  ScratchArena(const ScratchArena&) = delete;
  ScratchArena& operator=(const ScratchArena&) = delete;

  /// A block of at least `bytes` (below kDirectBytes), aligned to kAlignment; nullptr
  /// when the arena is full (kMaxBytes).
  void* allocate(std::size_t bytes);
  /// `p` (of `bytes`, as allocated) is free for the next block of its size class. Why:
  /// a growing vector frees its old block; without reuse the many small vectors of a
  /// route search on 10^4 obstacles left as much behind as they held.
  void deallocate(void* p, std::size_t bytes);
  bool owns(const void* p) const;
  /// Everything allocated is free again; the first chunk stays for the next plan.
  void reset();

  /// The first chunk's size, and the most the chunks total. A plan on a small map works
  /// in the first chunk; one on the shipped maze (306 rectangles) uses 1.6-2 MB, and a
  /// larger one allocates the rest with operator new. Why only the first chunk is
  /// kept: kept chunks are memory that every later plan carries through all its phases,
  /// and with 4 MB kept a process that planned repeatedly on 10^4 obstacles peaked 3 MB
  /// higher than one that planned once.
  static constexpr std::size_t kFirstChunk = std::size_t(256) << 10;
  static constexpr std::size_t kMaxBytes = std::size_t(2) << 20;
  /// Blocks of this size and more bypass the arena (ScratchAllocator): only large maps
  /// make them, operator new returns them to the system when they are freed, and cache
  /// locality does not matter at that size.
  static constexpr std::size_t kDirectBytes = std::size_t(256) << 10;
  static constexpr std::size_t kAlignment = 16;

  /// The size classes: multiples of 16 up to 64 bytes, then four to each doubling (a
  /// block wastes at most a fifth of itself), up to kDirectBytes.
  static std::size_t size_class(std::size_t bytes);
  static std::size_t class_bytes(std::size_t size_class);
  static constexpr std::size_t kSizeClasses = 52;

 private:
  struct Chunk {
    std::unique_ptr<unsigned char[]> data;
    std::size_t size = 0;
  };
  void* bump(std::size_t bytes);
  std::vector<Chunk> chunks_;
  std::size_t current_ = 0;  // the chunk being filled
  std::size_t used_ = 0;     // bytes used in it
  // Each class's freed blocks, linked through their first bytes.
  void* free_[kSizeClasses] = {};
};

/// The arena of the calling thread's innermost ScratchScope, or nullptr.
ScratchArena* current_scratch_arena();

/// Lends a pooled arena to the calling thread for the scope's lifetime (nested scopes
/// get arenas of their own).
class ScratchScope {
 public:
  ScratchScope();
  ~ScratchScope();
  ScratchScope(const ScratchScope&) = delete;
  ScratchScope& operator=(const ScratchScope&) = delete;

 private:
  std::unique_ptr<ScratchArena> arena_;
  ScratchArena* previous_;
};

/// Allocates in the current thread's scratch arena, else with operator new. Stateless:
/// any two compare equal.
template <class T>
struct ScratchAllocator {
  using value_type = T;
  ScratchAllocator() = default;
  template <class U>
  ScratchAllocator(const ScratchAllocator<U>&) {}

  static_assert(alignof(T) <= ScratchArena::kAlignment);
  T* allocate(std::size_t n) {
    ScratchArena* arena = current_scratch_arena();
    if (arena && n * sizeof(T) < ScratchArena::kDirectBytes)
      if (void* block = arena->allocate(n * sizeof(T))) return static_cast<T*>(block);
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    ScratchArena* arena = current_scratch_arena();
    if (arena && arena->owns(p))
      arena->deallocate(p, n * sizeof(T));
    else
      ::operator delete(p);
  }
  template <class U>
  bool operator==(const ScratchAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const ScratchAllocator<U>&) const {
    return false;
  }
};

template <class T>
using ScratchVector = std::vector<T, ScratchAllocator<T>>;

}  // namespace homotopath::detail
