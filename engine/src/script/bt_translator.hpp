#pragma once
// BehaviorTree.CPP script syntax -> Lua. BT scripts are tokenised and parsed by precedence
// climbing (never rewritten by regex), so operator precedence, chained comparisons and the
// ternary come out right; the exact accepted subset is listed in docs/scripting.md.
#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

namespace libero::script {

// A script as Lua: `statements` run first, then `value` (a Lua expression, never empty) is the
// script's value, i.e. the value of its last statement, as in BT.CPP.
struct LuaCode {
  std::string statements;
  std::string value;
  bool endsWithAssignment = false;  // then value is the assigned name
};

// A translation error; line and column are 1-based within the script text.
struct TranslateError {
  int line = 1;
  int column = 1;
  std::string message;
};

std::variant<LuaCode, TranslateError> translateBtScript(std::string_view text);

// Dialect::Auto: true when the text uses an operator that only BT script has (see the rule in
// docs/scripting.md). Text inside double-quoted strings and Lua comments does not count.
bool looksLikeBtScript(std::string_view text);

// The Lua helper functions translated code calls; the compiler binds them as locals.
inline constexpr const char* kBtHelpers = "__B, __eq, __and, __or, __cat";

}  // namespace libero::script
