// The matching rule of hot reload (docs/reload.md) on an Agent: unchanged nodes keep their
// state, a running unchanged skill keeps running without a new onStart, changed ones restart.
#include <libero/agent.hpp>

#include "reload/adopt.hpp"
#include "reload_agent.hpp"

#include <catch2/catch.hpp>

using namespace libero;
using namespace libero::test;

TEST_CASE("reload: a running unchanged skill keeps running; onStart is not called again",
          "[reload]") {
  Fixture f;
  f.script("A", {Status::Success});
  f.script("B", {Status::Running});
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(build(f, kBefore));
  agent.tick(0.0, nullptr);
  agent.tick(0.1, nullptr);
  REQUIRE(f.journal.str() == "start:A start:B run:B");
  // Edit: a third skill after B; A and B and the Sequence's own definition are unchanged.
  auto next = build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/><Act name="C"/></Sequence></BehaviorTree></root>)");
  std::size_t kept = agent.reloadProgram(next);
  CHECK(kept >= 2);
  f.journal.events.clear();
  agent.tick(0.2, nullptr);
  CHECK(f.journal.str() == "run:B");  // the same object, still running
  f.script("B", {Status::Success});
  agent.tick(0.3, nullptr);
  CHECK(f.journal.str() == "run:B run:B start:C");
}

TEST_CASE("reload: a changed running skill is halted and starts fresh", "[reload]") {
  Fixture f;
  f.script("A", {Status::Success});
  f.script("B", {Status::Running});
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(build(f, kBefore));
  agent.tick(0.0, nullptr);
  f.journal.events.clear();
  // B's own definition changes (a port value): it is not the same node any more.
  agent.reloadProgram(build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B" value="7"/></Sequence></BehaviorTree></root>)"));
  CHECK(f.journal.str() == "halt:B");
  f.journal.events.clear();
  agent.tick(0.1, nullptr);
  CHECK(f.journal.str() == "start:B");  // the Sequence kept its index: A is not run again
}

TEST_CASE("reload: the old program stays alive while a moved skill points into it", "[reload]") {
  Fixture f;
  f.script("B", {Status::Running});
  Agent agent(f.schema, f.params, 1);
  std::weak_ptr<const Program> first;
  {
    auto p = build(f, kBefore);
    first = p;
    agent.setProgram(p);
  }
  agent.tick(0.0, nullptr);
  agent.reloadProgram(build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/><Act name="C"/></Sequence></BehaviorTree></root>)"));
  CHECK_FALSE(first.expired());
  CHECK(agent.retainedPrograms() == 1);
  // A reload that changes every leaf moves none: nothing points into the first program any more.
  agent.reloadProgram(build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A" value="1"/><Act name="B" value="1"/></Sequence></BehaviorTree></root>)"));
  CHECK(first.expired());
  CHECK(agent.retainedPrograms() == 0);
  agent.tick(0.1, nullptr);
}

TEST_CASE("reload: a leaf moved under an arbitrator or a reactive parent keeps ticking correctly",
          "[reload]") {
  Fixture f;
  f.script("C", {Status::Success});
  f.script("B", {Status::Running});
  const char* xml = R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <ReactiveSequence><Check name="C"/><Act name="B"/></ReactiveSequence></BehaviorTree></root>)";
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(build(f, xml));
  agent.tick(0.0, nullptr);
  agent.reloadProgram(build(f, xml));
  f.journal.events.clear();
  agent.tick(0.1, nullptr);
  CHECK(f.journal.str() == "check:C run:B");
  f.script("C", {Status::Failure});
  agent.tick(0.2, nullptr);
  CHECK(f.journal.str() == "check:C run:B check:C halt:B");
}

TEST_CASE(
    "reload: a swap prepared ahead (an edit of the instance) keeps the same state as one made at "
    "the swap",
    "[reload]") {
  const char* edited = R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/><Act name="C"/></Sequence></BehaviorTree></root>)";
  std::string journals[2];
  std::size_t kept[2] = {0, 0};
  for (int ahead = 0; ahead < 2; ++ahead) {
    Started run;
    Fixture& f = run.f;
    Agent& agent = run.agent;
    auto next = build(f, edited);
    PreparedInstance prepared = editAhead(agent, run.before, next);
    CHECK(prepared.edit->plan->source[0] == 0);       // the root stays; A and B are grafted
    CHECK(prepared.edit->plan->source.back() == -1);  // C is new
    f.journal.events.clear();
    kept[ahead] = agent.reloadProgram(next, {}, ahead ? &prepared : nullptr);
    CHECK((prepared.edit->subtrees.front() == nullptr) == (ahead == 1));  // used only when asked to
    agent.tick(0.1, nullptr);
    f.script("B", {Status::Success});
    agent.tick(0.2, nullptr);
    journals[ahead] = f.journal.str();
  }
  CHECK(journals[0] == "run:B run:B start:C");
  CHECK(journals[1] == journals[0]);
  CHECK(kept[1] == kept[0]);
}

TEST_CASE(
    "reload: an edit made for another program is not applied; the swap matches by path instead",
    "[reload]") {
  Started run;
  Fixture& f = run.f;
  Agent& agent = run.agent;
  auto other = build(
      f,
      R"(<root main_tree_to_execute="M"><BehaviorTree ID="M"><Act name="B"/></BehaviorTree></root>)");
  auto next = build(f, kBefore);
  // Planned from `other`: the agent runs `before`, so the edit must not be used.
  PreparedInstance prepared = editAhead(agent, other, next);
  f.journal.events.clear();
  CHECK(agent.reloadProgram(next, {}, &prepared) >= 3);
  CHECK(prepared.edit->subtrees.front() != nullptr);
  agent.tick(0.1, nullptr);
  CHECK(f.journal.str() == "run:B");
}

TEST_CASE("reload: a running skill under a SubTree whose remapping changed restarts", "[reload]") {
  auto tree = [](const char* key) {
    return std::string(R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><SubTree ID="S" v="{)") +
           key + R"(}"/></Sequence></BehaviorTree>
  <BehaviorTree ID="S"><Act name="B" value="{v}"/></BehaviorTree></root>)";
  };
  Fixture f;
  f.script("A", {Status::Success});
  f.script("B", {Status::Running});
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(build(f, tree("x")));
  agent.tick(0.0, nullptr);
  REQUIRE(f.journal.str() == "start:A start:B");
  f.journal.events.clear();
  // The same text again: B's element and binding are unchanged, it keeps running.
  agent.reloadProgram(build(f, tree("x")));
  agent.tick(0.1, nullptr);
  CHECK(f.journal.str() == "run:B");
  f.journal.events.clear();
  // Only the call site changes: B's own element is the same, but it now reads {y}.
  agent.reloadProgram(build(f, tree("y")));
  CHECK(f.journal.str() == "halt:B");
  f.journal.events.clear();
  agent.tick(0.2, nullptr);
  CHECK(f.journal.str() == "start:B");
}
