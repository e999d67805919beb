// Builds what a scenario runs (role or behaviour, tactics, mocks) and resolves every name the
// scenario uses against it, so that all errors are reported before anything runs.
#include <libero/loader.hpp>
#include <libero/roles.hpp>
#include <libero/world_keys.hpp>

#include "testing/coverage_keys.hpp"
#include "testing/mock_skill.hpp"
#include "testing/probe.hpp"
#include "testing/scenario_data.hpp"

#include <algorithm>

namespace libero::testing {

namespace {

ValueType guessType(const std::string& text) {
  if (text == "true" || text == "false") return ValueType::Bool;
  if (parseLiteral(ValueType::Double, text)) return ValueType::Double;
  const auto semis = std::count(text.begin(), text.end(), ';');
  if (semis == 1 && parseLiteral(ValueType::Vec2, text)) return ValueType::Vec2;
  if (semis == 2 && parseLiteral(ValueType::Pose2, text)) return ValueType::Pose2;
  return ValueType::String;
}

// Lua mocks: `result = (<expression>)` compiled as a script whose names are the mock's own
// (state_time, ticks, calls) and the robot's blackboard entries and parameters.
void compileMockScript(ScenarioData& d, MockSpec& m, std::size_t index, Diagnostics& diag) {
  const std::size_t before = diag.size();  // diag may hold errors of other parts already
  const std::string prefix = "__mock" + std::to_string(index) + ".";
  m.resultSlot = d.schema.declare(prefix + "result", ValueType::String, Scope::Robot);
  m.stateTimeSlot = d.schema.declare(prefix + "state_time", ValueType::Double, Scope::Robot);
  m.ticksSlot = d.schema.declare(prefix + "ticks", ValueType::Double, Scope::Robot);
  m.callsSlot = d.schema.declare(prefix + "calls", ValueType::Double, Scope::Robot);
  const std::string text = "result = (" + m.lua + ")";
  SourceLocation where = m.luaWhere;
  where.column = std::max(1, where.column - 10);  // errors point into the written expression
  auto names = d.scripts->parse(text, ExpressionUse::Script, Dialect::Lua, where, diag);
  if (!names) return;
  std::vector<ResolvedName> resolved;
  std::vector<std::string> ports;
  if (!m.skill.empty())
    if (const NodeKind* k = d.registry.find(m.skill))
      for (const auto& p : k->manifest.ports)
        if (p.direction != PortDirection::Output) ports.push_back(p.name);
  std::vector<std::string> known{"state_time", "ticks", "calls"};
  known.insert(known.end(), ports.begin(), ports.end());
  for (const auto& k : d.schema.keys())
    if (k.rfind("__mock", 0) != 0) known.push_back(k);
  for (const auto& p : d.paramTable.names()) known.push_back(p);
  auto resolve = [&](const std::string& n, bool write) {
    ResolvedName r;
    r.name = n;
    if (n == "result" || n == "state_time" || n == "ticks" || n == "calls") {
      r.slot = n == "result"       ? m.resultSlot
               : n == "state_time" ? m.stateTimeSlot
               : n == "ticks"      ? m.ticksSlot
                                   : m.callsSlot;
      r.type = d.schema.info(r.slot).type;
      if (write && n != "result")
        diag.error(m.luaWhere, "a mock expression cannot assign '" + n + "'");
    } else if (write) {
      diag.error(m.luaWhere, "a mock expression returns a status; it cannot assign '" + n + "'");
    } else if (std::find(ports.begin(), ports.end(), n) != ports.end()) {
      r.slot = d.schema.declare(prefix + "in." + n, ValueType::Any, Scope::Robot);
      m.portSlots.emplace_back(n, r.slot);
    } else if (SlotId s = d.schema.find(n); s != kNoSlot) {
      r.slot = s;
      r.type = d.schema.info(s).type;
    } else if (ParamId p = d.paramTable.find(n); p != kNoParam) {
      r.kind = ResolvedName::Kind::Param;
      r.param = p;
      r.type = d.paramTable.spec(p).type;
    } else {
      diag.error(m.luaWhere, "unknown name '" + n + "' in mock expression", didYouMean(n, known));
    }
    resolved.push_back(r);
  };
  for (const auto& n : names->reads) resolve(n, false);
  for (const auto& n : names->writes)
    if (std::find(names->reads.begin(), names->reads.end(), n) == names->reads.end())
      resolve(n, true);
  if (diag.size() != before) return;
  m.script = d.scripts->compile(text, ExpressionUse::Script, Dialect::Lua, where, resolved, diag);
}

// Applies role layer, overrides and flags to a composer; shared by the load-time check and
// every run so that both agree.
bool configureComposer(const ScenarioData& d, ParameterComposer& composer, Diagnostics& diag) {
  const std::size_t before = diag.size();
  if (d.hasRole) {
    std::map<std::string, ParamText> role;
    for (const auto& [name, setting] : d.role.params) role[name] = {setting.value, setting.where};
    composer.setRoleLayer(role, diag);
  }
  for (const auto& [name, text] : d.params) {
    ParamId id = d.paramTable.find(name);
    if (id == kNoParam) {
      diag.error(text.where, "no parameter '" + name + "' in what runs",
                 didYouMean(name, d.paramTable.names()));
      continue;
    }
    const ParamSpec& spec = d.paramTable.spec(id);
    auto v = parseLiteral(spec.type, text.value);
    if (!v && spec.type == ValueType::Int)
      if (auto dv = parseLiteral(ValueType::Double, text.value))
        v = Value(static_cast<std::int64_t>(std::get<double>(*dv)));
    if (!v) {
      diag.error(text.where, "'" + text.value + "' is not a " + std::string(toString(spec.type)) +
                                 " for " + name);
      continue;
    }
    Diagnostics local;
    if (!composer.setOverride(name, *v, local))
      for (const auto& e : local.items()) diag.error(text.where, e.message, e.hint);
  }
  for (const auto& [name, value] : d.flags) {
    if (!d.tactics) {
      diag.error(value.second, "flag '" + name + "' needs a tactics file",
                 "add run: {tactics: FILE}");
      continue;
    }
    if (!composer.forceFlag(name, value.first))
      diag.error(value.second, "no director flag '" + name + "' in " + d.tacticsPath,
                 didYouMean(name, d.tactics->flagNames()));
  }
  return diag.size() == before;
}

bool isSkill(const NodeKind* k) {
  return k && (k->manifest.category == NodeCategory::Action ||
               k->manifest.category == NodeCategory::Condition);
}

// What a name mock could have meant: the registered skills and the skills the behaviour uses
// (those no plugin provides are known only from the mocks that replace them). The registry's
// kinds made up for the scenario's own mocks are left out, or a typo would suggest itself.
std::vector<std::string> mockableSkills(const ScenarioData& d) {
  std::vector<std::string> out;
  for (const auto& [id, kind] : d.registry.kinds())
    if (isSkill(&kind) && kind.manifest.plugin != kScenarioMockPlugin) out.push_back(id);
  for (const NodeInfo* n : d.program->nodes()) {
    const std::string id(n->id());
    if (isSkill(d.registry.find(id)) && std::find(out.begin(), out.end(), id) == out.end())
      out.push_back(id);
  }
  return out;
}

// Every mock must replace a node of what runs: one that replaces nothing is a typo or a
// leftover, and a scenario relying on it would test the real skill unnoticed.
void checkMocksReplaceNodes(const ScenarioData& d, Diagnostics& diag) {
  std::vector<std::string> skills;  // computed once, for the first mock that replaces nothing
  for (const auto& m : d.mocks) {
    // A name mock counts nodes of its kind even where a path mock took them over.
    if (!m->skill.empty())
      for (const NodeInfo* n : d.program->nodes()) m->instances += n->id() == m->skill;
    if (m->instances == 0 && m->pattern.empty()) {
      if (skills.empty()) skills = mockableSkills(d);
      diag.error(m->where, "no node '" + m->skill + "' in what runs: the mock replaces nothing",
                 didYouMean(m->skill, skills));
    } else if (m->instances == 0) {
      diag.error(m->where, "no skill's node path matches '" + m->pattern + "'",
                 "node paths look like '" + d.program->nodes().back()->path() + "'");
    }
    m->instances = 0;
  }
}

}  // namespace

bool configureScenarioComposer(const ScenarioData& d, ParameterComposer& composer,
                               Diagnostics& diag) {
  return configureComposer(d, composer, diag);
}

bool buildScenario(ScenarioData& d, const Registry* base, Diagnostics& diag) {
  const std::size_t before = diag.size();
  BlackboardSchema worldOnly;
  declareWorldKeys(worldOnly);
  const std::vector<std::string> worldKeys = worldOnly.keys();
  declareWorldKeys(d.schema);

  if (d.hasRole) {
    if (!loadRole(d.rolePath, d.role, diag)) return false;
    d.behaviorFiles = {d.role.behavior};
    if (d.main.empty()) {
      d.main = d.role.main;
      d.mainWhere = d.role.mainWhere;
    }
  }
  if (!d.tacticsPath.empty()) {
    d.tactics = Tactics::load(d.tacticsPath, d.schema, d.paramTable, diag);
    if (!d.tactics) return false;
  }
  // Keys a script writes that nothing declares yet are world entries (as in `libero tick`), so
  // that conditions and mock expressions can read them.
  for (auto& step : d.script)
    for (auto& a : step.blackboard) {
      if (std::find(worldKeys.begin(), worldKeys.end(), a.key) != worldKeys.end()) {
        diag.error(a.where, "'" + a.key + "' is written from the world model every tick",
                   "set the world instead (self, ball, ball_seen, game_state, score, ...)");
        continue;
      }
      if (d.schema.find(a.key) == kNoSlot) d.schema.declare(a.key, guessType(a.text), Scope::World);
    }
  if (diag.size() != before) return false;

  auto documents = readDocuments(d.behaviorFiles, diag);
  if (diag.size() != before) return false;
  Registry builtins;
  if (!base) registerBuiltinNodes(builtins);
  d.registry = makeMockRegistry(base ? *base : builtins, d.mocks, documents);
  d.program =
      buildProgram(d.registry, d.schema, d.paramTable, documents, d.main, d.mainWhere, diag);
  if (!d.program) return false;

  d.scripts = makeLuaScriptCompiler();
  for (std::size_t i = 0; i < d.mocks.size(); ++i)
    if (!d.mocks[i]->lua.empty()) compileMockScript(d, *d.mocks[i], i, diag);

  for (auto& step : d.script)
    for (auto& a : step.blackboard) {
      a.slot = d.schema.find(a.key);
      ValueType t = d.schema.info(a.slot).type;
      auto v = parseLiteral(t == ValueType::Any ? guessType(a.text) : t, a.text);
      if (!v && t == ValueType::Int)
        if (auto dv = parseLiteral(ValueType::Double, a.text))
          v = Value(static_cast<std::int64_t>(std::get<double>(*dv)));
      if (!v)
        diag.error(a.where, "'" + a.text + "' is not a " + std::string(toString(t)) + " for '" +
                                a.key + "'");
      else
        a.value = *v;
    }

  ParameterComposer composer(d.paramTable, d.tactics.get());
  configureComposer(d, composer, diag);

  // A throwaway instance: which nodes the mocks replaced, and the specs of the state machines
  // and arbitrators the expectations name.
  auto instance = d.program->instantiate();
  checkMocksReplaceNodes(d, diag);
  for (auto& x : d.expectations) x.probe->resolve(d, *instance, diag);
  if (!d.physics.empty()) {
    auto names = physicsNames();
    if (std::find(names.begin(), names.end(), d.physics) == names.end())
      diag.error(d.physicsWhere, "unknown physics '" + d.physics + "'",
                 names.empty() ? "no physics is registered (sim2d: registerSim2dPhysics())"
                               : didYouMean(d.physics, names));
  }
  d.coverageItems = coverageItems(*d.program, *instance);
  return diag.size() == before;
}

}  // namespace libero::testing
