// The per-plan arena (src/scratch/scratch_memory.hpp): its size classes, the reuse of
// freed blocks, and the large blocks that bypass it.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>

#include "scratch/scratch_memory.hpp"

namespace hd = homotopath::detail;
using Arena = hd::ScratchArena;

namespace {

std::uintptr_t address(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p);
}

}  // namespace

TEST(ScratchArena, SizeClassesHoldEveryBlockWithAtMostAFifthWasted) {
  std::size_t previous_class = 0;
  for (std::size_t bytes = 1; bytes < Arena::kDirectBytes; ++bytes) {
    const std::size_t c = Arena::size_class(bytes);
    ASSERT_LT(c, Arena::kSizeClasses) << bytes;
    ASSERT_GE(c, previous_class) << bytes;  // classes grow with the size
    previous_class = c;
    const std::size_t held = Arena::class_bytes(c);
    ASSERT_GE(held, bytes) << bytes;
    ASSERT_EQ(held % Arena::kAlignment, 0u) << bytes;
    if (bytes > 64) {
      ASSERT_LT(held, bytes + bytes / 4) << bytes;
    }
    // The class below is too small: each size takes the smallest class that holds it.
    if (c > 0) {
      ASSERT_LT(Arena::class_bytes(c - 1), bytes) << bytes;
    }
  }
  EXPECT_EQ(Arena::class_bytes(Arena::kSizeClasses - 1), Arena::kDirectBytes);
}

TEST(ScratchArena, AFreedBlockServesTheNextBlockOfItsClass) {
  Arena arena;
  void* a = arena.allocate(100);
  void* b = arena.allocate(100);
  EXPECT_NE(a, b);
  arena.deallocate(a, 100);
  // 100 and 110 bytes share the 112-byte class; 90 bytes are in the 96-byte one.
  EXPECT_EQ(arena.allocate(110), a);
  void* c = arena.allocate(90);
  EXPECT_NE(c, a);
  EXPECT_NE(c, b);
  // Freed blocks come back last in, first out, and each only once.
  arena.deallocate(b, 100);
  arena.deallocate(a, 110);
  EXPECT_EQ(arena.allocate(100), a);
  EXPECT_EQ(arena.allocate(100), b);
  EXPECT_NE(arena.allocate(100), b);
}

TEST(ScratchArena, BlocksAreAlignedAndDisjoint) {
  Arena arena;
  std::set<std::pair<std::uintptr_t, std::uintptr_t>> blocks;
  for (std::size_t bytes : {1u, 7u, 16u, 17u, 63u, 65u, 1000u, 4097u, 100000u, 200000u}) {
    for (int i = 0; i < 3; ++i) {
      void* p = arena.allocate(bytes);
      ASSERT_EQ(address(p) % Arena::kAlignment, 0u) << bytes;
      ASSERT_TRUE(arena.owns(p));
      const std::uintptr_t begin = address(p);
      const std::uintptr_t end = begin + Arena::class_bytes(Arena::size_class(bytes));
      for (const auto& [b, e] : blocks) ASSERT_TRUE(end <= b || begin >= e) << bytes;
      blocks.insert({begin, end});
    }
  }
}

TEST(ScratchArena, ResetForgetsTheFreedBlocks) {
  Arena arena;
  void* first = arena.allocate(48);
  void* second = arena.allocate(48);
  arena.deallocate(second, 48);
  arena.reset();
  // From the first chunk's start again, not from the list of freed blocks.
  EXPECT_EQ(arena.allocate(48), first);
  EXPECT_EQ(arena.allocate(48), second);
}

TEST(ScratchArena, LargeBlocksBypassTheArena) {
  const hd::ScratchScope scope;
  Arena* arena = hd::current_scratch_arena();
  ASSERT_NE(arena, nullptr);
  hd::ScratchVector<char> small(Arena::kDirectBytes - 1);
  hd::ScratchVector<char> large(Arena::kDirectBytes);
  EXPECT_TRUE(arena->owns(small.data()));
  EXPECT_FALSE(arena->owns(large.data()));
  // A vector that grows past the limit moves out of the arena, and its contents with it.
  hd::ScratchVector<int> growing;
  for (int i = 0; i < 100000; ++i) growing.push_back(i);
  EXPECT_FALSE(arena->owns(growing.data()));
  for (int i = 0; i < 100000; i += 997) ASSERT_EQ(growing[static_cast<std::size_t>(i)], i);
}

TEST(ScratchArena, ItHoldsAtMostItsBoundAndKeepsOnlyTheFirstChunk) {
  Arena arena;
  void* first = arena.allocate(1000);
  void* later = nullptr;
  std::size_t held = 0;
  for (;;) {
    void* p = arena.allocate(100000);
    if (!p) break;
    held += Arena::class_bytes(Arena::size_class(100000));
    later = p;
    ASSERT_LE(held, Arena::kMaxBytes);
  }
  EXPECT_GT(held, Arena::kMaxBytes / 2);
  ASSERT_NE(later, nullptr);
  EXPECT_TRUE(arena.owns(later));
  arena.reset();
  EXPECT_TRUE(arena.owns(first));
  EXPECT_FALSE(arena.owns(later));  // in a later chunk, released
  // A full arena's vectors come from operator new, and still work.
  const hd::ScratchScope scope;
  hd::ScratchVector<std::vector<int>> many;
  for (int i = 0; i < 20000; ++i) many.emplace_back(std::vector<int>{i});
  std::vector<hd::ScratchVector<char>> blocks(40, hd::ScratchVector<char>(100000, 'x'));
  for (const auto& block : blocks) ASSERT_EQ(block.back(), 'x');
  EXPECT_EQ(many[12345].front(), 12345);
}
