// Arguments, constants, state variables and built-in symbols of a <StateMachine>: every one is
// an option-local blackboard key, so conditions, scripts and the action's ports read them by name.
#include "fsm/option_compiler.hpp"

namespace libero {

namespace {

Value zeroOf(ValueType t) {
  switch (t) {
    case ValueType::Bool: return false;
    case ValueType::Int: return std::int64_t{0};
    case ValueType::Double: return 0.0;
    case ValueType::String: return std::string();
    case ValueType::Vec2: return Vec2(0, 0);
    case ValueType::Pose2: return Pose2{};
    case ValueType::Any: break;
  }
  return {};
}

const char* kTypes = "bool, int, double, string, vec2, pose2";

void checkAttributes(const NodeDef& decl, std::initializer_list<std::string_view> allowed,
                     Diagnostics& diag) {
  for (const auto& a : decl.attributes) {
    bool ok = false;
    std::string list;
    for (auto n : allowed) {
      ok = ok || a.name == n;
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (!ok) {
      std::string hint = didYouMean(a.name, {allowed.begin(), allowed.end()});
      diag.error(a.where, "<" + decl.tag + "> has no attribute '" + a.name + "'",
                 hint.empty() ? "its attributes: " + list : hint);
    }
  }
}

// The value of a literal attribute of a declaration, reported at the attribute when it does not
// parse as the declared type.
std::optional<Value> literalOf(const AttributeDef& a, ValueType t, const std::string& what,
                               Diagnostics& diag) {
  auto v = parseLiteral(t, a.value);
  if (!v)
    diag.error(a.where,
               "'" + a.value + "' is not a valid " + std::string(toString(t)) + " for " + what);
  return v;
}

}  // namespace

std::optional<ValueType> OptionCompiler::declaredType(const NodeDef& decl) {
  const AttributeDef* t = decl.attribute("type");
  if (!t) {
    ctx_.diag().error(decl.where,
                      "<" + decl.tag + " name=\"" + decl.attributeOr("name") + "\"> needs a type",
                      std::string("one of ") + kTypes);
    return std::nullopt;
  }
  auto type = valueTypeFromString(t->value);
  if (!type || *type == ValueType::Any) {
    ctx_.diag().error(t->where, "unknown type '" + t->value + "'", std::string("one of ") + kTypes);
    return std::nullopt;
  }
  return type;
}

bool OptionCompiler::declareName(const std::string& name, const SourceLocation& where,
                                 const char* what) {
  if (!isIdentifier(name)) {
    ctx_.diag().error(where, std::string(what) + " name '" + name + "' is not an identifier",
                      "use letters, digits and _, starting with a letter");
    return false;
  }
  auto [it, inserted] = names_.emplace(name, where);
  if (!inserted) {
    ctx_.diag().error(where, "'" + name + "' is declared twice in state machine '" + id_ + "'",
                      it->second.line == 0 ? "'" + name + "' is a built-in symbol"
                                           : "first declared at " + it->second.str());
    return false;
  }
  return true;
}

// Runs in the call's scope: a given argument's source is the call site's key or literal, so a
// literal of the wrong type is reported at the call site.
void OptionCompiler::compileArguments() {
  Diagnostics& diag = ctx_.diag();
  const bool isMain = &callSite_ == &def_;
  const std::string autoremap = callSite_.attributeOr("_autoremap");
  for (const NodeDef* decl : arguments_) {
    checkAttributes(*decl, {"name", "type", "default", "description"}, diag);
    ArgumentSpec a;
    a.name = decl->attributeOr("name");
    auto type = declaredType(*decl);
    if (a.name.empty()) diag.error(decl->where, "<Argument> needs a name");
    // The call may give it whether or not the option reads it.
    if (!a.name.empty()) ctx_.declareArgument(a.name);
    if (a.name.empty() || !type) {
      spec_->arguments.push_back(a);
      continue;
    }
    if (const AttributeDef* d = decl->attribute("default")) {
      if (auto v = literalOf(*d, *type, "the default of argument '" + a.name + "'", diag)) {
        a.fallback = *v;
        a.hasDefault = true;
      }
    }
    const AttributeDef* given = isMain ? nullptr : callSite_.attribute(a.name);
    if (given || (!isMain && (autoremap == "true" || autoremap == "1"))) {
      a.source = ctx_.key(a.name, *type, given ? given->where : callSite_.where);
    } else if (!a.hasDefault && !decl->attribute("default")) {
      if (isMain)
        diag.error(
            decl->where,
            "argument '" + a.name + "' of the main state machine '" + id_ + "' needs a default",
            "the main behaviour has no call site that could give it");
      else
        diag.error(callSite_.where,
                   "<SubTree ID=\"" + id_ + "\"> is missing the required argument '" + a.name +
                       "' (" + std::string(toString(*type)) + ")",
                   "declared at " + decl->where.str());
    }
    spec_->arguments.push_back(a);
  }
}

void OptionCompiler::declareLocals() {
  Diagnostics& diag = ctx_.diag();
  const SourceLocation builtin{};  // line 0 marks a built-in in declareName's message
  for (const char* n : {"state_time", "option_time", "action_done", "action_aborted"})
    names_.emplace(n, builtin);
  BuiltinSlots& b = spec_->builtins;
  b.stateTime = ctx_.localKey("state_time", ValueType::Double, def_.where);
  b.optionTime = ctx_.localKey("option_time", ValueType::Double, def_.where);
  b.actionDone = ctx_.localKey("action_done", ValueType::Bool, def_.where);
  b.actionAborted = ctx_.localKey("action_aborted", ValueType::Bool, def_.where);
  // Readers are known once the whole program is compiled (scripts are compiled last).
  ctx_.whenBuilt([&b, &ctx = ctx_] {
    b.writeStateTime = ctx.isReferenced(b.stateTime);
    b.writeOptionTime = ctx.isReferenced(b.optionTime);
    b.writeActionDone = ctx.isReferenced(b.actionDone);
    b.writeActionAborted = ctx.isReferenced(b.actionAborted);
    b.writeAny = b.writeStateTime || b.writeOptionTime || b.writeActionDone || b.writeActionAborted;
  });

  for (std::size_t i = 0; i < arguments_.size(); ++i) {
    ArgumentSpec& a = spec_->arguments[i];
    auto type = valueTypeFromString(arguments_[i]->attributeOr("type"));
    if (a.name.empty() || !type || !declareName(a.name, arguments_[i]->where, "argument")) continue;
    a.local = ctx_.localKey(a.name, *type, arguments_[i]->where);
  }

  for (const NodeDef* decl : constants_) {
    checkAttributes(*decl, {"name", "type", "value", "param", "description"}, diag);
    ConstantSpec c;
    c.name = decl->attributeOr("name");
    auto type = declaredType(*decl);
    if (c.name.empty()) diag.error(decl->where, "<Constant> needs a name");
    if (c.name.empty() || !type || !declareName(c.name, decl->where, "constant")) continue;
    const AttributeDef* value = decl->attribute("value");
    const AttributeDef* param = decl->attribute("param");
    if (value) {
      auto v = literalOf(*value, *type, "constant '" + c.name + "'", diag);
      if (!v) continue;
      c.value = *v;
    }
    if (param) {
      ParamTable& params = ctx_.params();
      c.param = params.find(param->value);
      if (c.param != kNoParam && params.spec(c.param).type != *type) {
        diag.error(param->where, "parameter '" + param->value + "' is a " +
                                     std::string(toString(params.spec(c.param).type)) +
                                     ", constant '" + c.name + "' is a " +
                                     std::string(toString(*type)));
        continue;
      }
      if (c.param == kNoParam && value) {
        // Declared here with the literal as its default, so role files and tuners can set it.
        ParamSpec ps;
        ps.name = param->value;
        ps.type = *type;
        ps.defaultValue = c.value;
        ps.description = "constant '" + c.name + "' of state machine '" + id_ + "'";
        c.param = params.declare(ps);
      }
      if (c.param == kNoParam) {
        diag.error(param->where, "unknown parameter '" + param->value + "'", [&] {
          std::string h = didYouMean(param->value, params.names());
          return h.empty() ? "give value=\"...\" as its default to declare it here" : h;
        }());
        continue;
      }
    } else if (!value) {
      diag.error(decl->where,
                 "<Constant name=\"" + c.name + "\"> needs value=\"...\" or param=\"...\"");
      continue;
    }
    c.local = ctx_.localKey(c.name, *type, decl->where);
    spec_->constants.push_back(c);
  }

  for (const NodeDef* decl : variables_) {
    checkAttributes(*decl, {"name", "type", "init", "description"}, diag);
    VariableSpec v;
    v.name = decl->attributeOr("name");
    auto type = declaredType(*decl);
    if (v.name.empty()) diag.error(decl->where, "<Variable> needs a name");
    if (v.name.empty() || !type || !declareName(v.name, decl->where, "variable")) continue;
    v.init = zeroOf(*type);
    if (const AttributeDef* init = decl->attribute("init")) {
      auto parsed = literalOf(*init, *type, "the initial value of variable '" + v.name + "'", diag);
      if (!parsed) continue;
      v.init = *parsed;
    }
    v.local = ctx_.localKey(v.name, *type, decl->where);
    spec_->variables.push_back(v);
  }
}

}  // namespace libero
