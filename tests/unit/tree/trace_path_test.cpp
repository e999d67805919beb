// activePath and describeActive (docs/trees.md, "Inspecting a running tree").
#include "tree/trace_path.hpp"
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("activePath lists the running nodes in pre-order", "[tree][trace]") {
  Fixture f;
  load(f, "<Sequence name=\"Attack\"><Act name=\"Done\"/><Act name=\"ApproachBall\"/></Sequence>");
  f.script("ApproachBall", {Status::Running});
  f.tick();
  auto path = activePath(f.root());
  REQUIRE(path.size() == 3);
  CHECK(path[0]->info().name() == "Main");
  CHECK(path[1]->info().name() == "Attack");
  CHECK(path[2]->info().name() == "ApproachBall");
}

TEST_CASE("describeActive leaves out unnamed built-in nodes and keeps subtrees and skills",
          "[tree][trace]") {
  Fixture f;
  REQUIRE(f.load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence><Fallback name="Attack"><Inverter><SubTree ID="Approach"/></Inverter></Fallback></Sequence></BehaviorTree>
    <BehaviorTree ID="Approach"><ReactiveSequence><Check/><Act name="ApproachBall"/></ReactiveSequence></BehaviorTree>
  </root>)"));
  f.script("ApproachBall", {Status::Running});
  f.tick();
  CHECK(describeActive(f.root()) == "Main/Attack/Approach/ApproachBall");
}

TEST_CASE("describeActive separates parallel running branches", "[tree][trace]") {
  Fixture f;
  load(f, "<Parallel name=\"Play\"><Act name=\"Walk\"/><Act name=\"Look\"/></Parallel>");
  f.script("Walk", {Status::Running});
  f.script("Look", {Status::Running});
  f.tick();
  CHECK(describeActive(f.root()) == "Main/Play/Walk | Main/Play/Look");
}

TEST_CASE("describeActive is empty when nothing runs", "[tree][trace]") {
  Fixture f;
  load(f, "<Act/>");
  f.tick();
  CHECK(describeActive(f.root()).empty());
  CHECK(activePath(f.root()).empty());
}
