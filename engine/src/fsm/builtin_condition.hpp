#pragma once
// Transition conditions on the built-in symbols alone (`action_done`, `not action_aborted`,
// `state_time > 3`) are evaluated natively: they mean what the same Lua text means, need no
// script compiler, and cost a comparison. Anything else goes to the script compiler.
#include <optional>
#include <string_view>

namespace libero {

struct BuiltinCondition {
  enum class Symbol { None, ActionDone, ActionAborted, StateTime, OptionTime };
  enum class Op { Truth, Greater, GreaterEqual, Less, LessEqual };
  Symbol symbol = Symbol::None;
  Op op = Op::Truth;
  bool negate = false;
  double value = 0;

  bool valid() const { return symbol != Symbol::None; }
  bool test(double stateTime, double optionTime, bool actionDone, bool actionAborted) const {
    bool r;
    if (op == Op::Truth) {
      r = symbol == Symbol::ActionDone ? actionDone : actionAborted;
    } else {
      const double t = symbol == Symbol::StateTime ? stateTime : optionTime;
      r = op == Op::Greater        ? t > value
          : op == Op::GreaterEqual ? t >= value
          : op == Op::Less         ? t < value
                                   : t <= value;
    }
    return r != negate;
  }
};

// The native form of `text`, or nullopt when it needs the script compiler. Accepted:
// `[not] action_done`, `[not] action_aborted`, `state_time|option_time (>|>=|<|<=) number`.
std::optional<BuiltinCondition> parseBuiltinCondition(std::string_view text);

}  // namespace libero
