// <Arbitrator ID="..." policy="..."> definitions: the arbitrator level (policy, margin, the list
// of options). Options are compiled in option_compiler.cpp.
#include "bdi/arbitrator_compiler.hpp"

#include <charconv>
#include <cmath>

namespace libero {

std::string_view toString(Policy p) {
  switch (p) {
    case Policy::Priority: return "priority";
    case Policy::FinishPlan: return "finish_plan";
    case Policy::Random: return "random";
    case Policy::Sequence: return "sequence";
    case Policy::Utility: return "utility";
  }
  return "?";
}

const std::vector<std::string>& policyNames() {
  static const std::vector<std::string> names = {"priority", "finish_plan", "random", "sequence",
                                                 "utility"};
  return names;
}

std::optional<double> parseNumber(const std::string& text) {
  std::size_t b = text.find_first_not_of(" \t");
  std::size_t e = text.find_last_not_of(" \t");
  if (b == std::string::npos) return std::nullopt;
  double v = 0;
  const char* first = text.data() + b;
  const char* last = text.data() + e + 1;
  if (*first == '+') ++first;
  auto r = std::from_chars(first, last, v);
  if (r.ec != std::errc() || r.ptr != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

void ArbitratorCompiler::error(const SourceLocation& where, std::string message, std::string hint) {
  ctx_.diag().error(where, std::move(message), std::move(hint));
  ok_ = false;
}

void ArbitratorCompiler::checkAttributes(const NodeDef& def,
                                         const std::vector<std::string>& allowed,
                                         const std::string& what) {
  for (const auto& a : def.attributes) {
    if (std::find(allowed.begin(), allowed.end(), a.name) != allowed.end()) continue;
    std::string hint = didYouMean(a.name, allowed);
    if (hint.empty()) {
      hint = "expected one of:";
      for (const auto& n : allowed) hint += " " + n;
    }
    error(a.where, "unknown attribute '" + a.name + "' on " + what, hint);
  }
}

int ArbitratorCompiler::addChild(ArbitratorSpec& spec, const NodeSpec* child) {
  ctx_.addChild(spec, child);
  return static_cast<int>(spec.children().size()) - 1;
}

const NodeSpec* ArbitratorCompiler::compile(const NodeDef& def, const NodeDef& callSite,
                                            const std::string& id, const std::string& path,
                                            bool isInline) {
  std::vector<std::string> allowed = {isInline ? "name" : "ID", "policy", "margin"};
  if (isInline) {
    for (const char* h : {"_failureIf", "_successIf", "_skipIf", "_while", "_onSuccess",
                          "_onFailure", "_onHalted", "_post"})
      allowed.emplace_back(h);
  }
  const std::string what = "<Arbitrator" + (isInline ? std::string() : " ID=\"" + id + "\"") + ">";
  checkAttributes(def, allowed, what);

  auto* spec = ctx_.makeSpec<ArbitratorSpec>(callSite, id, path);
  if (isInline) ctx_.hooks(def, *spec);

  const AttributeDef* policy = def.attribute("policy");
  if (!policy) {
    error(def.where, what + " needs a policy attribute",
          "one of priority, finish_plan, random, sequence, utility");
  } else {
    const auto& names = policyNames();
    auto it = std::find(names.begin(), names.end(), policy->value);
    if (it == names.end()) {
      std::string hint = didYouMean(policy->value, names);
      error(policy->where, "unknown policy '" + policy->value + "'",
            hint.empty() ? "one of priority, finish_plan, random, sequence, utility" : hint);
    } else {
      spec->policy = static_cast<Policy>(it - names.begin());
    }
  }
  if (const AttributeDef* margin = def.attribute("margin")) {
    if (spec->policy != Policy::Utility) {
      error(margin->where, "margin is only used by policy=\"utility\"",
            policy ? "this arbitrator's policy is '" + policy->value + "'" : std::string());
    } else if (auto m = parseNumber(margin->value); !m || *m < 0) {
      error(margin->where, "margin must be a number >= 0, found '" + margin->value + "'");
    } else {
      spec->margin = *m;
    }
  }

  std::size_t count = 0;
  for (const auto& c : def.children) {
    if (c.tag == "Option") {
      ++count;
      continue;
    }
    std::string hint = didYouMean(c.tag, {"Option"});
    error(c.where, what + " holds <Option> elements only, found <" + c.tag + ">",
          hint.empty() ? "wrap the behaviour in <Option name=\"...\" invoke=\"...\">" : hint);
  }
  if (count == 0) {
    error(def.where, what + " has no options",
          "add <Option name=\"...\" invoke=\"...\"> children, each with one behaviour");
    return nullptr;
  }
  spec->options.reserve(count);  // the builder keeps pointers into the options (script slots)
  std::map<std::string, SourceLocation> names;
  for (const auto& c : def.children)
    if (c.tag == "Option") compileOption(c, *spec, path, names);
  return ok_ ? spec : nullptr;
}

namespace {

const NodeSpec* compileArbitratorDefinition(const NodeDef& def, const NodeDef& callSite,
                                            std::string_view path, BuildContext& ctx) {
  return ArbitratorCompiler(ctx).compile(def, callSite, def.attributeOr("ID"), std::string(path),
                                         false);
}

[[maybe_unused]] const bool registered =
    (registerDefinitionCompiler("Arbitrator", compileArbitratorDefinition), true);

}  // namespace

}  // namespace libero
