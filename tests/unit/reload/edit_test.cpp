// Hot reload edits the running instance in place (docs/reload.md, "The swap"): an edit made
// ahead on the worker touches only what changed; every other node keeps its very object and
// state, and the matching rule's outcome is the one a full match at the swap gives.
#include <libero/agent.hpp>

#include "reload_agent.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace libero;
using namespace libero::test;

namespace {

// `groups` sequences of four skills under a ReactiveSequence (all tick every cycle), then the
// running skill `E` whose `value` is `edit`; `extra` goes into the first sequence.
std::string big(int groups, int edit, const std::string& extra = {}) {
  std::ostringstream x;
  x << R"(<root main_tree_to_execute="M"><BehaviorTree ID="M"><ReactiveSequence name="top">)";
  for (int i = 0; i < groups; ++i) {
    x << "<Sequence name=\"s" << i << "\">";
    for (int k = 0; k < 4; ++k) x << "<Check name=\"c" << i << "_" << k << "\"/>";
    if (i == 0) x << extra;
    x << "</Sequence>";
  }
  x << "<Act name=\"E\" value=\"" << edit << "\"/></ReactiveSequence></BehaviorTree></root>";
  return x.str();
}

// An agent that ticked big(groups, 0) once: E is running.
struct RunningBig {
  Fixture f;
  Agent agent{f.schema, f.params, 1};
  std::shared_ptr<const Program> program;
  explicit RunningBig(int groups) {
    f.script("E", {Status::Running});
    program = build(f, big(groups, 0));
    agent.setProgram(program);
    agent.tick(0.0, nullptr);
  }
};

struct Node {
  const Behavior* object;
  std::string path;
  Status status;
};
std::vector<Node> nodes(Agent& agent) {
  std::vector<Node> out;
  forEachNode(*agent.root(), [&](const Behavior& b, int) {
    out.push_back({&b, b.info().path(), b.status()});
  });
  return out;
}

}  // namespace

TEST_CASE("reload: editing one node of a big tree keeps every other node's object and state",
          "[reload]") {
  RunningBig run(30);
  Fixture& f = run.f;
  Agent& agent = run.agent;
  agent.tick(0.1, nullptr);
  const std::vector<Node> before = nodes(agent);
  REQUIRE(before.size() == 2 + 30 * 5 + 1);  // the tree M, the ReactiveSequence, ..., E

  auto next = build(f, big(30, 1));
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  CHECK(prepared.edit->plan->replaces.size() == 1);  // E, and nothing else
  f.journal.events.clear();
  const std::size_t kept = agent.reloadProgram(next, {}, &prepared);
  CHECK(kept == before.size() - 1);
  CHECK(f.journal.str() == "halt:E");                 // the old E ran: its onHalted ran
  CHECK(prepared.edit->subtrees.front() == nullptr);  // the prepared edit was applied

  const std::vector<Node> after = nodes(agent);
  REQUIRE(after.size() == before.size());
  for (std::size_t i = 0; i + 1 < after.size(); ++i) {
    INFO(before[i].path);
    CHECK(after[i].object == before[i].object);
    CHECK(after[i].status == before[i].status);
  }
  CHECK(after.back().object != before.back().object);
  CHECK(after.back().path == "M/top/E");
  CHECK(agent.program() == next);
  CHECK(agent.retainedPrograms() == 1);  // every node but E is the first program's

  f.journal.events.clear();
  agent.tick(0.2, nullptr);
  CHECK(f.journal.count("check:c29_3") == 1);   // the conditions kept ticking
  CHECK(f.journal.events.back() == "start:E");  // the new E starts fresh
}

TEST_CASE("reload: an edit makes only the fresh subtrees it puts in, not the whole program",
          "[reload]") {
  Fixture f;
  f.script("E", {Status::Running});
  // The leaves of big() through factories that count the objects they make.
  int made = 0;
  for (const std::string id : {"Check", "Act"}) {
    NodeKind kind = *f.registry.find(id);
    kind.manifest.id = "Counted" + id;
    NodeFactory make = kind.factory;
    kind.factory = [&made, make](NodeConfig& c) {
      ++made;
      return make(c);
    };
    REQUIRE(f.registry.add(kind));
  }
  auto counted = [](std::string xml) {
    for (const std::string id : {"Check", "Act"})
      for (std::size_t at = 0; (at = xml.find("<" + id + " ", at)) != std::string::npos; ++at)
        xml.replace(at + 1, id.size(), "Counted" + id);
    return xml;
  };
  auto program = build(f, counted(big(30, 0)));
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(program);
  agent.tick(0.0, nullptr);
  auto next = build(f, counted(big(30, 1)));
  auto plan = planEdit(*program, *next, {});
  REQUIRE(plan);

  made = 0;
  PreparedInstance prepared;
  prepared.from = program.get();
  prepared.edit = prepareEdit(plan, *next);
  REQUIRE(prepared.edit);
  CHECK(made == 1);  // E, of 121 leaves
  prepared.fromLineage = agent.lineage();
  prepared.lineage = editedLineage(*plan, program, *agent.lineage());
  CHECK(agent.reloadProgram(next, {}, &prepared) == 2 + 30 * 5);  // every node but E kept
  CHECK(made == 1);  // the prepared edit was applied: no instance made at the swap
  CHECK(agent.root()->children().front()->children().back()->info().path() == "M/top/E");
}

TEST_CASE("reload: an edited running node restarts; its onHalted runs", "[reload]") {
  Started run;
  Fixture& f = run.f;
  Agent& agent = run.agent;
  const Behavior* a = agent.root()->children()[0]->children()[0].get();
  auto next = build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B" value="7"/></Sequence></BehaviorTree></root>)");
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  CHECK(f.journal.str() == "halt:B");
  CHECK(agent.root()->children()[0]->children()[0].get() == a);
  f.journal.events.clear();
  agent.tick(0.1, nullptr);
  CHECK(f.journal.str() == "start:B");  // the Sequence kept its index: A is not run again
}

TEST_CASE("reload: a node added to a Sequence keeps its siblings' objects and state", "[reload]") {
  Started run;
  Fixture& f = run.f;
  Agent& agent = run.agent;
  const Behavior* sequence = agent.root()->children()[0].get();
  const Behavior* b = sequence->children()[1].get();
  // The Sequence's own definition changes (its children are part of it): it is a fresh object
  // (its control state restarts); A and B are matched on their own and grafted into it.
  auto next = build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/><Act name="C"/></Sequence></BehaviorTree></root>)");
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  CHECK(prepared.edit->plan->grafts.size() == 2);
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  CHECK(f.journal.str().empty());  // nothing halted
  const Behavior* now = agent.root()->children()[0].get();
  CHECK(now != sequence);
  REQUIRE(now->children().size() == 3);
  CHECK(now->children()[1].get() == b);
  agent.tick(0.1, nullptr);
  f.script("B", {Status::Success});
  agent.tick(0.2, nullptr);
  CHECK(f.journal.str() == "run:B run:B start:C");
}

TEST_CASE("reload: two edits in a row edit the instance the first one left", "[reload]") {
  RunningBig run(5);
  Fixture& f = run.f;
  Agent& agent = run.agent;
  const std::vector<Node> start = nodes(agent);
  std::weak_ptr<const Program> first;
  {
    auto next = build(f, big(5, 1));
    first = next;
    PreparedInstance prepared = editAhead(agent, agent.program(), next);
    agent.reloadProgram(next, {}, &prepared);
  }
  agent.tick(0.1, nullptr);
  // The second edit adds a condition to s0: s0 is replaced, its conditions grafted into the
  // fresh s0; E (made by the first edit's program) stays.
  auto next = build(f, big(5, 1, R"(<Check name="added"/>)"));
  const Behavior* e = agent.root()->children()[0]->children().back().get();
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  CHECK(prepared.edit->plan->replaces.size() == 1);
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  CHECK(f.journal.str().empty());
  CHECK(prepared.edit->subtrees.front() == nullptr);  // applied, not matched afresh
  const std::vector<Node> now = nodes(agent);
  REQUIRE(now.size() == start.size() + 1);
  CHECK(now.back().object == e);
  CHECK(now[0].object == start[0].object);
  CHECK(now[2].object != start[2].object);  // s0
  CHECK(now[3].object == start[3].object);  // its first condition
  CHECK(now[7].path == "M/top/s0/added");
  CHECK(now[8].object == start[7].object);  // s1
  CHECK(agent.retainedPrograms() == 2);     // the first program, and the one that made E
  CHECK_FALSE(first.expired());
  f.journal.events.clear();
  agent.tick(0.2, nullptr);
  CHECK(f.journal.events.back() == "run:E");  // still the same run
  CHECK(f.journal.count("start:E") == 0);
}

TEST_CASE("reload: a program is released once no node it made is left", "[reload]") {
  RunningBig run(3);
  Fixture& f = run.f;
  Agent& agent = run.agent;
  std::weak_ptr<const Program> madeE;
  for (int edit = 1; edit <= 3; ++edit) {
    auto next = build(f, big(3, edit));
    PreparedInstance prepared = editAhead(agent, agent.program(), next);
    agent.reloadProgram(next, {}, &prepared);
    CHECK(agent.retainedPrograms() == 1);  // the first program (all but E); E is the current's
    // The program that made the previous E is only held by what the swap let go of.
    if (edit > 1) CHECK_FALSE(madeE.expired());
    prepared = {};  // as the reloader's worker releases it
    if (edit > 1) CHECK(madeE.expired());
    madeE = next;
    agent.tick(0.1 * edit, nullptr);
  }
}

TEST_CASE("reload: an edit prepared for another instance is not applied; the swap matches anew",
          "[reload]") {
  RunningBig run(2);
  Fixture& f = run.f;
  Agent& agent = run.agent;
  auto next = build(f, big(2, 1));
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  // Made for an instance of another lineage (one that went through other reloads).
  prepared.fromLineage = std::make_shared<const ProgramLineage>();
  const Behavior* c = agent.root()->children()[0]->children()[0]->children()[0].get();
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  CHECK(prepared.edit->subtrees.front() != nullptr);  // not used
  CHECK(f.journal.str() == "halt:E");                 // the matching rule, by path
  CHECK(agent.root()->children()[0]->children()[0]->children()[0].get() == c);  // moved leaf
  CHECK(agent.program() == next);
}

TEST_CASE(
    "reload: an edit prepared for a fresh instance fits another fresh instance of the program "
    "(a role swap between the snapshot and the swap)",
    "[reload]") {
  RunningBig run(2);
  Fixture& f = run.f;
  Agent& agent = run.agent;
  auto next = build(f, big(2, 1));
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  agent.setProgram(run.program);  // the role swap: a new, fresh instance
  agent.tick(0.1, nullptr);
  const std::vector<Node> before = nodes(agent);
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  CHECK(prepared.edit->subtrees.front() == nullptr);  // used: the edit was applied in place
  CHECK(f.journal.str() == "halt:E");
  const std::vector<Node> after = nodes(agent);
  REQUIRE(after.size() == before.size());
  for (std::size_t k = 0; k + 1 < after.size(); ++k) CHECK(after[k].object == before[k].object);
  CHECK(agent.program() == next);
}

TEST_CASE("reload: an edit whose nodes are not where the plan says changes nothing", "[reload]") {
  Fixture f;
  f.script("E", {Status::Running});
  Agent agent(f.schema, f.params, 1);
  auto a = build(f, big(2, 0));
  auto b = build(f, big(3, 0));  // another shape
  auto next = build(f, big(2, 1));
  agent.setProgram(b);
  agent.tick(0.0, nullptr);
  auto plan = planEdit(*a, *next, {});
  REQUIRE(plan);
  auto edit = prepareEdit(plan, *next);
  std::unique_ptr<Behavior> root = b->instantiate();
  const Behavior* before = root.get();
  TickContext ctx;
  // The plan names the old E at M/top, child 2: in b's instance that is s2.
  CHECK_FALSE(applyEdit(root, *edit, *a, ctx));
  CHECK(root.get() == before);
  CHECK(edit->subtrees.front() != nullptr);
}

TEST_CASE("reload: a state machine is always a fresh object; its unchanged actions are grafted",
          "[reload]") {
  Fixture f;
  f.script("Go", {Status::Running});
  auto machine = [&](const std::string& transition) {
    return build(f, R"(<root main_tree_to_execute="M">
  <BehaviorTree ID="M"><Sequence><SubTree ID="Play"/></Sequence></BehaviorTree>
  <StateMachine ID="Play">
    <InitialState name="go">)" +
                        transition + R"(<Action><Act name="Go"/></Action></InitialState>
    <TargetState name="stop"><Action><AlwaysSuccess/></Action></TargetState>
  </StateMachine></root>)");
  };
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(machine(""));
  agent.tick(0.0, nullptr);
  const Behavior* option = agent.root()->children()[0]->children()[0].get();
  const Behavior* go = option->children()[0].get();
  // The transition is part of the definition, not of the call site's fingerprint.
  auto next = machine(R"(<Transition><Goto state="stop" if="state_time >= 0.15"/></Transition>)");
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  const Behavior* now = agent.root()->children()[0]->children()[0].get();
  CHECK(now != option);                     // made from the new definition
  CHECK(now->children()[0].get() == go);    // the running action kept
  CHECK(now->status() == Status::Running);  // its state carried over
  agent.tick(0.1, nullptr);
  CHECK(f.journal.str() == "run:Go");
  agent.tick(0.2, nullptr);  // the new transition fires
  CHECK(f.journal.str() == "run:Go halt:Go");
}

TEST_CASE("reload: an edit inside a grafted subtree is made before the subtree moves", "[reload]") {
  Fixture f;
  f.script("E", {Status::Running});
  auto tree = [&](const std::string& top, const std::string& inner) {
    return build(f, R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <ReactiveSequence name="top"><Sequence name="s0"><Check name="a"/></Sequence>
    <Sequence name="s1"><Sequence name="n"><Check name="b"/><Act name="E"/>)" +
                        inner + "</Sequence></Sequence>" + top +
                        "</ReactiveSequence></BehaviorTree></root>");
  };
  Agent agent(f.schema, f.params, 1);
  agent.setProgram(tree("", ""));
  agent.tick(0.0, nullptr);
  const std::vector<Node> before = nodes(agent);  // M, top, s0, a, s1, n, b, E
  REQUIRE(before.size() == 8);
  // Both `top` and `n` gain a child: both are fresh; s0 and s1 are grafted into the new top,
  // b and E into the new n, which is put in place inside s1 before s1 moves.
  auto next = tree(R"(<Check name="z"/>)", R"(<Check name="c"/>)");
  PreparedInstance prepared = editAhead(agent, agent.program(), next);
  CHECK(prepared.edit->plan->replaces.size() == 2);
  CHECK(prepared.edit->plan->grafts.size() == 4);
  f.journal.events.clear();
  agent.reloadProgram(next, {}, &prepared);
  CHECK(f.journal.str().empty());  // E is not halted
  CHECK(prepared.edit->subtrees.front() == nullptr);
  const std::vector<Node> now = nodes(agent);
  REQUIRE(now.size() == 10);  // M, top, s0, a, s1, n, b, E, c, z
  CHECK(now[0].object == before[0].object);
  CHECK(now[1].object != before[1].object);
  for (std::size_t i : {2, 3, 4, 6, 7}) {
    INFO(before[i].path);
    CHECK(now[i].object == before[i].object);
  }
  CHECK(now[5].object != before[5].object);
  CHECK(now[8].path == "M/top/s1/n/c");
  CHECK(now[9].path == "M/top/z");
  agent.tick(0.1, nullptr);
  CHECK(f.journal.count("run:E") == 1);
  CHECK(f.journal.count("start:E") == 0);
}
