// Format-level differences from BehaviorTree.CPP that docs/trees.md lists (§10).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("Literals are parsed whole-text: 12abc is not an int", "[tree][load][difference]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<Repeat num_cycles=\"12abc\"><Act/></Repeat>")));
  CHECK_THAT(f.diag.str(),
             Catch::Contains("test.xml:2:9") && Catch::Contains("'12abc' is not a valid int"));
}

TEST_CASE("Duplicate definition IDs are load errors", "[tree][load][difference]") {
  Fixture f;
  CHECK_FALSE(
      f.load("<root BTCPP_format=\"4\" main_tree_to_execute=\"A\">\n<BehaviorTree "
             "ID=\"A\"><Act/></BehaviorTree>\n"
             "<BehaviorTree ID=\"A\"><Act/></BehaviorTree></root>"));
  CHECK_THAT(f.diag.str(),
             Catch::Contains("test.xml:3:") && Catch::Contains("duplicate definition ID 'A'"));
}

TEST_CASE("Type clashes: a second strong type on an entry is a load error at its use",
          "[tree][load][difference]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt(
      "<Sequence>\n<Switch2 variable=\"{x}\" case_1=\"a\" "
      "case_2=\"b\"><Act/><Act/><Act/></Switch2>\n"
      "<Copy in=\"{x}\"/>\n<Parallel success_count=\"{x}\"><Act/></Parallel></Sequence>")));
  CHECK_THAT(f.diag.str(),
             Catch::Contains("test.xml:4:") && Catch::Contains("blackboard entry 'x'"));
}

TEST_CASE("World keys are visible in every subtree without remapping", "[tree][load][difference]") {
  Fixture f;
  f.schema.declare("ball_distance", ValueType::Double, Scope::World);
  REQUIRE(f.load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><SubTree ID="Inner"/></BehaviorTree>
    <BehaviorTree ID="Inner"><Copy in="{ball_distance}" out="{d}"/></BehaviorTree></root>)"));
  f.blackboard->set<double>(f.schema.find("ball_distance"), 2.0);
  CHECK(f.tick() == Status::Success);
  CHECK(f.blackboard->value(f.schema.find("Main/Inner/d")) == Value(3.0));
}
