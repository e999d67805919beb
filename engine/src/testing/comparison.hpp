#pragma once
// A comparison written as text, as in `called: ">= 1"` and `blackboard: {is: "> 0.2"}`:
// an operator (== != >= <= > <; none: ==) and a number.
#include <libero/types.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace libero::testing {

struct Comparison {
  std::string op = "==";
  double value = 0;
  bool test(double v) const {
    if (op == ">=") return v >= value;
    if (op == "<=") return v <= value;
    if (op == ">") return v > value;
    if (op == "<") return v < value;
    if (op == "!=") return v != value;
    return v == value;
  }
  std::string str() const {
    char b[32];
    std::snprintf(b, sizeof b, "%g", value);
    return op + " " + b;
  }
};

// True when the text begins with a comparison operator.
inline bool startsWithOperator(const std::string& s) {
  return !s.empty() && std::string("<>=!").find(s[0]) != std::string::npos;
}

// Reads "OP NUMBER" where NUMBER is a literal of `type` (Int or Double); nullopt when the
// operator is unknown or the number does not read.
inline std::optional<Comparison> parseComparison(const std::string& s, ValueType type) {
  std::size_t i = 0;
  while (i < s.size() && std::string("<>=!").find(s[i]) != std::string::npos) ++i;
  Comparison c;
  c.op = i == 0 ? "==" : s.substr(0, i);
  static const std::vector<std::string> ops{"==", ">=", "<=", ">", "<", "!="};
  if (std::find(ops.begin(), ops.end(), c.op) == ops.end()) return std::nullopt;
  std::string rest = s.substr(i);
  rest.erase(0, rest.find_first_not_of(' '));
  auto v = parseLiteral(type, rest);
  if (!v) return std::nullopt;
  if (const auto* n = std::get_if<std::int64_t>(&*v))
    c.value = static_cast<double>(*n);
  else if (const auto* d = std::get_if<double>(&*v))
    c.value = *d;
  else
    return std::nullopt;
  return c;
}

}  // namespace libero::testing
