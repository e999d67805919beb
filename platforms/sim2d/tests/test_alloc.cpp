// step() must not allocate in the steady state (the performance budget is ~25 us per step):
// the project's heap counter checks it.
#include <catch2/catch.hpp>

#include "helpers.hpp"

#include "support/heap_count.hpp"

using namespace sim2d_test;

TEST_CASE("step() does not allocate without team messages", "[sim2d][performance]") {
  Sim sim(SimConfig{}, 3);
  for (int i = 0; i < 600; ++i) {  // warm up: through Initial, Ready and Set into Playing
    commandAll(sim);
    sim.step();
  }
  REQUIRE(sim.gameState() == GameState::Playing);
  const libero::test::HeapCount heap;
  for (int i = 0; i < 3000; ++i) {
    commandAll(sim);
    sim.step();
  }
  CHECK(heap.allocations() == 0);
}
