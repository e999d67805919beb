// Conditions and setpoint expressions of a tactics file. A bare name (`isDesperate`,
// `not ball_known`) is read straight from its bool slot, with no script engine involved;
// anything else is a Lua expression compiled by the script compiler, its names resolved to
// flags, parameters and blackboard entries.
#include "params/reader.hpp"

#include <algorithm>
#include <cctype>

namespace libero::tactics_detail {

namespace {

bool isIdentifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

int Reader::flagIndex(const std::string& name) const {
  for (std::size_t i = 0; i < flagOrder.size(); ++i)
    if (flagOrder[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> Reader::candidates() const {
  std::vector<std::string> out;
  for (const auto& f : flagOrder) out.push_back(f);
  for (auto& k : schema.keys()) out.push_back(std::move(k));
  return out;
}

std::vector<ResolvedName> Reader::resolve(const ScriptNames& names, const std::string& text,
                                          const SourceLocation& where, std::size_t flagLimit,
                                          bool& ok) {
  std::vector<ResolvedName> out;
  if (!names.writes.empty()) {
    diag.error(where, "'" + text + "' assigns '" + names.writes.front() +
                          "'; a tactics expression only reads");
    ok = false;
  }
  for (const auto& name : names.reads) {
    ResolvedName r;
    r.name = name;
    int fi = flagIndex(name);
    if (fi >= 0 && static_cast<std::size_t>(fi) >= flagLimit) {
      diag.error(where,
                 "flag '" + name +
                     "' is defined at or below this one; a flag reads only the flags above it");
      ok = false;
      continue;
    }
    if (ParamId pid = params.find(name); pid != kNoParam) {
      r.kind = ResolvedName::Kind::Param;
      r.param = pid;
      r.type = params.spec(pid).type;
    } else if (SlotId slot = schema.find(name); slot != kNoSlot) {
      r.slot = slot;
      r.type = schema.info(slot).type;
    } else {
      diag.error(where, "unknown flag or key '" + name + "' in '" + text + "'",
                 didYouMean(name, candidates()));
      ok = false;
      continue;
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool Reader::condition(const YAML::Node& n, Condition& out, std::size_t flagLimit,
                       const char* owner) {
  out.where = at(n);
  if (!n.IsScalar()) {
    error(n, std::string(owner) + ": a condition is a flag name or a Lua expression in quotes");
    return false;
  }
  out.text = n.Scalar();
  std::string_view text = trim(out.text);
  if (text == "true" || text == "false") {
    out.constant = text == "true";
    return true;
  }
  // The fast path: `name` or `not name` on a bool entry.
  std::string_view name = text;
  bool negate = false;
  if (name.substr(0, 4) == "not " || name.substr(0, 4) == "not\t") {
    name = trim(name.substr(4));
    negate = true;
  }
  if (isIdentifier(name)) {
    std::string key(name);
    int fi = flagIndex(key);
    if (fi >= 0 && static_cast<std::size_t>(fi) >= flagLimit) {
      error(n, "flag '" + key +
                   "' is defined at or below this one; a flag reads only the flags above it");
      return false;
    }
    SlotId slot = schema.find(key);
    if (slot == kNoSlot) {
      error(n, std::string(owner) + ": unknown flag '" + key + "'", didYouMean(key, candidates()));
      return false;
    }
    ValueType t = schema.info(slot).type;
    if (t != ValueType::Bool && t != ValueType::Any) {
      error(
          n,
          std::string(owner) + ": '" + key + "' is a " + std::string(toString(t)) + ", not a flag",
          "compare it in a Lua expression, e.g. \"" + key + " > 0\"");
      return false;
    }
    out.slot = slot;
    out.negate = negate;
    return true;
  }
  auto names =
      data.scripts->parse(out.text, ExpressionUse::Condition, Dialect::Auto, out.where, diag);
  if (!names) return false;
  bool ok = true;
  auto resolved = resolve(*names, out.text, out.where, flagLimit, ok);
  if (!ok) return false;
  out.script = data.scripts->compile(out.text, ExpressionUse::Condition, Dialect::Auto, out.where,
                                     resolved, diag);
  return out.script != nullptr;
}

const Expression* Reader::number(const std::string& text, const SourceLocation& where) {
  auto names = data.scripts->parse(text, ExpressionUse::Value, Dialect::Auto, where, diag);
  if (!names) return nullptr;
  bool ok = true;
  auto resolved = resolve(*names, text, where, flagOrder.size(), ok);
  if (!ok) return nullptr;
  return data.scripts->compile(text, ExpressionUse::Value, Dialect::Auto, where, resolved, diag);
}

}  // namespace libero::tactics_detail
