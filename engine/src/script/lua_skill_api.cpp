// The functions a Lua skill file sees beside the sandbox's globals: `declare.*` for its
// declaration, and motion/input/output/param/now while it runs. They are C closures over the
// module; they raise Lua errors and never let a C++ exception cross Lua's frames (no C++
// object with a destructor is alive when lua_error jumps).
#include "script/lua_skill_module.hpp"
#include "script/lua_value.hpp"

#include <cstring>

namespace libero::script {

namespace {

LuaSkillModule& moduleOf(lua_State* L) {
  return *static_cast<LuaSkillModule*>(lua_touserdata(L, lua_upvalueindex(1)));
}

TickContext& contextOf(lua_State* L) {
  LuaSkillModule& m = moduleOf(L);
  if (!m.current.ctx) luaL_error(L, "the skill API can only be used in start, tick and halt");
  return *m.current.ctx;
}

// --- declaration -------------------------------------------------------------------------

int declarePort(lua_State* L, const char* direction) {
  luaL_checkstring(L, 1);
  luaL_checkstring(L, 2);
  lua_Debug ar;
  int line = 0;
  if (lua_getstack(L, 1, &ar) && lua_getinfo(L, "l", &ar)) line = ar.currentline;
  lua_createtable(L, 0, 6);
  lua_pushstring(L, direction), lua_setfield(L, -2, "direction");
  lua_pushvalue(L, 1), lua_setfield(L, -2, "name");
  lua_pushvalue(L, 2), lua_setfield(L, -2, "type");
  lua_pushvalue(L, 3), lua_setfield(L, -2, "description");
  lua_pushvalue(L, 4), lua_setfield(L, -2, "default");
  lua_pushvalue(L, 5), lua_setfield(L, -2, "options");
  lua_pushinteger(L, line), lua_setfield(L, -2, "line");
  return 1;
}

int declareInput(lua_State* L) { return declarePort(L, "input"); }
int declareOutput(lua_State* L) { return declarePort(L, "output"); }
int declareInOut(lua_State* L) { return declarePort(L, "inout"); }
// declare.param(name, type, default, description, {min=, max=, unit=}): same shape, the
// default third.
int declareParam(lua_State* L) {
  lua_settop(L, 5);
  lua_pushvalue(L, 3);
  lua_pushvalue(L, 4);
  lua_replace(L, 3);  // name, type, description, default, options
  lua_replace(L, 4);
  return declarePort(L, "param");
}

// --- runtime -----------------------------------------------------------------------------

const PortBinding* findPort(lua_State* L, const char* name) {
  const LuaSkillModule& m = moduleOf(L);
  for (const PortBinding& b : *m.current.ports)
    if (b.name() == name) return &b;
  return nullptr;
}

int input(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  TickContext& ctx = contextOf(L);
  const PortBinding* b = findPort(L, name);
  if (!b || b->direction() == PortDirection::Output)
    return luaL_error(L, "no input port '%s'", name);
  if (b->slot() == kNoSlot) {
    pushValue(L, b->literal());
  } else {
    if (!ctx.blackboard->has(b->slot()))
      return luaL_error(L, "input port '%s' reads an entry that was never written", name);
    pushEntry(L, *ctx.blackboard, b->slot());
  }
  return 1;
}

int output(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  luaL_checkany(L, 2);
  TickContext& ctx = contextOf(L);
  const PortBinding* b = findPort(L, name);
  if (!b || b->direction() == PortDirection::Input)
    return luaL_error(L, "no output port '%s'", name);
  if (b->slot() == kNoSlot) return 0;
  bool failed = false;
  {
    std::string err = storeValue(L, 2, *ctx.blackboard, b->slot(), false);
    if (!err.empty()) {
      lua_pushfstring(L, "output port '%s': %s", name, err.c_str());
      failed = true;
    }
  }
  return failed ? lua_error(L) : 0;
}

int inputsIndex(lua_State* L) {  // self.inputs.target
  lua_remove(L, 1);
  return input(L);
}

int outputsNewIndex(lua_State* L) {  // self.outputs.reached = true
  lua_remove(L, 1);
  return output(L);
}

int param(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  TickContext& ctx = contextOf(L);
  const LuaSkillModule& m = moduleOf(L);
  for (const auto& [n, id] : *m.current.params) {
    if (std::strcmp(n.c_str(), name) == 0) {
      pushValue(L, ctx.params->value(id));
      return 1;
    }
  }
  return luaL_error(L, "parameter '%s' is not declared by this skill", name);
}

int now(lua_State* L) {
  lua_pushnumber(L, contextOf(L).time);
  return 1;
}

MotionCommand& motionOf(lua_State* L) {
  TickContext& ctx = contextOf(L);
  if (!ctx.motion) luaL_error(L, "no motion interface in this tick context");
  return *ctx.motion;
}

int velocity(lua_State* L) {
  const double vx = luaL_checknumber(L, 1), vy = luaL_checknumber(L, 2), w = luaL_checknumber(L, 3);
  motionOf(L).setVelocity(vx, vy, w);
  return 0;
}
int walkTo(lua_State* L) {
  const Pose2 p{luaL_checknumber(L, 1), luaL_checknumber(L, 2), luaL_optnumber(L, 3, 0)};
  motionOf(L).walkTo(p);
  return 0;
}
int kick(lua_State* L) {
  static const char* const feet[] = {"auto", "left", "right", nullptr};
  const double dir = luaL_checknumber(L, 1), strength = luaL_optnumber(L, 2, 1);
  const int foot = luaL_checkoption(L, 3, "auto", feet);
  motionOf(L).kick(dir, strength, static_cast<Foot>(foot));
  return 0;
}
int head(lua_State* L) {
  const double yaw = luaL_checknumber(L, 1), pitch = luaL_checknumber(L, 2);
  motionOf(L).head(yaw, pitch);
  return 0;
}
int stand(lua_State* L) { return motionOf(L).specialMotion(SpecialMotion::Stand), 0; }
int getUp(lua_State* L) { return motionOf(L).specialMotion(SpecialMotion::GetUp), 0; }
int stop(lua_State* L) { return motionOf(L).stop(), 0; }

int refuseAssignment(lua_State* L) {
  return luaL_error(L, "cannot assign global '%s' in a skill file (use local)",
                    luaL_tolstring(L, 2, nullptr));
}

void setFunctions(lua_State* L, LuaSkillModule& m, const luaL_Reg* fns) {
  for (; fns->name; ++fns) {
    lua_pushlightuserdata(L, &m);
    lua_pushcclosure(L, fns->func, 1);
    lua_setfield(L, -2, fns->name);
  }
}

// Wraps the table on top in an empty proxy: reads go through, writes go to `newIndex`.
void makeProxy(lua_State* L, LuaSkillModule& m, lua_CFunction index, lua_CFunction newIndex) {
  lua_newtable(L);           // proxy
  lua_createtable(L, 0, 3);  // its metatable
  if (index) {
    lua_pushlightuserdata(L, &m);
    lua_pushcclosure(L, index, 1);
  } else {
    lua_pushvalue(L, -3);
  }
  lua_setfield(L, -2, "__index");
  lua_pushlightuserdata(L, &m);
  lua_pushcclosure(L, newIndex, 1);
  lua_setfield(L, -2, "__newindex");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
  lua_remove(L, -2);
}

}  // namespace

void pushSkillEnvironment(LuaSkillModule& m) {
  lua_State* L = m.sandbox.state();
  // self.inputs / self.outputs, shared by every instance (they act on the current call).
  lua_newtable(L);
  makeProxy(L, m, &inputsIndex, &outputsNewIndex);
  m.inputsRef = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_newtable(L);
  makeProxy(L, m, &inputsIndex, &outputsNewIndex);
  m.outputsRef = luaL_ref(L, LUA_REGISTRYINDEX);

  lua_newtable(L);  // the API table; missing names fall through to the sandbox's globals
  static const luaL_Reg api[] = {
      {"input", input}, {"output", output}, {"param", param}, {"now", now}, {nullptr, nullptr}};
  setFunctions(L, m, api);
  static const luaL_Reg motion[] = {{"velocity", velocity}, {"walk_to", walkTo}, {"kick", kick},
                                    {"head", head},         {"stand", stand},    {"get_up", getUp},
                                    {"stop", stop},         {nullptr, nullptr}};
  lua_newtable(L);
  setFunctions(L, m, motion);
  makeProxy(L, m, nullptr, &refuseAssignment);
  lua_setfield(L, -2, "motion");
  static const luaL_Reg declare[] = {{"input", declareInput},
                                     {"output", declareOutput},
                                     {"inout", declareInOut},
                                     {"param", declareParam},
                                     {nullptr, nullptr}};
  lua_newtable(L);
  setFunctions(L, m, declare);
  makeProxy(L, m, nullptr, &refuseAssignment);
  lua_setfield(L, -2, "declare");
  lua_createtable(L, 0, 1);
  m.sandbox.pushEnvironment();
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  makeProxy(L, m, nullptr, &refuseAssignment);
}

}  // namespace libero::script
