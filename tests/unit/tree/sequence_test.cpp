#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace libero;
using libero::test::Fixture;

TEST_CASE("Sequence resumes at the running child and succeeds when all succeed", "[tree][sequence]") {
  Fixture f;
  REQUIRE(f.load(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><Act name="A"/><Act name="B"/></Sequence></BehaviorTree></root>)"));
  f.script("B", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B run:B");
}

TEST_CASE("Sequence halts the running child's siblings on failure", "[tree][sequence]") {
  Fixture f;
  REQUIRE(f.load(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><Act name="A"/><Act name="B"/></Sequence></BehaviorTree></root>)"));
  f.script("B", {Status::Failure});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A start:B");
}
