// Determinism: same seed and commands give the same run bit for bit.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace sim2d_test;

namespace {

// 1000 steps of 5 v 5 with the trivial behaviour and some team messages; returns the hashes.
std::vector<std::uint64_t> run(std::uint64_t seed) {
  SimConfig c;
  Sim sim(c, seed);
  std::vector<std::uint64_t> hashes;
  for (int i = 0; i < 1000; ++i) {
    commandAll(sim);
    if (i % 10 == 0) sim.send(0, 1, {static_cast<std::uint8_t>(i / 10)});
    sim.step();
    hashes.push_back(sim.stateHash());
  }
  return hashes;
}

}  // namespace

TEST_CASE("the same seed gives the same run, a different seed a different one",
          "[sim2d][determinism]") {
  const auto a = run(42), b = run(42), other = run(43);
  CHECK(a == b);
  CHECK(a.back() == b.back());
  CHECK(a.back() != other.back());
}

TEST_CASE("the run got somewhere: states, kicks and perception are in play",
          "[sim2d][determinism]") {
  SimConfig c;
  Sim sim(c, 42);
  for (int i = 0; i < 1000; ++i) {
    commandAll(sim);
    sim.step();
  }
  CHECK(sim.gameState() == GameState::Playing);
  CHECK(sim.state().stats[0].kicks + sim.state().stats[1].kicks > 0);
  // Reading perception or the state does not change the run.
  Sim x(c, 42), y(c, 42);
  for (int i = 0; i < 300; ++i) {
    commandAll(x), commandAll(y);
    for (int k = 0; k < 3; ++k) (void)x.perceive(0, 1);
    x.step(), y.step();
  }
  CHECK(x.stateHash() == y.stateHash());
  CHECK(x.perception(1, 2).pose == y.perception(1, 2).pose);
}
