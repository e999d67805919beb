#pragma once
// One sandboxed Lua 5.4 state: a counting allocator with a memory limit, an instruction budget
// per evaluation (a count hook), and a read-only environment with only the safe libraries.
// Not thread-safe: one state is used by one thread at a time (the engine ticks a program's
// robots in turn).
#include "script/script_compiler.hpp"

#include <lua.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace libero::script {

class LuaSandbox {
 public:
  explicit LuaSandbox(const ScriptLimits& limits);
  ~LuaSandbox();
  LuaSandbox(const LuaSandbox&) = delete;
  LuaSandbox& operator=(const LuaSandbox&) = delete;

  lua_State* state() const { return L_; }
  const ScriptLimits& limits() const { return limits_; }
  static LuaSandbox& of(lua_State* L);

  // Starts a new evaluation's instruction budget. Call right before each lua_pcall.
  void arm() { lua_sethook(L_, &budgetHook, LUA_MASKCOUNT, limits_.instructionBudget); }

  // Pushes the read-only environment that compiled chunks and skill files see as _ENV.
  void pushEnvironment() const { lua_rawgeti(L_, LUA_REGISTRYINDEX, envRef_); }
  // Pushes the BT helper functions (kBtHelpers order); returns how many were pushed.
  int pushBtHelpers() const;

  // Loads text as a chunk whose _ENV is `env` (the value on top of the stack, popped), leaving
  // the function on the stack. On a syntax error returns false with Lua's message (chunk
  // name stripped) in `error` and leaves nothing on the stack.
  bool load(std::string_view text, const char* chunkName, std::string& error, int* line = nullptr);

  // Lua's error message at idx without the "chunk:line:" prefix of our own chunks; `line`
  // gets the line number when there was one. Non-string error values are described.
  std::string errorText(int idx, int* line = nullptr) const;

  std::size_t bytesInUse() const { return used_; }
  std::uint64_t allocations() const { return allocations_; }

 private:
  static void* allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize);
  static void budgetHook(lua_State* L, lua_Debug* ar);
  void bootstrap();

  ScriptLimits limits_;
  lua_State* L_ = nullptr;
  std::size_t used_ = 0;
  std::uint64_t allocations_ = 0;
  int envRef_ = LUA_NOREF;
  int helpersRef_ = LUA_NOREF;
};

// The chunk name of compiled expressions; errors in them start with "expr:<line>: ".
inline constexpr const char* kExprChunk = "=expr";

}  // namespace libero::script
