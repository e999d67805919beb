// Random: i_t = i_{t-1} if committed, else drawn from A_t with probability proportional to the
// weights, from the run's seeded source (ctx.rng).
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

#include <map>

using namespace libero;
using namespace libero::test;

namespace {

const char* kWeighted = R"(<Arbitrator ID="Mix" policy="random">
  <Option name="A" weight="1"><Invoke><Check name="CA"/></Invoke><Act name="BodyA"/></Option>
  <Option name="B" weight="3" invoke="true"><Act name="BodyB"/></Option>
  <Option name="C" weight="4"><Invoke><Check name="CC"/></Invoke><Act name="BodyC"/></Option>
</Arbitrator>)";

// Counts the intention picked on each of `n` fresh selections (bodies succeed at once, so the
// commitment is false on the next tick and every tick draws anew).
std::map<std::string, int> draw(Fixture& f, int n) {
  std::map<std::string, int> count;
  for (int i = 0; i < n; ++i) {
    f.tick();
    ++count[f.root().detail()];
  }
  return count;
}

}  // namespace

TEST_CASE("random: the draw is proportional to the weights among applicable options only",
          "[bdi][random]") {
  Fixture f;
  REQUIRE(f.load(doc(kWeighted)));
  set(f, "CA", true);
  set(f, "CC", false);  // C (weight 4) is never applicable: A : B = 1 : 3
  auto count = draw(f, 4000);
  CHECK(count.count("C") == 0);
  CHECK(count["A"] + count["B"] == 4000);
  CHECK(count["A"] == Approx(1000).margin(120));
  CHECK(count["B"] == Approx(3000).margin(120));
}

TEST_CASE("random: draws come from the run's seeded source and are reproducible", "[bdi][random]") {
  auto run = [](std::uint64_t seed) {
    Fixture f;
    REQUIRE(f.load(doc(kWeighted)));
    f.rng.seed(seed);
    std::string seq;
    for (int i = 0; i < 40; ++i) {
      f.tick();
      seq += f.root().detail();
    }
    return seq;
  };
  CHECK(run(7) == run(7));
  CHECK(run(7) != run(8));
}

TEST_CASE("random: a committed intention is kept without drawing", "[bdi][random]") {
  Fixture f;
  RecordingTrace trace;
  REQUIRE(f.load(doc(kWeighted)));
  f.ctx.trace = &trace;
  for (const char* b : {"BodyA", "BodyB", "BodyC"}) returns(f, b, Status::Running);
  f.tick();
  const std::string first = f.root().detail();
  for (int i = 0; i < 50; ++i) f.tick();
  CHECK(f.root().detail() == first);
  CHECK(trace.changes.size() == 1);
  CHECK(trace.lastReason().find("drawn among 3 applicable options") != std::string::npos);
}

TEST_CASE("random: the arbitrator's invocation is OR invoc_o", "[bdi][random][generic]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="random">
    <Option name="A" weight="2"><Invoke><Check name="CA"/></Invoke><Act/></Option></Arbitrator>)")));
  auto& a = dynamic_cast<Arbitrator&>(f.root());
  set(f, "CA", false);
  CHECK_FALSE(a.invocation(f.ctx));
  CHECK(f.tick() == Status::Failure);
  set(f, "CA", true);
  CHECK(a.invocation(f.ctx));
}

TEST_CASE("random: without a random source the first applicable option is taken, and reported once",
          "[bdi][random]") {
  Fixture f;
  REQUIRE(f.load(doc(kWeighted)));
  struct Errors final : TraceSink {
    int n = 0;
    void error(const NodeInfo*, std::string_view) override { ++n; }
  } errors;
  f.ctx.trace = &errors;
  f.ctx.rng = nullptr;
  set(f, "CA", false);
  f.tick();
  f.tick();
  CHECK(f.root().detail() == "B");
  CHECK(errors.n == 1);
}
