#pragma once
// A compiled expression: a Lua function in the registry whose parameters are the names it
// reads (then the names it only writes, left nil). Evaluating pushes the slot and parameter
// values by id, calls it under the instruction budget, and stores the returned written values
// into their slots. No string is looked up and, for numbers and booleans, nothing is allocated.
#include "script/lua_sandbox.hpp"

#include <libero/expression.hpp>

#include <string>
#include <utility>
#include <vector>

namespace libero::script {

struct ExprInput {
  bool param = false;  // a parameter (id is a ParamId) or a blackboard slot (a SlotId)
  std::uint32_t id = 0;
  std::string name;
};

struct ExprOutput {
  SlotId slot = kNoSlot;
  bool alsoRead = false;  // passed in as well: an unchanged value is not written back
  std::string name;
};

struct ExprSpec {
  int ref = LUA_NOREF;  // the function, in the registry
  ExpressionUse use = ExpressionUse::Condition;
  SourceLocation where;
  std::string source;
  std::vector<ExprInput> inputs;
  std::vector<ExprOutput> outputs;
  std::vector<std::pair<std::string, std::string>> aliases;  // Lua identifier -> dotted name
};

class LuaExpression final : public Expression {
 public:
  LuaExpression(LuaSandbox& sandbox, ExprSpec spec);
  ~LuaExpression() override;

  bool test(TickContext& ctx) const override;
  void run(TickContext& ctx) const override;
  double number(TickContext& ctx) const override;
  const SourceLocation& where() const override { return spec_.where; }
  const std::string& source() const override { return spec_.source; }

 private:
  // Calls the function and stores its writes; returns the stack top before the call (the
  // script's value is at base + 1; the caller resets the top to base).
  int call(TickContext& ctx) const;
  [[noreturn]] void fail(TickContext& ctx, int base, std::string why, int line = 0) const;

  LuaSandbox& sandbox_;
  ExprSpec spec_;
};

// Replaces the Lua identifiers of dotted names (`__p1`) in a message by the names themselves.
std::string unalias(std::string message,
                    const std::vector<std::pair<std::string, std::string>>& aliases);

}  // namespace libero::script
