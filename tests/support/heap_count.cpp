// The replaced global operator new/delete lives in its own file: where callers are inlined next
// to it, GCC 12 reports the malloc/free pairs as mismatched new/delete.
#include "heap_count.hpp"

#include <cstdlib>
#include <new>

namespace {

// Per thread: what a test or benchmark measures runs on its own thread, and a shared atomic
// counter made every allocation of a measured load 40 cycles dearer than in production.
thread_local std::uint64_t tAllocations = 0;
thread_local std::uint64_t tBytes = 0;

void* allocate(std::size_t n) noexcept {
  ++tAllocations;
  tBytes += n;
  return std::malloc(n ? n : 1);
}

}  // namespace

namespace libero::test {
std::uint64_t allocationCount() { return tAllocations; }
std::uint64_t allocatedBytes() { return tBytes; }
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
