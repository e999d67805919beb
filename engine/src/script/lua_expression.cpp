#include "script/lua_expression.hpp"

#include "script/lua_value.hpp"

#include <libero/context.hpp>

namespace libero::script {

namespace {

const char* useName(ExpressionUse use) {
  switch (use) {
    case ExpressionUse::Condition: return "condition";
    case ExpressionUse::Script: return "script";
    case ExpressionUse::Value: return "value";
  }
  return "expression";
}

}  // namespace

std::string unalias(std::string message,
                    const std::vector<std::pair<std::string, std::string>>& aliases) {
  // Longest alias first, so that __p1 does not eat the start of __p12.
  for (auto it = aliases.rbegin(); it != aliases.rend(); ++it) {
    for (std::size_t at = message.find(it->first); at != std::string::npos;
         at = message.find(it->first, at + it->second.size()))
      message.replace(at, it->first.size(), it->second);
  }
  return message;
}

LuaExpression::LuaExpression(LuaSandbox& sandbox, ExprSpec spec)
    : sandbox_(sandbox), spec_(std::move(spec)) {}

LuaExpression::~LuaExpression() { luaL_unref(sandbox_.state(), LUA_REGISTRYINDEX, spec_.ref); }

namespace {

struct PushJob {
  const ExprSpec* spec;
  TickContext* ctx;
};

// The type of an input's value (Any: none yet).
ValueType inputType(const ExprInput& in, const TickContext& ctx) {
  return in.param ? typeOf(ctx.params->value(in.id)) : ctx.blackboard->typeAt(in.id);
}

void pushInput(lua_State* L, const ExprInput& in, const TickContext& ctx) {
  if (in.param)
    pushValue(L, ctx.params->value(in.id));
  else
    pushEntry(L, *ctx.blackboard, in.id);
}

// Numbers, booleans and nil are pushed onto the stack space Lua guarantees, which cannot fail.
// Strings, tables and a grown stack allocate, and an allocation failure outside a protected
// call would abort the process, so those pushes run inside the pcall.
int protectedPushAndCall(lua_State* L) {
  const auto* job = static_cast<const PushJob*>(lua_touserdata(L, 1));
  const auto& in = job->spec->inputs;
  lua_settop(L, 0);
  luaL_checkstack(L, static_cast<int>(in.size() + job->spec->outputs.size()) + 2, "too many names");
  lua_rawgeti(L, LUA_REGISTRYINDEX, job->spec->ref);
  for (const ExprInput& i : in) pushInput(L, i, *job->ctx);
  lua_call(L, static_cast<int>(in.size()), 1 + static_cast<int>(job->spec->outputs.size()));
  return 1 + static_cast<int>(job->spec->outputs.size());
}

}  // namespace

int LuaExpression::call(TickContext& ctx) const {
  lua_State* L = sandbox_.state();
  const int base = lua_gettop(L);
  const int nIn = static_cast<int>(spec_.inputs.size());
  const int nOut = static_cast<int>(spec_.outputs.size());
  bool simple = nIn + nOut + 4 <= LUA_MINSTACK;
  // Nil, booleans and numbers (ValueType Any to Double) push without allocating.
  for (const ExprInput& in : spec_.inputs)
    simple = simple && inputType(in, ctx) <= ValueType::Double;
  int rc;
  if (simple) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, spec_.ref);
    for (const ExprInput& in : spec_.inputs) pushInput(L, in, ctx);
    sandbox_.arm();
    rc = lua_pcall(L, nIn, 1 + nOut, 0);
  } else {
    PushJob job{&spec_, &ctx};
    lua_pushcfunction(L, &protectedPushAndCall);
    lua_pushlightuserdata(L, &job);
    sandbox_.arm();
    rc = lua_pcall(L, 1, 1 + nOut, 0);
  }
  if (rc != LUA_OK) {
    int line = 0;
    std::string msg = sandbox_.errorText(-1, &line);
    fail(ctx, base, std::move(msg), line);
  }
  for (int k = 0; k < nOut; ++k) {
    const int idx = base + 2 + k;
    if (lua_isnil(L, idx)) continue;  // not assigned (or assigned nil: an entry cannot be unset)
    const ExprOutput& out = spec_.outputs[k];
    std::string err = storeValue(L, idx, *ctx.blackboard, out.slot, out.alsoRead);
    if (!err.empty()) fail(ctx, base, "'" + out.name + "': " + err);
  }
  return base;
}

void LuaExpression::fail(TickContext& ctx, int base, std::string why, int line) const {
  lua_settop(sandbox_.state(), base);
  std::string unset;
  for (const ExprInput& in : spec_.inputs) {
    if (!in.param && !ctx.blackboard->has(in.id))
      unset += (unset.empty() ? "'" : ", '") + in.name + "'";
  }
  if (!unset.empty()) why += " (never written: " + unset + ")";
  std::string src = spec_.source.size() > 60 ? spec_.source.substr(0, 57) + "..." : spec_.source;
  SourceLocation where = spec_.where;
  if (line > 1 && spec_.source.find('\n') != std::string::npos)
    where.line += line - 1, where.column = 0;
  throw ScriptError(where, std::string(useName(spec_.use)) + " `" + src +
                               "`: " + unalias(std::move(why), spec_.aliases));
}

bool LuaExpression::test(TickContext& ctx) const {
  lua_State* L = sandbox_.state();
  const int base = call(ctx);
  bool result = false;
  switch (lua_type(L, base + 1)) {
    case LUA_TBOOLEAN: result = lua_toboolean(L, base + 1); break;
    case LUA_TNUMBER: result = lua_tonumber(L, base + 1) != 0; break;  // BT.CPP: non-zero is true
    case LUA_TNIL: fail(ctx, base, "the condition gave nil");
    default:
      fail(ctx, base,
           std::string("a condition must give a boolean or a number, not a ") +
               luaL_typename(L, base + 1));
  }
  lua_settop(L, base);
  return result;
}

void LuaExpression::run(TickContext& ctx) const { lua_settop(sandbox_.state(), call(ctx)); }

double LuaExpression::number(TickContext& ctx) const {
  lua_State* L = sandbox_.state();
  const int base = call(ctx);
  double result = 0;
  switch (lua_type(L, base + 1)) {
    case LUA_TNUMBER: result = lua_tonumber(L, base + 1); break;
    case LUA_TBOOLEAN: result = lua_toboolean(L, base + 1) ? 1.0 : 0.0; break;
    case LUA_TNIL: fail(ctx, base, "the value is nil");
    default:
      fail(ctx, base, std::string("a value must be a number, not a ") + luaL_typename(L, base + 1));
  }
  lua_settop(L, base);
  return result;
}

}  // namespace libero::script
