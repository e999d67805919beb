// The replaced global operator new lives in its own file: where callers are inlined next to it,
// GCC reports malloc/free pairs as mismatched new/delete.
#include "alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace libero::test {
void startCountingAllocations() {
  allocations = 0;
  counting = true;
}
long stopCountingAllocations() {
  counting = false;
  return allocations;
}
}  // namespace libero::test
