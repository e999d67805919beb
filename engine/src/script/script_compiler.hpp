#pragma once
// The builder's view of the scripting language: parse a condition or script written in a file,
// tell which names it reads and writes, then compile it against names the builder resolved to
// blackboard slots and parameters. Lua 5.4 is the one implementation (lua_compiler.cpp).
#include <libero/blackboard.hpp>
#include <libero/error.hpp>
#include <libero/expression.hpp>
#include <libero/params.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace libero {

enum class ExpressionUse {
  Condition,  // a boolean: Condition nodes, _skipIf/_while/..., transitions, invoke/commit
  Script,     // statements with assignments: Script nodes, _onSuccess/_post/...
  Value,      // a number: utilities, tuner setpoints
};

// The dialect an expression is written in. BtScript is BehaviorTree.CPP's script syntax
// (`&&`, `||`, `!`, `!=`, `:=`, single-quoted strings), translated to Lua before parsing;
// Auto picks BtScript when the text uses one of its operators, Lua otherwise.
enum class Dialect { Auto, Lua, BtScript };

struct ScriptNames {
  std::vector<std::string> reads;   // identifiers read, in order of first use, no duplicates
  std::vector<std::string> writes;  // identifiers assigned (`x = v` in Lua, `x := v` in BT)
};

// What an identifier resolved to.
struct ResolvedName {
  std::string name;
  enum class Kind { Slot, Param } kind = Kind::Slot;
  SlotId slot = kNoSlot;
  ParamId param = kNoParam;
  ValueType type = ValueType::Any;
};

class ScriptCompiler {
 public:
  virtual ~ScriptCompiler() = default;

  // Syntax check and name analysis. On a syntax error, adds a diagnostic at `where` (the
  // attribute's location) with Lua's own message, and returns nullopt.
  virtual std::optional<ScriptNames> parse(const std::string& text, ExpressionUse use,
                                           Dialect dialect, const SourceLocation& where,
                                           Diagnostics& diag) = 0;

  // Compiles a parsed expression. `names` holds every name of parse().reads and .writes,
  // resolved. The returned expression lives as long as this compiler.
  virtual const Expression* compile(const std::string& text, ExpressionUse use, Dialect dialect,
                                    const SourceLocation& where,
                                    const std::vector<ResolvedName>& names, Diagnostics& diag) = 0;
};

// Limits of the sandbox, per Lua state and per evaluation.
struct ScriptLimits {
  std::size_t memoryBytes = 8u << 20;  // per Lua state
  int instructionBudget = 100000;      // per evaluation (counted by a Lua hook)
};

// A compiler backed by one sandboxed Lua state, owned by the program it builds for.
std::unique_ptr<ScriptCompiler> makeLuaScriptCompiler(const ScriptLimits& limits = {});

}  // namespace libero
