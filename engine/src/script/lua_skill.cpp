// LuaSkill: a libero::Skill whose start/tick/halt are the functions of a Lua skill file. Each
// instance (one per node per robot) has its own `self` table in the file's Lua state, made at its
// first call: an instance may be constructed off the loop thread (hot reload builds ahead), and
// only the thread that ticks may touch the shared state.
#include "script/lua_skill.hpp"

#include "script/lua_skill_module.hpp"

#include <libero/behavior.hpp>

#include <cstring>

namespace libero {

namespace {

using script::LuaSkillModule;

class LuaSkill final : public Skill {
 public:
  LuaSkill(NodeConfig& config, std::shared_ptr<LuaSkillModule> module)
      : Skill(config), module_(std::move(module)) {
    for (const PortSpec& p : module_->manifest.ports)
      if (const PortBinding* b = config.binding(p.name)) ports_.push_back(*b);
    for (const ParamSpec& s : module_->manifest.params) {
      try {
        params_.emplace_back(s.name, config.param<double>(s.name).id());
      } catch (const std::logic_error&) {
        // Not in the program's table: param() reports it if the skill asks for it.
      }
    }
  }

  ~LuaSkill() override {
    if (selfRef_ != LUA_NOREF) luaL_unref(module_->sandbox.state(), LUA_REGISTRYINDEX, selfRef_);
  }

 protected:
  // The first tick runs start(self), then tick(self); later ticks run tick(self).
  Status onStart(TickContext& ctx) override {
    call(module_->startRef, ctx, false, "start");
    return call(module_->tickRef, ctx, true, "tick");
  }
  Status onRunning(TickContext& ctx) override { return call(module_->tickRef, ctx, true, "tick"); }
  void onHalted(TickContext& ctx) override { call(module_->haltRef, ctx, false, "halt"); }

 private:
  void makeSelf() {
    lua_State* L = module_->sandbox.state();
    lua_createtable(L, 0, 4);
    lua_rawgeti(L, LUA_REGISTRYINDEX, module_->inputsRef);
    lua_setfield(L, -2, "inputs");
    lua_rawgeti(L, LUA_REGISTRYINDEX, module_->outputsRef);
    lua_setfield(L, -2, "outputs");
    lua_pushlstring(L, info().name().data(), info().name().size());
    lua_setfield(L, -2, "name");
    const std::string path = info().path();
    lua_pushlstring(L, path.data(), path.size());
    lua_setfield(L, -2, "path");
    selfRef_ = luaL_ref(L, LUA_REGISTRYINDEX);
  }

  Status call(int ref, TickContext& ctx, bool wantStatus, const char* what) {
    if (ref == LUA_NOREF) return Status::Idle;
    if (selfRef_ == LUA_NOREF) makeSelf();
    lua_State* L = module_->sandbox.state();
    const int base = lua_gettop(L);
    lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
    lua_rawgeti(L, LUA_REGISTRYINDEX, selfRef_);
    module_->current = {&info(), &ports_, &params_, &ctx};
    module_->sandbox.arm();
    const int rc = lua_pcall(L, 1, 1, 0);
    module_->current = {};
    SourceLocation where{module_->path, 0, 0};
    if (rc != LUA_OK) {
      std::string msg = module_->locate(module_->sandbox.errorText(-1), where);
      lua_settop(L, base);
      throw ScriptError(where, std::string(what) + ": " + msg);
    }
    Status s = Status::Idle;
    if (wantStatus) {
      const char* r = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : nullptr;
      if (r && std::strcmp(r, "running") == 0)
        s = Status::Running;
      else if (r && std::strcmp(r, "success") == 0)
        s = Status::Success;
      else if (r && std::strcmp(r, "failure") == 0)
        s = Status::Failure;
      else {
        std::string got = r ? "'" + std::string(r) + "'" : std::string("a ") + luaL_typename(L, -1);
        lua_settop(L, base);
        throw ScriptError(where,
                          "tick must return \"running\", \"success\" or \"failure\", not " + got);
      }
    }
    lua_settop(L, base);
    return s;
  }

  std::shared_ptr<LuaSkillModule> module_;
  std::vector<PortBinding> ports_;
  std::vector<std::pair<std::string, ParamId>> params_;
  int selfRef_ = LUA_NOREF;
};

}  // namespace

bool loadLuaSkill(const std::string& path, Registry& registry, Diagnostics& diag,
                  const ScriptLimits& limits) {
  std::shared_ptr<LuaSkillModule> module = script::loadLuaSkillModule(path, limits, diag);
  if (!module) return false;
  std::string error;
  NodeManifest manifest = module->manifest;
  const std::string id = manifest.id;
  auto factory = [module](NodeConfig& c) -> std::unique_ptr<Behavior> {
    return std::make_unique<LuaSkill>(c, module);
  };
  if (!registry.add(std::move(manifest), factory, &error)) {
    diag.error({path, module->nameLine, 0}, "skill name '" + id + "' is taken: " + error);
    return false;
  }
  return true;
}

bool loadLuaSkill(const std::string& path, Registry& registry, Diagnostics& diag) {
  return loadLuaSkill(path, registry, diag, ScriptLimits{});
}

}  // namespace libero
