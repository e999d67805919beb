#pragma once
// One heap-allocation counter for every benchmark: alloc_counter.cpp replaces the global
// operator new/delete (every form) and counts each allocation and its size. Linked into every
// bench_<name> executable by bench/CMakeLists.txt; a benchmark reads the counters before and
// after the loop it measures.
#include <cstddef>
#include <cstdint>

namespace libero::bench {

std::uint64_t allocationCount();  // operator new calls since the program started
std::uint64_t allocatedBytes();   // bytes asked of operator new since the program started

// Allocations and bytes since construction: `HeapCount heap; ...; heap.allocations()`.
struct HeapCount {
  std::uint64_t allocations0 = allocationCount();
  std::uint64_t bytes0 = allocatedBytes();
  std::uint64_t allocations() const { return allocationCount() - allocations0; }
  std::uint64_t bytes() const { return allocatedBytes() - bytes0; }
};

}  // namespace libero::bench
