// <Option name invoke commit weight interruptible skippable utility> and its children:
// <Invoke>/<Commit> condition nodes, an <Update> behaviour, and exactly one body behaviour.
#include "bdi/arbitrator_compiler.hpp"

namespace libero {

namespace {

const std::vector<std::string>& optionAttributes() {
  static const std::vector<std::string> names = {"name",          "invoke",    "commit", "weight",
                                                 "interruptible", "skippable", "utility"};
  return names;
}

// The policy an option attribute belongs to, for those that only one policy reads.
std::optional<Policy> onlyUnder(std::string_view attribute) {
  if (attribute == "weight") return Policy::Random;
  if (attribute == "interruptible" || attribute == "skippable") return Policy::Sequence;
  if (attribute == "utility") return Policy::Utility;
  return std::nullopt;
}

// The name an option takes from its body when it has no name of its own.
std::string bodyName(const NodeDef& body) {
  if (const AttributeDef* n = body.attribute("name")) return n->value;
  if (body.tag == "SubTree" || body.tag == "Action" || body.tag == "Condition" ||
      body.tag == "Control" || body.tag == "Decorator")
    return body.attributeOr("ID", body.tag);
  return body.tag;
}

// {key} -> key
std::optional<std::string> entryKey(const std::string& v) {
  if (v.size() > 2 && v.front() == '{' && v.back() == '}') return v.substr(1, v.size() - 2);
  return std::nullopt;
}

}  // namespace

void ArbitratorCompiler::conditionText(const AttributeDef& a, const std::string& option,
                                       ConditionSpec& out) {
  const std::string& v = a.value;
  if (v.find_first_not_of(" \t\n") == std::string::npos) {
    error(a.where, a.name + " of option '" + option + "' is empty",
          "write a condition, true, false or {key}");
  } else if (v == "true" || v == "false") {
    out.kind = ConditionKind::Constant;
    out.constant = v == "true";
  } else if (auto key = entryKey(v)) {
    out.kind = ConditionKind::Entry;
    out.slot = ctx_.key(*key, ValueType::Bool, a.where);
    if (out.slot == kNoSlot) ok_ = false;
  } else {
    out.kind = ConditionKind::Script;
    ctx_.expression(v, a.where, ExpressionUse::Condition, &out.script);
  }
}

void ArbitratorCompiler::utilityText(const AttributeDef& a, const std::string& option,
                                     UtilitySpec& out) {
  if (auto n = parseNumber(a.value)) {
    out.kind = UtilitySpec::Kind::Constant;
    out.constant = *n;
  } else if (auto key = entryKey(a.value)) {
    out.kind = UtilitySpec::Kind::Entry;
    out.slot = ctx_.key(*key, ValueType::Double, a.where);
    if (out.slot == kNoSlot) ok_ = false;
  } else if (a.value.find_first_not_of(" \t\n") == std::string::npos) {
    error(a.where, "utility of option '" + option + "' is empty",
          "write a number, {key} or an expression");
  } else {
    out.kind = UtilitySpec::Kind::Script;
    ctx_.expression(a.value, a.where, ExpressionUse::Value, &out.script);
  }
}

void ArbitratorCompiler::conditionElement(const NodeDef& e, ArbitratorSpec& spec,
                                          const std::string& path, ConditionSpec& out) {
  for (const auto& a : e.attributes)
    error(a.where, "<" + e.tag + "> takes no attributes, found '" + a.name + "'");
  if (e.children.size() != 1) {
    error(e.where,
          "<" + e.tag + "> must hold exactly one behaviour, found " +
              std::to_string(e.children.size()),
          e.tag == "Update" ? "" : "its SUCCESS means true");
    return;
  }
  out.kind = ConditionKind::Node;
  if (const NodeSpec* node = ctx_.compileNode(e.children.front(), path))
    out.node = addChild(spec, node);
  else
    ok_ = false;
}

const NodeSpec* ArbitratorCompiler::compileBody(const NodeDef& body, const std::string& optionName,
                                                const std::string& path) {
  if (body.tag == "Arbitrator") {
    // Inline arbitrator: named after its option unless it says otherwise.
    ArbitratorCompiler inner(ctx_);
    const NodeSpec* s = inner.compile(body, body, body.attributeOr("name", optionName), path, true);
    if (!s) ok_ = false;
    return s;
  }
  const NodeSpec* s = ctx_.compileNode(body, path);
  if (!s) ok_ = false;
  return s;
}

void ArbitratorCompiler::compileOption(const NodeDef& def, ArbitratorSpec& spec,
                                       const std::string& arbitratorPath,
                                       std::map<std::string, SourceLocation>& names) {
  const std::string policy(toString(spec.policy));
  for (const auto& a : def.attributes) {
    const auto& allowed = optionAttributes();
    if (std::find(allowed.begin(), allowed.end(), a.name) == allowed.end()) {
      std::string hint = didYouMean(a.name, allowed);
      error(a.where, "unknown attribute '" + a.name + "' on <Option>",
            hint.empty()
                ? "expected one of: name invoke commit weight interruptible skippable utility"
                : hint);
    } else if (auto only = onlyUnder(a.name); only && *only != spec.policy) {
      error(a.where, a.name + " is only used by policy=\"" + std::string(toString(*only)) + "\"",
            "this arbitrator's policy is '" + policy + "'");
    }
  }

  const NodeDef* invokeElement = nullptr;
  const NodeDef* commitElement = nullptr;
  const NodeDef* updateElement = nullptr;
  std::vector<const NodeDef*> bodies;
  for (const auto& c : def.children) {
    const NodeDef** slot = c.tag == "Invoke"   ? &invokeElement
                           : c.tag == "Commit" ? &commitElement
                           : c.tag == "Update" ? &updateElement
                                               : nullptr;
    if (!slot) {
      bodies.push_back(&c);
    } else if (*slot) {
      error(c.where, "option has two <" + c.tag + "> elements", "first at " + (*slot)->where.str());
    } else {
      *slot = &c;
    }
  }

  std::string name = def.attributeOr("name");
  if (name.empty() && !bodies.empty()) name = bodyName(*bodies.front());
  if (name.empty()) name = "Option";
  if (auto [it, inserted] = names.emplace(name, def.where); !inserted) {
    error(def.where, "duplicate option name '" + name + "'",
          "first at " + it->second.str() + "; give each option its own name");
    return;
  }
  if (bodies.empty()) {
    error(def.where, "option '" + name + "' has no body",
          "add one behaviour element: a skill, <SubTree ID=\"...\"/>, a <StateMachine> or an "
          "<Arbitrator>");
    return;
  }
  if (bodies.size() > 1) {
    error(bodies[1]->where,
          "option '" + name + "' has " + std::to_string(bodies.size()) +
              " bodies; an option runs exactly one behaviour",
          "the first is at " + bodies[0]->where.str() +
              "; wrap them in a <Sequence> or another node");
    return;
  }

  const std::string path = arbitratorPath + "/" + name;
  ArbitratorOptionSpec& o = spec.options.emplace_back();
  o.name = name;
  o.where = def.where;

  const AttributeDef* invoke = def.attribute("invoke");
  const AttributeDef* commit = def.attribute("commit");
  if (invoke && invokeElement)
    error(invokeElement->where, "option '" + name + "' has both invoke=\"...\" and <Invoke>",
          "keep one of them");
  if (commit && commitElement)
    error(commitElement->where, "option '" + name + "' has both commit=\"...\" and <Commit>",
          "keep one of them");
  if (invoke)
    conditionText(*invoke, name, o.invoke);
  else if (invokeElement)
    conditionElement(*invokeElement, spec, path + "/invoke", o.invoke);
  if (commit)
    conditionText(*commit, name, o.commit);
  else if (commitElement)
    conditionElement(*commitElement, spec, path + "/commit", o.commit);
  if (updateElement) {
    ConditionSpec update;
    conditionElement(*updateElement, spec, path + "/update", update);
    o.update = update.node;
  }

  const NodeSpec* body = compileBody(*bodies.front(), name, path);
  if (body) {
    o.body = addChild(spec, body);
    o.bodyIsArbitrator = dynamic_cast<const ArbitratorSpec*>(body) != nullptr;
  }
  if (!invoke && !invokeElement) {
    if (o.bodyIsArbitrator)
      o.invoke.kind = ConditionKind::BodyGeneric;
    else if (body)
      error(def.where, "option '" + name + "' needs an invocation condition",
            "write invoke=\"...\" (a condition, true, or {key}) or an <Invoke> child; only an "
            "option whose body is "
            "an arbitrator may omit it");
  }
  if (!commit && !commitElement)
    o.commit.kind = o.bodyIsArbitrator ? ConditionKind::BodyGeneric : ConditionKind::BodyRunning;

  if (const AttributeDef* w = def.attribute("weight"); w && spec.policy == Policy::Random) {
    auto v = parseNumber(w->value);
    if (!v || *v <= 0)
      error(w->where, "weight must be a number > 0, found '" + w->value + "'");
    else
      o.weight = *v;
  }
  for (auto [attr, target] :
       {std::pair{"interruptible", &o.interruptible}, std::pair{"skippable", &o.skippable}}) {
    const AttributeDef* a = def.attribute(attr);
    if (!a || spec.policy != Policy::Sequence) continue;
    if (a->value == "true" || a->value == "false")
      *target = a->value == "true";
    else
      error(a->where, std::string(attr) + " must be true or false, found '" + a->value + "'");
  }
  if (spec.policy == Policy::Utility) {
    if (const AttributeDef* u = def.attribute("utility"))
      utilityText(*u, name, o.utility);
    else
      error(def.where, "option '" + name + "' needs a utility under policy=\"utility\"",
            "write utility=\"...\" (a number, {key} or an expression)");
  }
}

}  // namespace libero
