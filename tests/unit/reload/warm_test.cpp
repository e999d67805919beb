// What the swap warms (reload/warm.hpp, docs/reload.md "The swap"): the lines of a range, a cap,
// each fresh node's object with its robot's edit, and once per plan what the fresh nodes' ticks
// read of the new program (Program::tickMemory).
#include <libero/program.hpp>

#include "reload_agent.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

using namespace libero;
using namespace libero::test;

TEST_CASE("reload: the swap's warm list names every cache line a range touches, and no other",
          "[reload]") {
  alignas(64) char buffer[256] = {};
  WarmList w;
  w.add(buffer + 60, 10);  // crosses a line boundary
  CHECK(w.size() == 2);
  w.add(buffer + 128, 64);  // exactly one line
  CHECK(w.size() == 3);
  w.add(nullptr, 64);  // an empty vector's data
  w.add(buffer, 0);
  CHECK(w.size() == 3);
  // Never more than its cap, however much is asked.
  std::vector<char> big((WarmList::kMaxLines + 10) * WarmList::kLine);
  w.add(big.data(), big.size());
  CHECK(w.size() == WarmList::kMaxLines);
}

TEST_CASE(
    "reload: the swap warms each fresh node's object, and once per plan what it reads of "
    "the new program",
    "[reload]") {
  Fixture f;
  f.script("E", {Status::Running});
  auto tree = [](int value) {
    return R"(<root><BehaviorTree ID="M"><Sequence><Check name="c"/><Act name="E" value=")" +
           std::to_string(value) + R"("/></Sequence></BehaviorTree></root>)";
  };
  auto program = build(f, tree(0));
  auto next = build(f, tree(1));
  auto plan = planEdit(*program, *next, {});
  REQUIRE(plan);
  REQUIRE(plan->replaces.size() == 1);  // E, whose value changed
  auto edit = prepareEdit(plan, *next);
  REQUIRE(edit);
  auto lineOf = [](const void* p) {
    return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(p) &
                                         ~(WarmList::kLine - 1));
  };
  auto listed = [&](const WarmList& w, const void* p) {
    return std::find(w.lines().begin(), w.lines().end(), lineOf(p)) != w.lines().end();
  };
  WarmList shared, robot;
  warmPlan(*plan, *program, shared);
  warmEdit(*edit, robot);
  // E's binding and its literal `value`, in the new program: with the plan, not with each robot.
  std::vector<const void*> read;
  next->tickMemory(*next->nodes()[plan->replaces[0].fresh], [&](const void* p, std::size_t bytes) {
    if (bytes > 0) read.push_back(p);
  });
  REQUIRE(read.size() == 2);
  for (const void* p : read) {
    CHECK(listed(shared, p));
    CHECK_FALSE(listed(robot, p));
  }
  // The fresh E itself, from the start of its object, with this robot's edit.
  CHECK(listed(robot, dynamic_cast<const void*>(edit->subtrees[0].get())));
}

TEST_CASE("reload: Program::tickMemory names the bindings and literals a subtree's ticks read",
          "[reload]") {
  Fixture f;
  auto program = build(f, R"(<root><BehaviorTree ID="M"><Sequence><Sleep msec="250"/>)"
                          R"(<Sequence><Sleep msec="500"/></Sequence></Sequence>)"
                          R"(</BehaviorTree></root>)");
  // Below the root, in pre-order: the first Sleep's binding and literal, then the inner
  // Sequence's Sleep's.
  std::vector<std::int64_t> literals;
  std::size_t ranges = 0;
  auto collect = [&](const void* p, std::size_t bytes) {
    if (bytes == 0) return;  // a node without ports
    ++ranges;
    // A literal is one Value; a binding array is a whole number of bindings, never that size.
    static_assert(sizeof(Value) % sizeof(PortBinding) != 0);
    if (bytes == sizeof(Value))
      literals.push_back(std::get<std::int64_t>(*static_cast<const Value*>(p)));
  };
  program->tickMemory(*program->nodes()[1], collect);
  CHECK(ranges == 4);  // two binding arrays, two literals
  CHECK(literals == std::vector<std::int64_t>{250, 500});

  literals.clear();
  ranges = 0;
  program->tickMemory(*program->nodes()[3], collect);  // the inner Sequence: its Sleep only
  CHECK(literals == std::vector<std::int64_t>{500});

  auto other = build(f, R"(<root><BehaviorTree ID="M"><Sleep msec="1"/></BehaviorTree></root>)");
  ranges = 0;
  program->tickMemory(*other->nodes()[0], collect);  // not this program's node
  CHECK(ranges == 0);
}

TEST_CASE("reload: a fresh state machine or arbitrator names its tables among what its tick reads",
          "[reload]") {
  Fixture f;
  auto program = build(f, R"(<root main_tree_to_execute="T"><BehaviorTree ID="T"><Sequence>
      <SubTree ID="M"/><SubTree ID="P"/></Sequence></BehaviorTree>
    <StateMachine ID="M">
      <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
      <State name="b"><Action><Act name="B"/></Action></State>
    </StateMachine>
    <Arbitrator ID="P" policy="finish_plan">
      <Option name="Left" invoke="true"><Act name="L"/></Option>
      <Option name="Right" invoke="true"><Act name="R"/></Option>
    </Arbitrator></root>)");
  auto ranges = [&](std::string_view id) {
    std::size_t n = 0;
    for (const NodeInfo* node : program->nodes())
      if (node->id() == id)
        program->tickMemory(*node, [&](const void*, std::size_t bytes) { n += bytes > 0; });
    return n;
  };
  // Every Act below: its `value` port's binding and default literal.
  // The machine: its spec, its states, state a's transition, and Act B.
  CHECK(ranges("M") == 3 + 2);
  // The arbitrator: its spec, its options, and Acts L and R.
  CHECK(ranges("P") == 2 + 2 * 2);
}
