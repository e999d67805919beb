#include "script/lua_sandbox.hpp"

#include "script/lua_stats.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace libero::script {

namespace {

std::atomic<std::uint64_t> gAllocations{0};

// Runs once per state with the full libraries, then is gone: it builds the environment that
// user code sees. Library tables are copied (so a script cannot remove string.dump from the
// real one or reach it) and wrapped in read-only proxies (so one expression cannot change
// math.abs for the next). The string metatable is locked: getmetatable('') gives false.
constexpr const char* kBootstrap = R"lua(
local G, safePrint, safeSetmetatable = ...
local setmetatable, error, tostring, type, pairs, next = G.setmetatable, G.error, G.tostring, G.type, G.pairs, G.next
local function readonly(t, what)
  return setmetatable({}, {
    __index = t,
    __newindex = function(_, k) error("cannot assign " .. what .. tostring(k) .. " (read-only in the sandbox)", 2) end,
    __pairs = function() return next, t, nil end,
    __metatable = false,
  })
end
local function copy(t, except)
  local c = {}
  for k, v in pairs(t) do if not except[k] then c[k] = v end end
  return c
end
G.math.randomseed(0)  -- reproducible runs: the same seed gives the same match
local safe = {}
for _, k in G.ipairs{"assert", "error", "ipairs", "next", "pairs", "pcall", "select", "tonumber",
                     "tostring", "type", "xpcall", "rawequal", "rawget", "rawlen", "getmetatable"} do
  safe[k] = G[k]
end
safe._VERSION = G._VERSION
safe.print = safePrint
safe.setmetatable = safeSetmetatable
local str = copy(G.string, {dump = true})
safe.string = readonly(str, "string.")
safe.math = readonly(copy(G.math, {randomseed = true}), "math.")
safe.table = readonly(copy(G.table, {}), "table.")
safe.utf8 = readonly(copy(G.utf8, {}), "utf8.")
local smt = G.getmetatable("")
smt.__index = str
smt.__metatable = false
local env = readonly(safe, "global ")

local abs, mtype, format, tonumber = G.math.abs, G.math.type, G.string.format, G.tonumber
local function B(v)
  if v == true or v == false then return v end
  if type(v) == "number" then return v ~= 0 end
  if v == nil then error("a condition operand is nil (an entry that was never written)", 2) end
  error("a " .. type(v) .. " cannot be used as a condition", 2)
end
local function num(v)
  if v == true then return 1 elseif v == false then return 0 end
  return v
end
local function eq(a, b)
  if a == nil or b == nil then error("'==' with an entry that was never written", 2) end
  a, b = num(a), num(b)
  local ta, tb = type(a), type(b)
  if ta == "string" and tb == "number" then a = tonumber(a); ta = type(a) end
  if tb == "string" and ta == "number" then b = tonumber(b); tb = type(b) end
  if ta == "number" and tb == "number" then return abs(a - b) <= 1.1920929e-7 end
  if ta ~= tb then error("cannot compare a " .. ta .. " with a " .. tb, 2) end
  return a == b
end
local function andB(a, b) return B(a) and B(b) end
local function orB(a, b) return B(a) or B(b) end
local function text(v)
  if mtype(v) == "integer" then return format("%d", v) end
  if type(v) == "number" then return format("%.6f", v) end
  if type(v) == "string" then return v end
  error("cannot concatenate a " .. type(v), 3)
end
local function cat(a, b) return text(a) .. text(b) end
return env, {B, eq, andB, orB, cat}
)lua";

int safePrint(lua_State* L) {
  const int n = lua_gettop(L);
  std::fputs("libero lua:", stderr);
  for (int i = 1; i <= n; ++i) {
    std::fputc(' ', stderr);
    std::fputs(luaL_tolstring(L, i, nullptr), stderr);
    lua_pop(L, 1);
  }
  std::fputc('\n', stderr);
  return 0;
}

// Finalizers would run user code at arbitrary times (during another evaluation's GC or at
// shutdown), so metatables with __gc are refused.
int safeSetmetatable(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  if (!lua_isnoneornil(L, 2)) {
    luaL_checktype(L, 2, LUA_TTABLE);
    if (lua_getfield(L, 2, "__gc") != LUA_TNIL)
      return luaL_error(L, "__gc metamethods are not allowed");
    lua_pop(L, 1);
  }
  if (luaL_getmetafield(L, 1, "__metatable") != LUA_TNIL)
    return luaL_error(L, "cannot change a protected metatable");
  lua_settop(L, 2);
  lua_setmetatable(L, 1);
  return 1;
}

}  // namespace

std::uint64_t luaAllocationCount() { return gAllocations.load(std::memory_order_relaxed); }

LuaSandbox::LuaSandbox(const ScriptLimits& limits) : limits_(limits) {
  L_ = lua_newstate(&allocate, this);
  if (!L_) throw std::runtime_error("cannot create a Lua state (memory limit too small?)");
  *static_cast<LuaSandbox**>(lua_getextraspace(L_)) = this;
  bootstrap();
}

LuaSandbox::~LuaSandbox() {
  if (L_) lua_close(L_);
}

LuaSandbox& LuaSandbox::of(lua_State* L) {
  return **static_cast<LuaSandbox**>(lua_getextraspace(L));
}

void LuaSandbox::bootstrap() {
  // Only the libraries the sandbox offers are opened at all: no io, os, package, debug, coroutine.
  static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},
                                  {LUA_MATHLIBNAME, luaopen_math},
                                  {LUA_STRLIBNAME, luaopen_string},
                                  {LUA_TABLIBNAME, luaopen_table},
                                  {LUA_UTF8LIBNAME, luaopen_utf8}};
  for (const luaL_Reg& lib : libs) {
    luaL_requiref(L_, lib.name, lib.func, 1);
    lua_pop(L_, 1);
  }
  if (luaL_loadbufferx(L_, kBootstrap, std::strlen(kBootstrap), "=bootstrap", "t") != LUA_OK)
    throw std::runtime_error(std::string("Lua sandbox bootstrap: ") + lua_tostring(L_, -1));
  lua_pushglobaltable(L_);
  lua_pushcfunction(L_, &safePrint);
  lua_pushcfunction(L_, &safeSetmetatable);
  if (lua_pcall(L_, 3, 2, 0) != LUA_OK)
    throw std::runtime_error(std::string("Lua sandbox bootstrap: ") + lua_tostring(L_, -1));
  helpersRef_ = luaL_ref(L_, LUA_REGISTRYINDEX);
  envRef_ = luaL_ref(L_, LUA_REGISTRYINDEX);
}

int LuaSandbox::pushBtHelpers() const {
  lua_rawgeti(L_, LUA_REGISTRYINDEX, helpersRef_);
  const int n = static_cast<int>(lua_rawlen(L_, -1));
  for (int i = 1; i <= n; ++i) lua_rawgeti(L_, -i, i);
  lua_remove(L_, -n - 1);
  return n;
}

bool LuaSandbox::load(std::string_view text, const char* chunkName, std::string& error, int* line) {
  const int envIndex = lua_gettop(L_);
  if (luaL_loadbufferx(L_, text.data(), text.size(), chunkName, "t") != LUA_OK) {
    error = errorText(-1, line);
    lua_settop(L_, envIndex - 1);
    return false;
  }
  lua_pushvalue(L_, envIndex);
  lua_setupvalue(L_, -2, 1);  // the first upvalue of a main chunk is _ENV
  lua_remove(L_, envIndex);
  return true;
}

std::string LuaSandbox::errorText(int idx, int* line) const {
  if (lua_type(L_, idx) != LUA_TSTRING) {
    if (lua_isnil(L_, idx)) return "error called with nil";
    return std::string("error object is a ") + luaL_typename(L_, idx);
  }
  std::string msg = lua_tostring(L_, idx);
  // "expr:3: message" -> "message", line 3. Skill files keep their "file:line:" prefix.
  const std::string prefix = std::string(kExprChunk + 1) + ":";
  if (msg.rfind(prefix, 0) == 0) {
    std::size_t i = prefix.size(), j = i;
    while (j < msg.size() && msg[j] >= '0' && msg[j] <= '9') ++j;
    if (j > i && j + 1 < msg.size() && msg[j] == ':' && msg[j + 1] == ' ') {
      if (line) *line = std::atoi(msg.c_str() + i);
      msg = msg.substr(j + 2);
    }
  }
  return msg;
}

void* LuaSandbox::allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  auto* self = static_cast<LuaSandbox*>(ud);
  const std::size_t old = ptr ? osize : 0;  // for a new block osize is a type tag, not a size
  if (nsize == 0) {
    self->used_ -= old;
    std::free(ptr);
    return nullptr;
  }
  if (nsize > old && self->used_ + (nsize - old) > self->limits_.memoryBytes) return nullptr;
  void* p = std::realloc(ptr, nsize);
  if (!p) return nullptr;
  self->used_ = self->used_ - old + nsize;
  ++self->allocations_;
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  return p;
}

void LuaSandbox::budgetHook(lua_State* L, lua_Debug* ar) {
  // From now on every instruction fails, so a script cannot catch the error with pcall and go
  // on looping; arm() resets the budget for the next evaluation.
  lua_sethook(L, &budgetHook, LUA_MASKCOUNT, 1);
  const int budget = of(L).limits_.instructionBudget;
  // The location of the running function itself (luaL_error would name its caller), with the
  // full chunk name so that long skill paths are not shortened.
  if (lua_getinfo(L, "Sl", ar) && ar->currentline > 0 && ar->source &&
      (ar->source[0] == '@' || ar->source[0] == '='))
    lua_pushfstring(L, "%s:%d: instruction budget of %d exceeded", ar->source + 1, ar->currentline,
                    budget);
  else
    lua_pushfstring(L, "instruction budget of %d exceeded", budget);
  lua_error(L);
}

}  // namespace libero::script
