// The conditions of expectations: one Probe per kind (docs/scenarios.md lists them).
#include "testing/glob.hpp"
#include "testing/inspect.hpp"
#include "testing/probe.hpp"
#include "testing/scenario_data.hpp"
#include "testing/yaml_util.hpp"
#include "tree/trace_path.hpp"

#include <cmath>
#include <cstdio>
#include <set>

namespace libero::testing {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Nodes of the program whose path matches (wildcards) or whose path ends in "/<pattern>" or
// equals it (plain names), as NodeInfo indices.
std::set<std::uint32_t> matchNodes(const Program& program, const std::string& pattern) {
  std::set<std::uint32_t> out;
  for (const NodeInfo* n : program.nodes()) {
    const std::string& p = n->path;
    bool hit =
        hasWildcard(pattern)
            ? globMatch(pattern, p)
            : p == pattern || (p.size() > pattern.size() &&
                               p.compare(p.size() - pattern.size(), pattern.size(), pattern) == 0 &&
                               p[p.size() - pattern.size() - 1] == '/');
    if (hit) out.insert(n->index);
  }
  return out;
}

std::string nodeHint(const Program& program, const std::string& pattern) {
  std::vector<std::string> names;
  for (const NodeInfo* n : program.nodes()) names.push_back(n->name), names.push_back(n->path);
  std::string leaf = pattern.substr(
      pattern.find_last_of("/*") == std::string::npos ? 0 : pattern.find_last_of("/*") + 1);
  std::string hint = didYouMean(leaf.empty() ? pattern : leaf, names);
  if (hint.empty() && !program.nodes().empty())
    hint = "node paths look like '" + program.nodes().back()->path + "'";
  return hint;
}

// --- active / not_active ------------------------------------------------------------------

class ActiveProbe final : public Probe {
 public:
  ActiveProbe(std::string pattern, bool negate, SourceLocation where)
      : pattern_(std::move(pattern)), negate_(negate), where_(std::move(where)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    nodes_ = matchNodes(*d.program, pattern_);
    if (nodes_.empty())
      diag.error(where_, "no node of " + d.program->mainId() + " matches '" + pattern_ + "'",
                 nodeHint(*d.program, pattern_));
  }
  bool holds(const Observation& o) const override {
    bool found = false;
    for (const Behavior* b : *o.active)
      if (nodes_.count(b->info().index)) found = true;
    return found != negate_;
  }
  std::string expected() const override {
    return std::string(negate_ ? "not active: " : "active: ") + pattern_;
  }
  std::string actual(const Observation& o) const override {
    std::string path = o.agent->root() ? describeActive(*o.agent->root()) : std::string();
    return "active path: " + (path.empty() ? std::string("-") : path);
  }

 private:
  std::string pattern_;
  bool negate_;
  SourceLocation where_;
  std::set<std::uint32_t> nodes_;
};

using Kind = bool (*)(const Behavior&);

// Instances in the run whose NodeInfo index is in `indices`.
std::vector<const Behavior*> collect(const Behavior& root, const std::set<std::uint32_t>& indices) {
  std::vector<const Behavior*> out;
  forEachNode(root, [&](const Behavior& b, int) {
    if (indices.count(b.info().index)) out.push_back(&b);
  });
  return out;
}

// Nodes of a kind named `name` (their definition ID, instance name, or a path pattern).
std::set<std::uint32_t> findKind(const Behavior& instance, Kind kind, const std::string& name) {
  std::set<std::uint32_t> out;
  forEachNode(instance, [&](const Behavior& b, int) {
    if (!kind(b)) return;
    const NodeInfo& i = b.info();
    if (i.id == name || i.name == name ||
        (hasWildcard(name) ? globMatch(name, i.path) : i.path == name))
      out.insert(i.index);
  });
  return out;
}

std::vector<std::string> kindNames(const Behavior& instance, Kind kind) {
  std::vector<std::string> out;
  forEachNode(instance, [&](const Behavior& b, int) {
    if (kind(b)) out.push_back(b.info().name), out.push_back(b.info().id);
  });
  return out;
}

// --- state: {machine, is} ------------------------------------------------------------------

class StateProbe final : public Probe {
 public:
  StateProbe(std::string machine, std::string state, SourceLocation where,
             SourceLocation stateWhere)
      : machine_(std::move(machine)),
        state_(std::move(state)),
        where_(std::move(where)),
        stateWhere_(std::move(stateWhere)) {}
  void resolve(const ScenarioData&, const Behavior& instance, Diagnostics& diag) override {
    indices_ = findKind(instance, isStateMachine, machine_);
    if (indices_.empty()) {
      diag.error(where_, "no state machine '" + machine_ + "' in what runs",
                 didYouMean(machine_, kindNames(instance, isStateMachine)));
      return;
    }
    std::vector<std::string> states;
    for (const Behavior* o : collect(instance, indices_))
      for (auto& s : stateNames(*o)) states.push_back(std::move(s));
    if (std::find(states.begin(), states.end(), state_) == states.end())
      diag.error(stateWhere_, "state machine '" + machine_ + "' has no state '" + state_ + "'",
                 didYouMean(state_, states));
  }
  void bind(const Behavior& root) override { options_ = collect(root, indices_); }
  bool holds(const Observation& o) const override {
    for (const Behavior* opt : options_)
      if (const std::string* s = stateIn(*opt, o.cycle); s && *s == state_) return true;
    return false;
  }
  std::string expected() const override { return machine_ + " in state " + state_; }
  std::string actual(const Observation& o) const override {
    std::string s;
    for (const Behavior* opt : options_)
      if (const std::string* st = stateIn(*opt, o.cycle)) s += (s.empty() ? "" : ", ") + *st;
    return machine_ + (s.empty() ? " not running" : " in state " + s);
  }

 private:
  std::string machine_, state_;
  SourceLocation where_, stateWhere_;
  std::set<std::uint32_t> indices_;
  std::vector<const Behavior*> options_;
};

// --- intention: {arbitrator, is} ----------------------------------------------------------

class IntentionProbe final : public Probe {
 public:
  IntentionProbe(std::string arbitrator, std::string option, SourceLocation where,
                 SourceLocation optionWhere)
      : arbitrator_(std::move(arbitrator)),
        option_(std::move(option)),
        where_(std::move(where)),
        optionWhere_(std::move(optionWhere)) {}
  void resolve(const ScenarioData&, const Behavior& instance, Diagnostics& diag) override {
    indices_ = findKind(instance, isArbitrator, arbitrator_);
    if (indices_.empty()) {
      diag.error(where_, "no arbitrator '" + arbitrator_ + "' in what runs",
                 didYouMean(arbitrator_, kindNames(instance, isArbitrator)));
      return;
    }
    std::vector<std::string> options{"none"};
    for (const Behavior* a : collect(instance, indices_))
      for (auto& opt : optionNames(*a)) options.push_back(std::move(opt));
    if (std::find(options.begin(), options.end(), option_) == options.end())
      diag.error(optionWhere_, "arbitrator '" + arbitrator_ + "' has no option '" + option_ + "'",
                 didYouMean(option_, options));
  }
  void bind(const Behavior& root) override { arbitrators_ = collect(root, indices_); }
  bool holds(const Observation&) const override {
    for (const Behavior* a : arbitrators_)
      if (intentionOf(*a) == option_) return true;
    return false;
  }
  std::string expected() const override { return arbitrator_ + " intends " + option_; }
  std::string actual(const Observation&) const override {
    std::string s;
    for (const Behavior* a : arbitrators_) s += (s.empty() ? "" : ", ") + intentionOf(*a);
    return arbitrator_ + " intends " + s;
  }

 private:
  std::string arbitrator_, option_;
  SourceLocation where_, optionWhere_;
  std::set<std::uint32_t> indices_;
  std::vector<const Behavior*> arbitrators_;
};

// --- motion: kind ---------------------------------------------------------------------------

std::string describeCommand(const MotionCommand& c) {
  switch (c.body) {
    case MotionCommand::Body::None: return "no body command";
    case MotionCommand::Body::Velocity:
      if (c.velocity.norm() < 1e-9 && std::abs(c.turnRate) < 1e-9) return "stand (zero velocity)";
      return "walk (velocity " + fmt(c.velocity.x()) + ", " + fmt(c.velocity.y()) + " m/s, turn " +
             fmt(c.turnRate) + " rad/s)";
    case MotionCommand::Body::WalkTo:
      return "walk to (" + fmt(c.walkTarget.x) + ", " + fmt(c.walkTarget.y) + ", " +
             fmt(c.walkTarget.theta) + ")";
    case MotionCommand::Body::Kick:
      return "kick toward " + fmt(c.kickDirection * 180 / M_PI) + "° at strength " +
             fmt(c.kickStrength);
    case MotionCommand::Body::Special:
      return "special motion " + std::to_string(static_cast<int>(c.special));
  }
  return "?";
}

class MotionProbe final : public Probe {
 public:
  enum class Kind { None, Stand, Walk, WalkTo, Kick, Special };
  explicit MotionProbe(Kind k, std::string name) : kind_(k), name_(std::move(name)) {}
  static const std::vector<std::string>& names() {
    static const std::vector<std::string> n{"none", "stand", "walk", "walk_to", "kick", "special"};
    return n;
  }
  bool holds(const Observation& o) const override {
    const MotionCommand& c = o.agent->command();
    const bool moving = c.velocity.norm() > 1e-9 || std::abs(c.turnRate) > 1e-9;
    switch (kind_) {
      case Kind::None: return c.body == MotionCommand::Body::None;
      case Kind::Stand: return c.body == MotionCommand::Body::Velocity && !moving;
      case Kind::Walk:
        return (c.body == MotionCommand::Body::Velocity && moving) ||
               c.body == MotionCommand::Body::WalkTo;
      case Kind::WalkTo: return c.body == MotionCommand::Body::WalkTo;
      case Kind::Kick: return c.body == MotionCommand::Body::Kick;
      case Kind::Special: return c.body == MotionCommand::Body::Special;
    }
    return false;
  }
  std::string expected() const override { return "motion " + name_; }
  std::string actual(const Observation& o) const override {
    return describeCommand(o.agent->command());
  }

 private:
  Kind kind_;
  std::string name_;
};

// --- kick: {direction, tolerance_deg, min_strength} ------------------------------------------

class KickProbe final : public Probe {
 public:
  enum class Target { Goal, OwnGoal, Angle };
  KickProbe(Target t, double angle, double tolerance, double minStrength)
      : target_(t), angle_(angle), tolerance_(tolerance), minStrength_(minStrength) {}
  double wanted(const Observation& o) const {
    if (target_ == Target::Angle) return angle_;
    const WorldModel& w = *o.world;
    const Vec2 from = w.ballAge < 1e8 ? w.ballField : w.self.position();
    const Vec2 goal = target_ == Target::Goal ? w.opponentGoal() : w.ownGoal();
    return std::atan2(goal.y() - from.y(), goal.x() - from.x());
  }
  bool holds(const Observation& o) const override {
    const MotionCommand& c = o.agent->command();
    if (c.body != MotionCommand::Body::Kick || c.kickStrength < minStrength_) return false;
    const double diff = std::remainder(c.kickDirection - wanted(o), 2 * M_PI);
    return std::abs(diff) <= tolerance_ * M_PI / 180 + 1e-9;
  }
  std::string expected() const override {
    std::string where = target_ == Target::Goal      ? "the opponent goal"
                        : target_ == Target::OwnGoal ? "the own goal"
                                                     : fmt(angle_ * 180 / M_PI) + "°";
    return "kick toward " + where + " ±" + fmt(tolerance_) + "°" +
           (minStrength_ > 0 ? " at strength >= " + fmt(minStrength_) : "");
  }
  std::string actual(const Observation& o) const override {
    std::string s = describeCommand(o.agent->command());
    if (target_ != Target::Angle) s += " (goal direction " + fmt(wanted(o) * 180 / M_PI) + "°)";
    return s;
  }

 private:
  Target target_;
  double angle_, tolerance_, minStrength_;
};

// --- param: {name, is, tolerance} ------------------------------------------------------------

class ParamProbe final : public Probe {
 public:
  ParamProbe(std::string name, std::string value, double tolerance, SourceLocation where,
             SourceLocation valueWhere)
      : name_(std::move(name)),
        text_(std::move(value)),
        tolerance_(tolerance),
        where_(std::move(where)),
        valueWhere_(std::move(valueWhere)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    id_ = d.paramTable.find(name_);
    if (id_ == kNoParam) {
      diag.error(where_, "no parameter '" + name_ + "' in what runs",
                 didYouMean(name_, d.paramTable.names()));
      return;
    }
    auto v = parseLiteral(d.paramTable.spec(id_).type, text_);
    if (!v)
      diag.error(valueWhere_, "'" + text_ + "' is not a " +
                                  std::string(toString(d.paramTable.spec(id_).type)) + " for " +
                                  name_);
    else
      value_ = *v;
  }
  bool holds(const Observation& o) const override {
    const Value& v = o.agent->parameters().value(id_);
    if (auto* d = std::get_if<double>(&v))
      return std::abs(*d - std::get<double>(value_)) <= tolerance_;
    return v == value_;
  }
  std::string expected() const override { return name_ + " = " + text_; }
  std::string actual(const Observation& o) const override {
    return name_ + " = " + formatValue(o.agent->parameters().value(id_));
  }

 private:
  std::string name_, text_;
  double tolerance_;
  SourceLocation where_, valueWhere_;
  ParamId id_ = kNoParam;
  Value value_;
};

// --- blackboard: {key, is} -------------------------------------------------------------------

class BlackboardProbe final : public Probe {
 public:
  BlackboardProbe(std::string key, std::string value, SourceLocation where)
      : key_(std::move(key)), text_(std::move(value)), where_(std::move(where)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    slot_ = d.schema.find(key_);
    if (slot_ == kNoSlot) {
      diag.error(where_, "no blackboard entry '" + key_ + "' in what runs",
                 didYouMean(key_, d.schema.keys()));
      return;
    }
    ValueType t = d.schema.info(slot_).type;
    if (t != ValueType::Any) {
      auto v = parseLiteral(t, text_);
      if (!v)
        diag.error(where_, "'" + text_ + "' is not a " + std::string(toString(t)) + " for " + key_);
      else
        value_ = *v;
    }
  }
  bool holds(const Observation& o) const override {
    const Value& v = o.agent->blackboard().value(slot_);
    if (std::holds_alternative<std::monostate>(value_)) return formatValue(v) == text_;
    if (auto* d = std::get_if<double>(&v)) return std::abs(*d - std::get<double>(value_)) <= 1e-9;
    return v == value_;
  }
  std::string expected() const override { return key_ + " = " + text_; }
  std::string actual(const Observation& o) const override {
    const Value& v = o.agent->blackboard().value(slot_);
    return key_ + " = " +
           (std::holds_alternative<std::monostate>(v) ? std::string("(never written)")
                                                      : formatValue(v));
  }

 private:
  std::string key_, text_;
  SourceLocation where_;
  SlotId slot_ = kNoSlot;
  Value value_;
};

// --- status: success | failure | running -----------------------------------------------------

class StatusProbe final : public Probe {
 public:
  explicit StatusProbe(Status s) : status_(s) {}
  bool holds(const Observation& o) const override { return o.status == status_; }
  std::string expected() const override { return "root returns " + std::string(toString(status_)); }
  std::string actual(const Observation& o) const override {
    return "root returned " + std::string(toString(o.status));
  }

 private:
  Status status_;
};

// --- goal: scored | conceded ------------------------------------------------------------------

class GoalProbe final : public Probe {
 public:
  explicit GoalProbe(bool scored) : scored_(scored) {}
  bool holds(const Observation& o) const override { return (scored_ ? o.scored : o.conceded) > 0; }
  std::string expected() const override { return scored_ ? "a goal scored" : "a goal conceded"; }
  std::string actual(const Observation& o) const override {
    return std::to_string(o.scored) + " scored, " + std::to_string(o.conceded) +
           " conceded; ball at (" + fmt(o.world->ballField.x()) + ", " +
           fmt(o.world->ballField.y()) + ")";
  }

 private:
  bool scored_;
};

// --- mock: NAME, called: ">= 1", with: {port: value} ------------------------------------------

struct Count {
  std::string op = ">=";
  int n = 1;
  bool test(int v) const {
    if (op == ">=") return v >= n;
    if (op == "<=") return v <= n;
    if (op == ">") return v > n;
    if (op == "<") return v < n;
    if (op == "!=") return v != n;
    return v == n;
  }
};

class MockProbe final : public Probe {
 public:
  MockProbe(std::string mock, Count count, std::map<std::string, std::string> with,
            SourceLocation where)
      : mock_(std::move(mock)), count_(count), with_(std::move(with)), where_(std::move(where)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    std::vector<std::string> labels;
    for (const auto& m : d.mocks) {
      labels.push_back(m->label);
      if (m->label == mock_) return;
    }
    diag.error(where_, "no mock '" + mock_ + "' in this scenario", didYouMean(mock_, labels));
  }
  int calls(const Observation& o) const {
    auto it = o.calls->find(mock_);
    if (it == o.calls->end()) return 0;
    int n = 0;
    for (const auto& c : it->second) {
      bool ok = true;
      for (const auto& [port, value] : with_) {
        auto v = c.inputs.find(port);
        if (v == c.inputs.end() || v->second != value) ok = false;
      }
      n += ok;
    }
    return n;
  }
  bool holds(const Observation& o) const override { return count_.test(calls(o)); }
  std::string expected() const override {
    std::string w;
    for (const auto& [p, v] : with_) w += (w.empty() ? " with " : ", ") + p + " = " + v;
    return mock_ + " called " + count_.op + " " + std::to_string(count_.n) + " times" + w;
  }
  std::string actual(const Observation& o) const override {
    std::string s = mock_ + " called " + std::to_string(calls(o)) + " times";
    auto it = o.calls->find(mock_);
    if (it != o.calls->end() && !it->second.empty()) {
      s += "; last call at tick " + std::to_string(it->second.back().tick) + ":";
      for (const auto& [p, v] : it->second.back().inputs) s += " " + p + "=" + v;
    }
    return s;
  }

 private:
  std::string mock_;
  Count count_;
  std::map<std::string, std::string> with_;
  SourceLocation where_;
};

std::optional<Count> parseCount(const YAML::Node& n, const std::string& file, Diagnostics& diag) {
  if (n.IsScalar()) {
    std::string s = n.Scalar();
    Count c;
    std::size_t i = 0;
    while (i < s.size() && std::string("<>=!").find(s[i]) != std::string::npos) ++i;
    std::string op = s.substr(0, i);
    if (op.empty()) op = "==";
    std::string rest = s.substr(i);
    rest.erase(0, rest.find_first_not_of(' '));
    auto v = parseLiteral(ValueType::Int, rest);
    static const std::vector<std::string> ops{"==", ">=", "<=", ">", "<", "!="};
    if (v && std::find(ops.begin(), ops.end(), op) != ops.end()) {
      c.op = op;
      c.n = static_cast<int>(std::get<std::int64_t>(*v));
      return c;
    }
  }
  diag.error(at(file, n),
             "'called' must be a count such as 2 or \">= 1\" (operators == >= <= > < !=)");
  return std::nullopt;
}

}  // namespace

const std::vector<std::string>& probeKeys() {
  static const std::vector<std::string> k{"active", "not_active", "state", "intention",
                                          "motion", "kick",       "param", "blackboard",
                                          "status", "goal",       "mock"};
  return k;
}

std::unique_ptr<Probe> parseProbe(const YAML::Node& map, const std::string& file,
                                  const std::vector<std::string>& ignore, Diagnostics& diag) {
  if (!map.IsMap()) {
    diag.error(at(file, map), "an expectation condition is a map such as {active: \"*/Kick\"}");
    return nullptr;
  }
  std::vector<std::string> allowed = ignore;
  for (const auto& k : probeKeys()) allowed.push_back(k);
  allowed.push_back("called");
  allowed.push_back("with");
  if (!checkKeys(map, allowed, file, "an expectation", diag)) return nullptr;
  std::vector<std::pair<std::string, YAML::Node>> found;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(probeKeys().begin(), probeKeys().end(), key) != probeKeys().end())
      found.emplace_back(key, kv.second);
  }
  if (found.size() != 1) {
    std::string all;
    for (const auto& k : probeKeys()) all += " " + k;
    diag.error(at(file, map),
               found.empty() ? "the expectation names no condition"
                             : "an expectation checks one condition; write one expectation each",
               "conditions:" + all);
    return nullptr;
  }
  const std::string key = found[0].first;
  const YAML::Node v = found[0].second;
  const SourceLocation where = at(file, v);
  if (key == "called" || key == "with") return nullptr;
  if (key == "active" || key == "not_active") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    return std::make_unique<ActiveProbe>(*t, key == "not_active", where);
  }
  if (key == "state" || key == "intention") {
    const char* owner = key == "state" ? "machine" : "arbitrator";
    if (!v.IsMap() || !checkKeys(v, {owner, "is"}, file, key, diag) || !v[owner] || !v["is"]) {
      diag.error(where, key + " is a map {" + owner +
                            ": NAME, is: " + (key == "state" ? "STATE" : "OPTION") + "}");
      return nullptr;
    }
    auto a = text(v[owner], file, owner, diag);
    auto b = text(v["is"], file, "is", diag);
    if (!a || !b) return nullptr;
    if (key == "state")
      return std::make_unique<StateProbe>(*a, *b, at(file, v[owner]), at(file, v["is"]));
    return std::make_unique<IntentionProbe>(*a, *b, at(file, v[owner]), at(file, v["is"]));
  }
  if (key == "motion") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    const auto& names = MotionProbe::names();
    auto it = std::find(names.begin(), names.end(), *t);
    if (it == names.end()) {
      diag.error(where, "unknown motion '" + *t + "'", didYouMean(*t, names));
      return nullptr;
    }
    return std::make_unique<MotionProbe>(static_cast<MotionProbe::Kind>(it - names.begin()), *t);
  }
  if (key == "kick") {
    if (v.IsNull()) return std::make_unique<KickProbe>(KickProbe::Target::Goal, 0, 180, 0);
    if (!v.IsMap() ||
        !checkKeys(v, {"direction", "tolerance_deg", "min_strength"}, file, "kick", diag)) {
      if (!v.IsMap())
        diag.error(where,
                   "kick is a map {direction: goal | own_goal | DEGREES, tolerance_deg: 10}");
      return nullptr;
    }
    KickProbe::Target target = KickProbe::Target::Goal;
    double angle = 0, tol = 10, strength = 0;
    if (v["direction"]) {
      const std::string d = v["direction"].Scalar();
      if (d == "goal")
        target = KickProbe::Target::Goal;
      else if (d == "own_goal")
        target = KickProbe::Target::OwnGoal;
      else if (auto a =
                   number(v["direction"], file, "kick direction (goal, own_goal or degrees)", diag))
        target = KickProbe::Target::Angle, angle = *a * M_PI / 180;
      else
        return nullptr;
    }
    if (v["tolerance_deg"]) {
      auto t = number(v["tolerance_deg"], file, "tolerance_deg", diag);
      if (!t) return nullptr;
      tol = *t;
    }
    if (v["min_strength"]) {
      auto s = number(v["min_strength"], file, "min_strength", diag);
      if (!s) return nullptr;
      strength = *s;
    }
    return std::make_unique<KickProbe>(target, angle, tol, strength);
  }
  if (key == "param" || key == "blackboard") {
    const char* nameKey = key == "param" ? "name" : "key";
    std::vector<std::string> keys{nameKey, "is"};
    if (key == "param") keys.push_back("tolerance");
    if (!v.IsMap() || !checkKeys(v, keys, file, key, diag) || !v[nameKey] || !v["is"]) {
      diag.error(where, key + " is a map {" + nameKey + ": NAME, is: VALUE}");
      return nullptr;
    }
    auto n = text(v[nameKey], file, nameKey, diag);
    auto value = literalText(v["is"]);
    if (!n || !value) {
      if (!value) diag.error(at(file, v["is"]), "'is' must be a scalar, [x, y] or [x, y, theta]");
      return nullptr;
    }
    if (key == "blackboard")
      return std::make_unique<BlackboardProbe>(*n, *value, at(file, v[nameKey]));
    double tol = 1e-9;
    if (v["tolerance"]) {
      auto t = number(v["tolerance"], file, "tolerance", diag);
      if (!t) return nullptr;
      tol = *t;
    }
    return std::make_unique<ParamProbe>(*n, *value, tol, at(file, v[nameKey]), at(file, v["is"]));
  }
  if (key == "status") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    if (*t == "success") return std::make_unique<StatusProbe>(Status::Success);
    if (*t == "failure") return std::make_unique<StatusProbe>(Status::Failure);
    if (*t == "running") return std::make_unique<StatusProbe>(Status::Running);
    diag.error(where, "status is success, failure or running",
               didYouMean(*t, {"success", "failure", "running"}));
    return nullptr;
  }
  if (key == "goal") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    if (*t == "scored" || *t == "conceded") return std::make_unique<GoalProbe>(*t == "scored");
    diag.error(where, "goal is scored (by the tested robot's team) or conceded",
               didYouMean(*t, {"scored", "conceded"}));
    return nullptr;
  }
  // mock
  auto name = text(v, file, "mock", diag);
  if (!name) return nullptr;
  Count count;
  if (map["called"]) {
    auto c = parseCount(map["called"], file, diag);
    if (!c) return nullptr;
    count = *c;
  }
  std::map<std::string, std::string> with;
  if (map["with"]) {
    if (!map["with"].IsMap()) {
      diag.error(at(file, map["with"]), "'with' maps input ports to values");
      return nullptr;
    }
    for (const auto& kv : map["with"]) {
      auto t = literalText(kv.second);
      if (!t) {
        diag.error(at(file, kv.second), "a port value is a scalar, [x, y] or [x, y, theta]");
        return nullptr;
      }
      with[kv.first.Scalar()] = *t;
    }
  }
  return std::make_unique<MockProbe>(*name, count, std::move(with), where);
}

}  // namespace libero::testing
