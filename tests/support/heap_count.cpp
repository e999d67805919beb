// The replaced global operator new/delete lives in its own file: where callers are inlined next
// to it, GCC 12 reports the malloc/free pairs as mismatched new/delete.
#include "heap_count.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::uint64_t> gAllocations{0};
std::atomic<std::uint64_t> gBytes{0};

void* allocate(std::size_t n) noexcept {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  gBytes.fetch_add(n, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}

}  // namespace

namespace libero::test {
std::uint64_t allocationCount() { return gAllocations.load(std::memory_order_relaxed); }
std::uint64_t allocatedBytes() { return gBytes.load(std::memory_order_relaxed); }
}  // namespace libero::test

// Every malloc-based form of new and delete is replaced, so that each allocation is freed by its
// pair. (The aligned forms keep the library's own pair: they are not malloc-based.)
void* operator new(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
