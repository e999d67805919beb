#pragma once
// The one heap-allocation counter of the project, for the 0-allocation rule in tests and
// benchmarks: heap_count.cpp replaces the global operator new/delete (every malloc-based form,
// so each allocation is freed by its own pair, which AddressSanitizer checks) and counts each
// allocation and its size. Link the object library libero_heap_count; read the counters before
// and after the code under test.
#include <cstddef>
#include <cstdint>

namespace libero::test {

// Counted per thread: the calling thread's operator new calls and bytes since it started.
std::uint64_t allocationCount();
std::uint64_t allocatedBytes();

// Allocations and bytes since construction: `HeapCount heap; ...; heap.allocations()`.
struct HeapCount {
  std::uint64_t allocations0 = allocationCount();
  std::uint64_t bytes0 = allocatedBytes();
  std::uint64_t allocations() const { return allocationCount() - allocations0; }
  std::uint64_t bytes() const { return allocatedBytes() - bytes0; }
};

}  // namespace libero::test
