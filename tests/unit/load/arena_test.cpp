// The program arena: aligned, non-overlapping blocks of any size, small or bigger than a chunk.
#include "load/arena.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

using namespace libero;

TEST_CASE("Arena blocks are aligned, disjoint and keep what is written in them", "[load][arena]") {
  Arena arena;
  struct Block {
    unsigned char* at;
    std::size_t size;
  };
  std::vector<Block> blocks;
  // Sizes from 0 to past the largest chunk, alignments 1 to 16, in an order that leaves tails.
  const std::size_t sizes[] = {0, 1, 3, 24, 1000, 5000, 70 * 1024, 7, 200 * 1024, 16};
  for (int round = 0; round < 40; ++round)
    for (std::size_t k = 0; k < std::size(sizes); ++k) {
      const std::size_t align = std::size_t{1} << ((round + k) % 5);
      auto* p = static_cast<unsigned char*>(arena.allocate(sizes[k], align));
      REQUIRE(reinterpret_cast<std::uintptr_t>(p) % align == 0);
      std::memset(p, static_cast<int>(blocks.size() % 251), sizes[k]);
      blocks.push_back({p, sizes[k]});
    }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = blocks[i];
    for (std::size_t j = 0; j < b.size; ++j)
      if (b.at[j] != i % 251) FAIL("block " << i << " was overwritten at byte " << j);
  }
}
