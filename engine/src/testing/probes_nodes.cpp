// Conditions on which nodes run: active / not_active (node paths), state (a state machine's
// state), intention (an arbitrator's option).
#include "testing/glob.hpp"
#include "testing/inspect.hpp"
#include "testing/probe_kinds.hpp"
#include "testing/scenario_data.hpp"
#include "testing/yaml_util.hpp"
#include "tree/trace_path.hpp"

#include <algorithm>
#include <set>

namespace libero::testing {

namespace {

// Nodes of the program whose path matches (wildcards) or whose path ends in "/<pattern>" or
// equals it (plain names), as NodeInfo indices.
std::set<std::uint32_t> matchNodes(const Program& program, const std::string& pattern) {
  std::set<std::uint32_t> out;
  for (const NodeInfo* n : program.nodes()) {
    const std::string p = n->path();
    bool hit = hasWildcard(pattern)
                   ? globMatch(pattern, p)
                   : p == pattern || (p.size() > pattern.size() && p.ends_with(pattern) &&
                                      p[p.size() - pattern.size() - 1] == '/');
    if (hit) out.insert(n->index);
  }
  return out;
}

std::string nodeHint(const Program& program, const std::string& pattern) {
  std::vector<std::string> names;
  for (const NodeInfo* n : program.nodes())
    names.emplace_back(n->name()), names.emplace_back(n->path());
  std::string leaf = pattern.substr(
      pattern.find_last_of("/*") == std::string::npos ? 0 : pattern.find_last_of("/*") + 1);
  std::string hint = didYouMean(leaf.empty() ? pattern : leaf, names);
  if (hint.empty() && !program.nodes().empty())
    hint = "node paths look like '" + program.nodes().back()->path() + "'";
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
    if (i.id() == name || i.name() == name ||
        (hasWildcard(name) ? globMatch(name, i.path()) : i.path() == name))
      out.insert(i.index);
  });
  return out;
}

std::vector<std::string> kindNames(const Behavior& instance, Kind kind) {
  std::vector<std::string> out;
  forEachNode(instance, [&](const Behavior& b, int) {
    if (kind(b)) out.emplace_back(b.info().name()), out.emplace_back(b.info().id());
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
    // An arbitrator that was not ticked (idle, no intention) is not running, as a state machine
    // that is not is reported.
    std::string s;
    for (const Behavior* a : arbitrators_) {
      const std::string intention = intentionOf(*a);
      if (a->status() != Status::Idle || intention != "none")
        s += (s.empty() ? "" : ", ") + intention;
    }
    return arbitrator_ + (s.empty() ? " not running" : " intends " + s);
  }

 private:
  std::string arbitrator_, option_;
  SourceLocation where_, optionWhere_;
  std::set<std::uint32_t> indices_;
  std::vector<const Behavior*> arbitrators_;
};

}  // namespace

std::unique_ptr<Probe> parseNodeProbe(const std::string& key, const YAML::Node& v,
                                      const std::string& file, Diagnostics& diag) {
  const SourceLocation where = at(file, v);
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
  return nullptr;
}

}  // namespace libero::testing
