#include "support/fixtures.hpp"

#include <libero/world_keys.hpp>

namespace libero::test {

namespace {

Journal* gJournal = nullptr;  // the fixture being built; set by Fixture's constructor

// A stateful skill whose results come from the journal's script for its instance name.
// Ports: an optional `value` input (any) so tests can bind keys.
class ScriptedAction final : public Skill {
 public:
  explicit ScriptedAction(NodeConfig& c) : Skill(c), journal_(gJournal) {}

 private:
  Status next(const char* what) {
    journal_->events.push_back(std::string(what) + ":" + std::string(info().name()));
    auto& q = journal_->script[std::string(info().name())];
    if (q.empty()) return Status::Success;
    Status s = q.front();
    if (q.size() > 1) q.pop_front();
    return s;
  }
  Status onStart(TickContext&) override { return next("start"); }
  Status onRunning(TickContext&) override { return next("run"); }
  void onHalted(TickContext&) override {
    journal_->events.push_back("halt:" + std::string(info().name()));
  }
  Journal* journal_;
};

// A synchronous condition with the same script.
class ScriptedCondition final : public SyncSkill {
 public:
  explicit ScriptedCondition(NodeConfig& c) : SyncSkill(c), journal_(gJournal) {}

 private:
  Status evaluate(TickContext&) override {
    journal_->events.push_back("check:" + std::string(info().name()));
    auto& q = journal_->script[std::string(info().name())];
    if (q.empty()) return Status::Success;
    Status s = q.front();
    if (q.size() > 1) q.pop_front();
    return s;
  }
  Journal* journal_;
};

// Copies its double input to its double output: the leaf of the port tests and benchmarks.
class CopyValue final : public SyncSkill {
 public:
  explicit CopyValue(NodeConfig& c)
      : SyncSkill(c), in_(c.input<double>("in")), out_(c.output<double>("out")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    out_.set(ctx, in_.get(ctx) + 1.0);
    return Status::Success;
  }
  Input<double> in_;
  Output<double> out_;
};

// A leaf with one port of every value type, for the builder's port and literal tests; it
// only succeeds.
class TypedPorts final : public SyncSkill {
 public:
  explicit TypedPorts(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext&) override { return Status::Success; }
};

}  // namespace

Fixture::Fixture() {
  gJournal = &journal;
  registerBuiltinNodes(registry);
  declareWorldKeys(schema);  // as every robot has them (docs/world.md)
  NodeManifest action{"Action", NodeCategory::Action, "scripted test action", {}, {}, "test", 0, 0};
  action.id = "Act";
  action.ports = {inputPort("value", ValueType::Any, "anything", std::string("0"))};
  registry.addSkill<ScriptedAction>(action);
  NodeManifest cond{"Check", NodeCategory::Condition, "scripted test condition", {}, {}, "test", 0,
                    0};
  registry.addSkill<ScriptedCondition>(cond);
  NodeManifest copy{"Copy", NodeCategory::Action, "out = in + 1", {}, {}, "test", 0, 0};
  copy.ports = {inputPort("in", ValueType::Double, "input", std::string("0")),
                outputPort("out", ValueType::Double, "output", std::string("{out}"))};
  registry.addSkill<CopyValue>(copy);
  // Move: `speed` is required; the others have defaults. Locate: a required output.
  NodeManifest move{"Move", NodeCategory::Action, "typed ports", {}, {}, "test", 0, 0};
  move.ports = {inputPort("speed", ValueType::Double, "m/s"),
                inputPort("target", ValueType::Vec2, "where", std::string("0;0")),
                inputPort("pose", ValueType::Pose2, "final pose", std::string("0;0;0")),
                inputPort("fast", ValueType::Bool, "hurry", std::string("false")),
                inputPort("count", ValueType::Int, "repeats", std::string("1")),
                inputPort("label", ValueType::String, "text", std::string(""))};
  registry.addSkill<TypedPorts>(move);
  NodeManifest locate{"Locate", NodeCategory::Condition, "writes a position", {}, {}, "test", 0, 0};
  locate.ports = {outputPort("where", ValueType::Vec2, "found position")};
  registry.addSkill<TypedPorts>(locate);
}

bool Fixture::load(const std::string& xml, const std::string& main) {
  diag = {};
  Document doc = readXml(xml, "test.xml", diag);
  if (!diag.empty()) return false;
  program = buildProgram(registry, schema, params, {doc}, main, diag);
  if (!program) return false;
  blackboard = std::make_unique<Blackboard>(schema);
  values = Parameters(params);
  root_ = program->instantiate();
  ctx = TickContext{};
  ctx.blackboard = blackboard.get();
  ctx.params = &values;
  ctx.motion = &motion;
  ctx.rng = &rng;
  return true;
}

Status Fixture::tick() {
  ctx.wakeUpRequested = false;
  Status s = root_->tick(ctx);
  if (isCompleted(s)) root_->reset();  // the driver's rule after a finished root (BT.CPP §1.5)
  ++ctx.cycle;
  return s;
}

void Fixture::addTestAction(const std::string& id) {
  NodeManifest m{id, NodeCategory::Action, "scripted test action", {}, {}, "test", 0, 0};
  registry.addSkill<ScriptedAction>(m);
}

void Fixture::addTestCondition(const std::string& id) {
  NodeManifest m{id, NodeCategory::Condition, "scripted test condition", {}, {}, "test", 0, 0};
  registry.addSkill<ScriptedCondition>(m);
}

void Fixture::script(const std::string& name, std::vector<Status> statuses) {
  journal.script[name] = std::deque<Status>(statuses.begin(), statuses.end());
}

}  // namespace libero::test
