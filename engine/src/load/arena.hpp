#pragma once
// The memory of a program's specs, paths and literals: bump allocation from chunks freed
// together with the program.
#include <cstddef>

namespace libero {

// Chunks double from 1 KiB up to 64 KiB and no further, so that a program of any size leaves at
// most one chunk's tail unused. std::pmr::monotonic_buffer_resource grows its chunks by half
// each time without a bound: the last one was a third of a 10,000-node program's arena, empty.
class Arena {
 public:
  Arena() = default;
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;
  ~Arena();

  // `align` is a power of two no greater than alignof(std::max_align_t).
  void* allocate(std::size_t size, std::size_t align);

 private:
  struct Chunk {
    Chunk* next;
  };
  void grow(std::size_t atLeast);

  static constexpr std::size_t kFirstChunk = 1024, kLargestChunk = 64 * 1024;
  Chunk* chunks_ = nullptr;
  char* next_ = nullptr;
  char* end_ = nullptr;
  std::size_t chunkSize_ = kFirstChunk;
};

}  // namespace libero
