// Team messages: delay, loss, size limit, one cycle in the inbox.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace sim2d_test;

TEST_CASE("team messages arrive after the configured delay", "[sim2d][team]") {
  SimConfig c = frozenConfig(3);
  c.teamChannel.delay = 0.2;
  c.teamChannel.loss = 0.0;
  Sim sim(c, 1);
  sim.step();
  const double sentAt = sim.time();
  REQUIRE(sim.send(0, 0, {1, 2, 3}));
  int steps = 0;
  while (sim.receive(0, 1).empty() && steps < 100) {
    sim.step();
    ++steps;
    if (sim.receive(0, 1).empty()) CHECK(sim.time() < sentAt + 0.2 - 1e-9);
  }
  const double arrival = sim.time();
  CHECK(arrival >= sentAt + 0.2 - 1e-9);
  CHECK(arrival < sentAt + 0.2 + sim.dt());
  CHECK(steps == 6);  // 0.2 s at 30 Hz
  REQUIRE(sim.receive(0, 1).size() == 1);
  REQUIRE(sim.receive(0, 2).size() == 1);
  const TeamMessage& m = sim.receive(0, 1)[0];
  CHECK(m.from == 0);
  CHECK(m.sentAt == sentAt);
  CHECK(m.bytes == std::vector<std::uint8_t>{1, 2, 3});
  CHECK(sim.receive(0, 0).empty());                              // not to the sender
  for (int r = 0; r < 3; ++r) CHECK(sim.receive(1, r).empty());  // not to the opponents
  sim.step();
  CHECK(sim.receive(0, 1).empty());  // delivered messages stay one cycle
}

TEST_CASE("team messages are dropped at the configured loss rate", "[sim2d][team]") {
  SimConfig c = frozenConfig(7);
  c.teamChannel.loss = 0.3;
  c.teamChannel.delay = 0.0;
  Sim sim(c, 2);
  int received = 0;
  const int sends = 2000;
  for (int i = 0; i < sends; ++i) {
    sim.send(1, 3, {static_cast<std::uint8_t>(i)});
    sim.step();
    for (int r = 0; r < 7; ++r) received += static_cast<int>(sim.receive(1, r).size());
  }
  const double rate = static_cast<double>(received) / (sends * 6.0);
  CHECK(rate == Approx(0.7).margin(0.02));
  CHECK(sim.teamChannel().dropped() == static_cast<std::uint64_t>(sends * 6 - received));
}

TEST_CASE("oversized team messages are refused", "[sim2d][team]") {
  SimConfig c = frozenConfig(2);
  c.teamChannel.maxBytes = 16;
  Sim sim(c, 1);
  CHECK_FALSE(sim.send(0, 0, std::vector<std::uint8_t>(17, 0)));
  CHECK(sim.send(0, 0, std::vector<std::uint8_t>(16, 0)));
  CHECK(sim.teamChannel().sent() == 1);
}
