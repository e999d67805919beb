// The program arena: aligned, non-overlapping blocks of any size, small or bigger than a chunk.
#include "load/arena.hpp"
#include "load/spec.hpp"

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

// A text larger than a chunk gets a chunk of its size and leaves a byte or so: the next block,
// once aligned, starts past that chunk's end, and must go to a new chunk (it was placed past the
// end: a heap overflow the fuzzer found with a 2,040-character node name; ASan checks the
// writes).
TEST_CASE("A block after a text that filled its chunk goes to a new chunk", "[load][arena]") {
  for (std::size_t text : {1100u, 2040u, 5000u, 70u * 1024u})
    for (std::size_t align : {2u, 4u, 8u, 16u}) {
      Arena arena;
      auto* t = static_cast<char*>(arena.allocate(text, 1));
      std::memset(t, 'a', text);
      auto* b = static_cast<unsigned char*>(arena.allocate(24, align));
      REQUIRE(reinterpret_cast<std::uintptr_t>(b) % align == 0);
      std::memset(b, 0xB5, 24);
      CHECK((b + 24 <= reinterpret_cast<unsigned char*>(t) ||
             b >= reinterpret_cast<unsigned char*>(t) + text));
      for (std::size_t i = 0; i < text; ++i)
        if (t[i] != 'a') FAIL("the text was overwritten at byte " << i);
    }
}

namespace {
struct TestSpec final : NodeSpec {
  std::unique_ptr<Behavior> create(const Instantiator&) const override { return nullptr; }
};
}  // namespace

TEST_CASE("A spec's children grow in the arena, after an exact list too", "[load][arena]") {
  Arena arena;
  TestSpec kids[8];
  TestSpec added, exact;
  for (int i = 0; i < 5; ++i) added.addChild(&kids[i], arena);  // 1, 2, 4, then 8 places
  REQUIRE(added.children().size() == 5);
  for (int i = 0; i < 5; ++i) CHECK(added.children()[i] == &kids[i]);

  const NodeSpec* three[] = {&kids[0], &kids[1], &kids[2]};
  exact.setChildren(three, arena);  // exactly 3 places
  // The arena's next block: a fourth child written in place would land on it.
  auto* next = static_cast<const void**>(arena.allocate(sizeof(void*), alignof(void*)));
  *next = nullptr;
  for (int i = 3; i < 8; ++i) exact.addChild(&kids[i], arena);
  CHECK(*next == nullptr);
  REQUIRE(exact.children().size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(exact.children()[i] == &kids[i]);
}
