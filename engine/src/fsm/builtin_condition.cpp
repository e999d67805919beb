#include "fsm/builtin_condition.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace libero {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool startsWithWord(std::string_view s, std::string_view word) {
  return s.size() > word.size() && s.substr(0, word.size()) == word &&
         std::isspace(static_cast<unsigned char>(s[word.size()]));
}

}  // namespace

std::optional<BuiltinCondition> parseBuiltinCondition(std::string_view text) {
  std::string_view s = trim(text);
  BuiltinCondition c;
  if (startsWithWord(s, "not")) {
    c.negate = true;
    s = trim(s.substr(3));
  }
  if (s == "action_done" || s == "action_aborted") {
    c.symbol = s == "action_done" ? BuiltinCondition::Symbol::ActionDone
                                  : BuiltinCondition::Symbol::ActionAborted;
    return c;
  }
  if (c.negate)
    return std::nullopt;  // `not state_time > 3` parses differently in Lua; leave it to Lua
  for (auto [name, symbol] :
       {std::pair{std::string_view("state_time"), BuiltinCondition::Symbol::StateTime},
        std::pair{std::string_view("option_time"), BuiltinCondition::Symbol::OptionTime}}) {
    if (s.substr(0, name.size()) != name) continue;
    std::string_view rest = trim(s.substr(name.size()));
    if (rest.size() == s.size() - name.size() && !rest.empty() &&
        (std::isalnum(static_cast<unsigned char>(rest[0])) || rest[0] == '_'))
      return std::nullopt;  // a longer identifier such as state_time2
    using Op = BuiltinCondition::Op;
    Op op;
    if (rest.substr(0, 2) == ">=")
      op = Op::GreaterEqual, rest.remove_prefix(2);
    else if (rest.substr(0, 2) == "<=")
      op = Op::LessEqual, rest.remove_prefix(2);
    else if (rest.substr(0, 1) == ">")
      op = Op::Greater, rest.remove_prefix(1);
    else if (rest.substr(0, 1) == "<")
      op = Op::Less, rest.remove_prefix(1);
    else
      return std::nullopt;
    rest = trim(rest);
    double v = 0;
    auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
    if (ec != std::errc() || end != rest.data() + rest.size() || !std::isfinite(v))
      return std::nullopt;
    c.symbol = symbol;
    c.op = op;
    c.value = v;
    return c;
  }
  return std::nullopt;
}

}  // namespace libero
