#include "testing/mock_skill.hpp"

#include <libero/expression.hpp>

#include "testing/glob.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace libero::testing {

namespace {

// How far behind the ball `walk_to: ball` stops (robot centre to ball centre). sim2d kicks a
// ball at most 0.35 m in front of the robot centre and touches it at 0.2 m; at 0.3 m the
// perceived ball's noise and the localisation error often left the true ball out of reach, so
// the mocked striker stood behind it kicking the air. 0.25 m keeps a margin both ways.
constexpr double kKickStandOff = 0.25;

// Returns the scripted statuses (per activation: the list restarts when the node starts
// again, the last entry repeats) or its Lua expression's answer, and records each call.
class MockSkill final : public Behavior {
 public:
  MockSkill(const NodeConfig& config, std::shared_ptr<MockSpec> spec)
      : Behavior(config.info()), spec_(std::move(spec)) {
    for (const auto& p : config.manifest().ports)
      if (const PortBinding* b = config.binding(p.name); b && p.direction != PortDirection::Output)
        ports_.push_back(*b);
    ++spec_->instances;
    for (const auto& [name, slot] : spec_->portSlots)
      for (std::size_t i = 0; i < ports_.size(); ++i)
        if (ports_[i].name() == name) exposed_.push_back({i, slot});
  }

 protected:
  Status onTick(TickContext& ctx) override {
    if (status() != Status::Running) {
      started_ = ctx.time;
      ticks_ = 0;
    }
    ++ticks_;
    record(ctx);
    command(ctx);
    if (!spec_->script)
      return spec_->results[std::min<std::size_t>(ticks_ - 1, spec_->results.size() - 1)];
    Blackboard& bb = ctx.bb();
    bb.set(spec_->stateTimeSlot, ctx.time - started_);
    bb.set(spec_->ticksSlot, static_cast<double>(ticks_));
    // Calls before this one (record() has already added this call).
    bb.set(spec_->callsSlot,
           static_cast<double>(spec_->log && !spec_->log->empty() ? spec_->log->size() - 1 : 0));
    for (const auto& [port, slot] : exposed_) {
      const PortBinding& b = ports_[port];
      if (b.slot() != kNoSlot) bb.read(b.slot(), read_);
      const Value& v = b.slot() == kNoSlot ? b.literal() : read_;
      // Untyped ports hold their literal text; a number reads as a number in the expression.
      if (const auto* text = std::get_if<std::string>(&v))
        if (auto d = parseLiteral(ValueType::Double, *text)) {
          bb.setValue(slot, *d);
          continue;
        }
      bb.setValue(slot, v);
    }
    try {
      spec_->script->run(ctx);
    } catch (const ScriptError& e) {
      reportError(ctx, &info(), e.what());
      return Status::Failure;
    }
    const std::string* r = bb.get<std::string>(spec_->resultSlot);
    if (r && (*r == "success" || *r == "SUCCESS")) return Status::Success;
    if (r && (*r == "failure" || *r == "FAILURE")) return Status::Failure;
    if (r && (*r == "running" || *r == "RUNNING")) return Status::Running;
    reportError(ctx, &info(),
                "mock '" + spec_->label + "' returned '" + (r ? *r : std::string("nil")) +
                    "', not 'success', 'failure' or 'running'");
    return Status::Failure;
  }

 private:
  void command(TickContext& ctx) const {
    using M = MockSpec::Motion;
    const MockSpec& m = *spec_;
    if (m.motion == M::None || !ctx.motion) return;
    MotionCommand& c = ctx.command();
    const WorldModel* w = ctx.world;
    switch (m.motion) {
      case M::None: break;
      case M::Stand: c.stop(); break;
      case M::Velocity: c.setVelocity(m.motionPose.x, m.motionPose.y, m.motionPose.theta); break;
      case M::WalkTo: c.walkTo(m.motionPose); break;
      case M::WalkToBall:
        if (w) {
          // Behind the ball, facing the opponent goal, at kKickStandOff from its centre.
          const Vec2 goal = w->opponentGoal();
          const double aim = std::atan2(goal.y() - w->ballField.y(), goal.x() - w->ballField.x());
          c.walkTo({w->ballField.x() - kKickStandOff * std::cos(aim),
                    w->ballField.y() - kKickStandOff * std::sin(aim), aim});
        }
        break;
      case M::KickGoal:
      case M::KickOwnGoal:
        if (w) {
          const Vec2 goal = m.motion == M::KickGoal ? w->opponentGoal() : w->ownGoal();
          c.kick(std::atan2(goal.y() - w->ballField.y(), goal.x() - w->ballField.x()),
                 m.kickStrength);
        }
        break;
      case M::KickAngle: c.kick(m.motionPose.theta, m.kickStrength); break;
    }
  }

  void record(TickContext& ctx) {
    if (!spec_->log) return;
    MockCall call;
    call.tick = static_cast<int>(ctx.cycle);
    call.time = ctx.time;
    call.path = info().path();
    for (const auto& b : ports_) {
      const Value& v = b.slot() == kNoSlot ? b.literal() : ctx.bb().value(b.slot());
      call.inputs[std::string(b.name())] =
          std::holds_alternative<std::monostate>(v) ? std::string("(unset)") : formatValue(v);
    }
    spec_->log->push_back(std::move(call));
  }

  std::shared_ptr<MockSpec> spec_;
  std::vector<PortBinding> ports_;
  std::vector<std::pair<std::size_t, SlotId>> exposed_;  // port index -> the expression's slot
  Value read_;  // an exposed port's value, read without allocating once it has the capacity
  double started_ = 0;
  std::size_t ticks_ = 0;
};

NodeFactory mockFactory(std::shared_ptr<MockSpec> spec) {
  return [spec](NodeConfig& c) -> std::unique_ptr<Behavior> {
    return std::make_unique<MockSkill>(c, spec);
  };
}

// The attribute names written on every element that names `id` (compact `<Kick/>` or
// `<Action ID="Kick"/>`), for the manifest of a skill no plugin provides.
void collectAttributes(const NodeDef& def, const std::string& id, std::set<std::string>& out,
                       bool& used) {
  const AttributeDef* idAttr = def.attribute("ID");
  if (def.tag == id ||
      ((def.tag == "Action" || def.tag == "Condition") && idAttr && idAttr->value == id)) {
    used = true;
    for (const auto& a : def.attributes)
      if (a.name != "ID" && a.name != "name" && !a.name.empty() && a.name[0] != '_')
        out.insert(a.name);
  }
  for (const auto& c : def.children) collectAttributes(c, id, out, used);
}

}  // namespace

Registry makeMockRegistry(const Registry& base, const std::vector<std::shared_ptr<MockSpec>>& mocks,
                          const std::vector<Document>& documents) {
  std::vector<std::shared_ptr<MockSpec>> byPath;
  std::map<std::string, std::shared_ptr<MockSpec>> byName;
  for (const auto& m : mocks) {
    if (!m->pattern.empty())
      byPath.push_back(m);
    else
      byName.emplace(m->skill, m);
  }
  std::vector<NodeKind> kinds;
  for (const auto& [id, kind] : base.kinds()) {
    kinds.push_back(kind);
    if (auto it = byName.find(id); it != byName.end())
      kinds.back().factory = mockFactory(it->second);
  }
  for (const auto& [name, m] : byName) {
    if (base.find(name)) continue;
    std::set<std::string> attributes;
    bool used = false;
    for (const auto& doc : documents)
      for (const auto& def : doc.definitions) collectAttributes(def, name, attributes, used);
    NodeKind k;
    k.manifest.id = name;
    k.manifest.category = m->category;
    k.manifest.plugin = kScenarioMockPlugin;
    k.manifest.description = "mock of a skill no plugin provides";
    for (const auto& a : attributes)
      k.manifest.ports.push_back(inputPort(a, ValueType::Any, {}, std::string()));
    k.factory = mockFactory(m);
    kinds.push_back(std::move(k));
  }
  Registry out;
  for (auto& k : kinds) {
    const bool leaf = k.manifest.category == NodeCategory::Action ||
                      k.manifest.category == NodeCategory::Condition;
    if (leaf && !byPath.empty()) {
      NodeFactory inner = k.factory;
      k.factory = [inner, byPath](NodeConfig& c) -> std::unique_ptr<Behavior> {
        for (const auto& m : byPath)
          if (globMatch(m->pattern, c.info().path())) return std::make_unique<MockSkill>(c, m);
        return inner(c);
      };
    }
    out.add(std::move(k));
  }
  return out;
}

}  // namespace libero::testing
