// step() must not allocate in the steady state (the performance budget is ~25 us per step):
// a counting global operator new checks it.
#include <catch2/catch.hpp>

#include "helpers.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace sim2d_test;

TEST_CASE("step() does not allocate without team messages", "[sim2d][performance]") {
  Sim sim(SimConfig{}, 3);
  for (int i = 0; i < 600; ++i) {  // warm up: through Initial, Ready and Set into Playing
    commandAll(sim);
    sim.step();
  }
  REQUIRE(sim.gameState() == GameState::Playing);
  const long before = allocations.load();
  for (int i = 0; i < 3000; ++i) {
    commandAll(sim);
    sim.step();
  }
  CHECK(allocations.load() - before == 0);
}
