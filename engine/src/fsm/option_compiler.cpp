// The definition compiler of <StateMachine ID="..."> (one CABSL option), registered with the
// builder like <BehaviorTree>. Format and rules: docs/state-machines.md.
#include "fsm/option_compiler.hpp"

#include "fsm/select_option.hpp"

#include <cctype>

namespace libero {

namespace {

const std::vector<std::string> kElements = {"Argument",         "Constant",    "Variable",
                                            "CommonTransition", "State",       "InitialState",
                                            "TargetState",      "AbortedState"};

std::optional<StateKind> stateKindOf(const std::string& tag) {
  if (tag == "State") return StateKind::Normal;
  if (tag == "InitialState") return StateKind::Initial;
  if (tag == "TargetState") return StateKind::Target;
  if (tag == "AbortedState") return StateKind::Aborted;
  return std::nullopt;
}

// "a, b, c", for hints that list what is allowed.
std::string listOf(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

void rejectAttributes(const NodeDef& def, const std::vector<std::string>& allowed,
                      Diagnostics& diag) {
  for (const auto& a : def.attributes) {
    if (std::find(allowed.begin(), allowed.end(), a.name) != allowed.end()) continue;
    std::string hint = didYouMean(a.name, allowed);
    if (hint.empty())
      hint = allowed.empty() ? "it takes no attributes" : "its attributes: " + listOf(allowed);
    diag.error(a.where, "<" + def.tag + "> has no attribute '" + a.name + "'", hint);
  }
}

// Whether `def` has an attribute that is a misspelling of `name` (reported by rejectAttributes):
// the attribute is then not missing as well.
bool misspelt(const NodeDef& def, const std::string& name) {
  return std::any_of(def.attributes.begin(), def.attributes.end(), [&](const AttributeDef& a) {
    return a.name != name && !didYouMean(a.name, {name}).empty();
  });
}

}  // namespace

bool isIdentifier(std::string_view name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

const NodeSpec* OptionCompiler::compile() {
  Diagnostics& diag = ctx_.diag();
  const std::size_t errorsBefore = diag.size();
  id_ = def_.attributeOr("ID");
  rejectAttributes(def_, {"ID", "description"}, diag);
  for (const NodeDef& c : def_.children) {
    if (stateKindOf(c.tag))
      stateDefs_.push_back(&c);
    else if (c.tag == "Argument")
      arguments_.push_back(&c);
    else if (c.tag == "Constant")
      constants_.push_back(&c);
    else if (c.tag == "Variable")
      variables_.push_back(&c);
    else if (c.tag == "CommonTransition") {
      if (common_)
        diag.error(c.where, "a state machine has at most one <CommonTransition>",
                   "the first is at " + common_->where.str());
      else
        common_ = &c;
    } else {
      diag.error(c.where, "<" + c.tag + "> is not an element of a <StateMachine>",
                 didYouMean(c.tag, kElements));
    }
  }
  spec_ = ctx_.makeSpec<OptionSpec>(callSite_, id_, path_);
  if (!collectStates()) return nullptr;

  compileArguments();
  // The option's own scope: its symbols are local, every other key is looked up in the scope of
  // the call (where the call site's remapping applies), as if _autoremap were set.
  ctx_.pushScope(path_ + "/$", {}, true);
  declareLocals();
  if (common_) {
    rejectAttributes(*common_, {}, diag);
    compileTransitions(*common_, path_ + "/common_transition", spec_->common);
  }
  for (std::size_t i = 0; i < stateDefs_.size(); ++i) {
    const NodeDef& s = *stateDefs_[i];
    StateSpec& state = spec_->states[i];
    const std::string statePath = path_ + "/" + state.name;
    const NodeDef* transition = nullptr;
    const NodeDef* action = nullptr;
    for (const NodeDef& c : s.children) {
      const NodeDef** slot = c.tag == "Transition" ? &transition
                             : c.tag == "Action"   ? &action
                                                   : nullptr;
      if (!slot) {
        std::string hint = didYouMean(c.tag, {"Transition", "Action"});
        diag.error(c.where, "<" + c.tag + "> is not an element of a state",
                   hint.empty() ? "a state holds one <Transition> and one <Action>" : hint);
      } else if (*slot) {
        diag.error(c.where, "state '" + state.name + "' has a second <" + c.tag + ">",
                   "the first is at " + (*slot)->where.str());
      } else {
        *slot = &c;
      }
    }
    if (transition) {
      rejectAttributes(*transition, {}, diag);
      compileTransitions(*transition, statePath + "/transition", state.transitions);
    }
    state.actionBegin = state.actionEnd = static_cast<std::uint32_t>(spec_->children().size());
    if (action) compileAction(*action, statePath, state);
  }
  ctx_.popScope();
  return diag.size() == errorsBefore ? spec_ : nullptr;
}

// States first, so that gotos can name states declared after them.
bool OptionCompiler::collectStates() {
  Diagnostics& diag = ctx_.diag();
  spec_->states.resize(stateDefs_.size());
  const NodeDef* initial = nullptr;
  bool ok = true;
  for (std::size_t i = 0; i < stateDefs_.size(); ++i) {
    const NodeDef& s = *stateDefs_[i];
    StateSpec& state = spec_->states[i];
    state.kind = *stateKindOf(s.tag);
    state.where = s.where;
    rejectAttributes(s, {"name", "description"}, diag);
    const AttributeDef* name = s.attribute("name");
    if (!name || name->value.empty()) {
      diag.error(s.where, "<" + s.tag + "> needs a name attribute");
      ok = false;
      continue;
    }
    state.name = name->value;
    if (!isIdentifier(state.name))
      diag.error(name->where, "state name '" + state.name + "' is not an identifier",
                 "use letters, digits and _, starting with a letter");
    auto [it, inserted] = stateIndex_.emplace(state.name, static_cast<std::uint32_t>(i));
    if (!inserted)
      diag.error(name->where,
                 "duplicate state name '" + state.name + "' in state machine '" + id_ + "'",
                 "first declared at " + spec_->states[it->second].where.str());
    if (state.kind == StateKind::Initial) {
      if (initial) {
        diag.error(
            s.where, "state machine '" + id_ + "' has a second <InitialState> '" + state.name + "'",
            "the first is '" + initial->attributeOr("name") + "' at " + initial->where.str());
        ok = false;
      } else {
        initial = &s;
        spec_->initial = static_cast<std::uint32_t>(i);
      }
    }
  }
  if (!initial && ok) {
    diag.error(def_.where, "state machine '" + id_ + "' has no <InitialState>",
               stateDefs_.empty() ? "add <InitialState name=\"...\"> with its action"
                                  : "mark the state it starts in as <InitialState>");
    ok = false;
  }
  return ok;
}

void OptionCompiler::compileTransitions(const NodeDef& transition, const std::string& path,
                                        std::vector<GotoSpec>& out) {
  // Reserved up front: the script compiler keeps a pointer to each GotoSpec's script field.
  out.reserve(transition.children.size());
  for (std::size_t k = 0; k < transition.children.size(); ++k) {
    const NodeDef& g = transition.children[k];
    if (g.tag != "Goto") {
      ctx_.diag().error(
          g.where, "<" + transition.tag + "> holds only <Goto> elements, found <" + g.tag + ">",
          didYouMean(g.tag, {"Goto"}));
      continue;
    }
    out.emplace_back();
    compileGoto(g, path + "/" + std::to_string(k + 1), out.back());
  }
}

void OptionCompiler::compileGoto(const NodeDef& g, const std::string& path, GotoSpec& out) {
  Diagnostics& diag = ctx_.diag();
  out.where = g.where;
  rejectAttributes(g, {"state", "if"}, diag);
  const AttributeDef* state = g.attribute("state");
  if (!state) {
    if (!misspelt(g, "state"))
      diag.error(g.where, "<Goto> needs a state attribute naming the target state");
  } else if (auto it = stateIndex_.find(state->value); it == stateIndex_.end()) {
    std::vector<std::string> names;
    for (const auto& [n, i] : stateIndex_) names.push_back(n);
    std::string hint = didYouMean(state->value, names);
    diag.error(state->where, "unknown state '" + state->value + "' in state machine '" + id_ + "'",
               hint.empty() ? "its states: " + listOf(names) : hint);
  } else {
    out.target = it->second;
  }
  const AttributeDef* cond = g.attribute("if");
  if (g.children.size() > 1)
    diag.error(g.children[1].where,
               "<Goto> takes one condition node, found " + std::to_string(g.children.size()),
               "combine conditions with <Sequence> or <Fallback>");
  if (cond && !g.children.empty())
    diag.error(g.children.front().where,
               "<Goto> has both an if attribute and a condition node; keep one");
  if (cond) {
    out.reason = cond->value;
    if (cond->value.empty())
      diag.error(cond->where, "if is empty; write a condition or remove it");
    else if (auto b = parseBuiltinCondition(cond->value))
      out.builtin = *b;
    else
      ctx_.expression(cond->value, cond->where, ExpressionUse::Condition, &out.script);
  } else if (!g.children.empty()) {
    const NodeDef& c = g.children.front();
    out.reason = c.tag == "SubTree" ? c.attributeOr("ID") : c.attributeOr("name", c.tag);
    out.conditionNode = addChild(ctx_.compileNode(c, ctx_.childPath(path, g.children, 0)));
  } else {
    out.reason = "always";
  }
}

void OptionCompiler::compileAction(const NodeDef& action, const std::string& statePath,
                                   StateSpec& state) {
  rejectAttributes(action, {}, ctx_.diag());
  for (std::size_t i = 0; i < action.children.size(); ++i) {
    const NodeDef& c = action.children[i];
    const std::string path = ctx_.childPath(statePath, action.children, i);
    addChild(c.tag == "SelectOption" ? compileSelectOption(c, path) : ctx_.compileNode(c, path));
  }
  state.actionEnd = static_cast<std::uint32_t>(spec_->children().size());
}

const NodeSpec* OptionCompiler::compileSelectOption(const NodeDef& select,
                                                    const std::string& path) {
  Diagnostics& diag = ctx_.diag();
  rejectAttributes(select, {"name"}, diag);
  if (select.children.empty()) {
    diag.error(select.where, "<SelectOption> lists at least one state machine",
               "write <SubTree ID=\"...\"/> children naming <StateMachine> definitions");
    return nullptr;
  }
  auto* spec = ctx_.makeSpec<SelectOptionSpec>(select, "SelectOption", path);
  for (std::size_t i = 0; i < select.children.size(); ++i) {
    const NodeDef& c = select.children[i];
    const std::string id = c.attributeOr("ID");
    const NodeDef* target = c.tag == "SubTree" ? ctx_.definition(id) : nullptr;
    if (c.tag == "SubTree" && !target) {
      ctx_.compileNode(c, ctx_.childPath(path, select.children, i));  // reports the unknown name
      continue;
    }
    if (!target || target->tag != "StateMachine") {
      diag.error(c.where,
                 "<SelectOption> lists state machines only, found <" + c.tag +
                     (id.empty() ? "" : " ID=\"" + id + "\"") + ">",
                 "write <SubTree ID=\"...\"/> naming a <StateMachine>");
      continue;
    }
    if (const NodeSpec* o = ctx_.compileNode(c, ctx_.childPath(path, select.children, i))) {
      if (dynamic_cast<const OptionSpec*>(o)) ctx_.addChild(*spec, o);
    }
  }
  return spec->children().size() == select.children.size() ? spec : nullptr;
}

int OptionCompiler::addChild(const NodeSpec* child) {
  if (!child) return -1;
  ctx_.addChild(*spec_, child);
  return static_cast<int>(spec_->children().size() - 1);
}

namespace {

const NodeSpec* compileStateMachine(const NodeDef& def, const NodeDef& callSite,
                                    std::string_view path, BuildContext& ctx) {
  return OptionCompiler(def, callSite, path, ctx).compile();
}

[[maybe_unused]] const bool registered =
    (registerDefinitionCompiler("StateMachine", compileStateMachine), true);

}  // namespace

}  // namespace libero
