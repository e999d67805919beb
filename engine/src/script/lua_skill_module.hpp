#pragma once
// One loaded Lua skill file: its sandbox, the manifest it declared, its functions, and the
// instance and tick context the runtime API (motion, input, output, param) acts on during a call.
#include "script/lua_sandbox.hpp"

#include <libero/context.hpp>
#include <libero/manifest.hpp>
#include <libero/node.hpp>

#include <memory>
#include <string>
#include <vector>

namespace libero::script {

// What the API functions need of the running instance.
struct LuaSkillCall {
  const NodeInfo* node = nullptr;
  const std::vector<PortBinding>* ports = nullptr;
  const std::vector<std::pair<std::string, ParamId>>* params = nullptr;
  TickContext* ctx = nullptr;
};

struct LuaSkillModule {
  explicit LuaSkillModule(const ScriptLimits& limits) : sandbox(limits) {}
  ~LuaSkillModule();

  LuaSandbox sandbox;
  std::string path;
  NodeManifest manifest;
  int nameLine = 1;  // where the file names the skill
  int startRef = LUA_NOREF, tickRef = LUA_NOREF, haltRef = LUA_NOREF;
  int inputsRef = LUA_NOREF, outputsRef = LUA_NOREF;  // the self.inputs / self.outputs proxies
  LuaSkillCall current;                               // valid only during a call

  // Splits "path:12: message" into a location and the message.
  std::string locate(std::string message, SourceLocation& where) const;
};

// Loads and runs the file, reads its declaration. On failure adds diagnostics, returns null.
std::shared_ptr<LuaSkillModule> loadLuaSkillModule(const std::string& path,
                                                   const ScriptLimits& limits, Diagnostics& diag);

// Pushes the environment of skill files: the sandbox's globals plus the skill API. Defined in
// lua_skill_api.cpp; the module must outlive the state's use of it.
void pushSkillEnvironment(LuaSkillModule& module);

}  // namespace libero::script
