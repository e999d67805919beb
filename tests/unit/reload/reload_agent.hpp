#pragma once
// Agent-level helpers of the reload tests: programs built from XML text, an agent that started
// running one, and the swap the reloader's worker prepares for an agent.
#include <libero/agent.hpp>

#include "reload/edit.hpp"
#include "support/fixtures.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>

namespace libero::test {

inline std::shared_ptr<const Program> build(Fixture& f, const std::string& xml) {
  Diagnostics diag;
  Document doc = readXml(xml, "reload.xml", diag);
  auto p = buildProgram(f.registry, f.schema, f.params, {doc}, "", diag);
  INFO(diag.str());
  REQUIRE(p);
  return p;
}

inline const char* kBefore = R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/></Sequence></BehaviorTree></root>)";

// An agent that ran kBefore once: A succeeded, B is running.
struct Started {
  Fixture f;
  Agent agent{f.schema, f.params, 1};
  std::shared_ptr<const Program> before;
  Started() {
    f.script("A", {Status::Success});
    f.script("B", {Status::Running});
    before = build(f, kBefore);
    agent.setProgram(before);
    agent.tick(0.0, nullptr);
  }
};

// The swap the reloader's worker prepares: an edit of `agent`'s instance, planned from `from`
// (the agent's program, unless a test wants a plan that does not fit).
inline PreparedInstance editAhead(const Agent& agent, const std::shared_ptr<const Program>& from,
                                  const std::shared_ptr<const Program>& next) {
  PreparedInstance prepared;
  auto plan = planEdit(*from, *next, {});
  REQUIRE(plan);
  prepared.from = from.get();
  prepared.edit = prepareEdit(plan, *next);
  REQUIRE(prepared.edit);
  prepared.fromLineage = agent.lineage();
  prepared.lineage = editedLineage(*plan, from, *agent.lineage());
  return prepared;
}

}  // namespace libero::test
