// Conditions and utilities written as Lua expressions. Until the Lua compiler is in this build
// these tests return early with a warning (scriptsAvailable()).
#include <catch2/catch.hpp>

#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;

#define REQUIRE_SCRIPTS()                                                \
  if (!scriptsAvailable()) {                                             \
    WARN("scripts are not available in this build: [lua] test not run"); \
    return;                                                              \
  }

TEST_CASE("lua: invoke and commit expressions decide the intention", "[bdi][lua]") {
  REQUIRE_SCRIPTS();
  Fixture f;
  f.schema.declare("distance", ValueType::Double, Scope::World);
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="priority">
    <Option name="Near" invoke="distance &lt; 1" commit="distance &lt; 2"><Act name="BodyN"/></Option>
    <Option name="Far" invoke="true"><Act name="BodyF"/></Option></Arbitrator>)")));
  INFO(f.diag.str());
  const SlotId d = f.schema.find("distance");
  f.blackboard->set(d, 3.0);
  f.tick();
  CHECK(f.root().detail() == "Far");
  f.blackboard->set(d, 0.5);
  f.tick();
  CHECK(f.root().detail() == "Near");
  f.blackboard->set(d, 1.5);  // invoke false, commit true
  f.tick();
  CHECK(f.root().detail() == "Near");
  f.blackboard->set(d, 2.5);
  f.tick();
  CHECK(f.root().detail() == "Far");
}

TEST_CASE("lua: utility expressions with a margin", "[bdi][lua]") {
  REQUIRE_SCRIPTS();
  Fixture f;
  f.schema.declare("x", ValueType::Double, Scope::World);
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="utility" margin="0.5">
    <Option name="Up" invoke="true" utility="x"><Act name="U"/></Option>
    <Option name="Down" invoke="true" utility="-x"><Act name="D"/></Option></Arbitrator>)")));
  returns(f, "U", Status::Running);
  returns(f, "D", Status::Running);
  const SlotId x = f.schema.find("x");
  f.blackboard->set(x, 1.0);
  f.tick();
  CHECK(f.root().detail() == "Up");
  f.blackboard->set(x, -0.2);  // Down 0.2 vs Up -0.2: within the margin
  f.tick();
  CHECK(f.root().detail() == "Up");
  f.blackboard->set(x, -0.3);
  f.tick();
  CHECK(f.root().detail() == "Down");
}
