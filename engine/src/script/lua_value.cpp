#include "script/lua_value.hpp"

#include <cmath>
#include <cstdio>

namespace libero::script {

namespace {

std::string describe(lua_State* L, int idx) {
  if (lua_type(L, idx) == LUA_TNUMBER) {
    char buf[64];
    if (lua_isinteger(L, idx))
      std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(lua_tointeger(L, idx)));
    else
      std::snprintf(buf, sizeof buf, "%.17g", lua_tonumber(L, idx));
    return buf;
  }
  return std::string("a ") + luaL_typename(L, idx);
}

bool field(lua_State* L, int idx, const char* name, double& out) {
  const bool ok = lua_getfield(L, idx, name) == LUA_TNUMBER;
  if (ok) out = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return ok;
}

std::string mismatch(lua_State* L, int idx, ValueType type) {
  return "cannot store " + describe(L, idx) + " into an entry of type " +
         std::string(toString(type));
}

}  // namespace

namespace {

void push(lua_State* L, std::monostate) { lua_pushnil(L); }
void push(lua_State* L, bool b) { lua_pushboolean(L, b); }
void push(lua_State* L, std::int64_t i) { lua_pushinteger(L, static_cast<lua_Integer>(i)); }
void push(lua_State* L, double d) { lua_pushnumber(L, d); }
void push(lua_State* L, const std::string& s) { lua_pushlstring(L, s.data(), s.size()); }
void push(lua_State* L, const Vec2& p) {
  lua_createtable(L, 0, 2);
  lua_pushnumber(L, p.x()), lua_setfield(L, -2, "x");
  lua_pushnumber(L, p.y()), lua_setfield(L, -2, "y");
}
void push(lua_State* L, const Pose2& p) {
  lua_createtable(L, 0, 3);
  lua_pushnumber(L, p.x), lua_setfield(L, -2, "x");
  lua_pushnumber(L, p.y), lua_setfield(L, -2, "y");
  lua_pushnumber(L, p.theta), lua_setfield(L, -2, "theta");
}

}  // namespace

void pushValue(lua_State* L, const Value& v) {
  std::visit([L](const auto& x) { push(L, x); }, v);
}

void pushEntry(lua_State* L, const Blackboard& bb, SlotId slot) {
  bb.visit(slot, [L](const auto& x) { push(L, x); });
}

std::string toValue(lua_State* L, int idx, ValueType type, Value& out) {
  idx = lua_absindex(L, idx);
  const int lt = lua_type(L, idx);
  switch (type) {
    case ValueType::Any:  // an empty weakly typed entry takes the Lua type
      if (lt == LUA_TBOOLEAN) return toValue(L, idx, ValueType::Bool, out);
      if (lt == LUA_TNUMBER)
        return toValue(L, idx, lua_isinteger(L, idx) ? ValueType::Int : ValueType::Double, out);
      if (lt == LUA_TSTRING) return toValue(L, idx, ValueType::String, out);
      if (lt == LUA_TTABLE) {
        double t;
        return toValue(L, idx, field(L, idx, "theta", t) ? ValueType::Pose2 : ValueType::Vec2, out);
      }
      return "cannot store " + describe(L, idx) + " in the blackboard";
    case ValueType::Bool:
      if (lt != LUA_TBOOLEAN) return mismatch(L, idx, type);
      out = static_cast<bool>(lua_toboolean(L, idx));
      return {};
    case ValueType::Int: {
      if (lt != LUA_TNUMBER) return mismatch(L, idx, type);
      if (lua_isinteger(L, idx)) {
        out = static_cast<std::int64_t>(lua_tointeger(L, idx));
        return {};
      }
      const double d = lua_tonumber(L, idx);
      if (std::floor(d) != d || !(std::fabs(d) < 9.2e18))
        return "cannot store " + describe(L, idx) + " into an int entry (not a whole number)";
      out = static_cast<std::int64_t>(d);
      return {};
    }
    case ValueType::Double:
      if (lt != LUA_TNUMBER) return mismatch(L, idx, type);
      out = static_cast<double>(lua_tonumber(L, idx));
      return {};
    case ValueType::String: {
      if (lt != LUA_TSTRING) return mismatch(L, idx, type);
      std::size_t n = 0;
      const char* s = lua_tolstring(L, idx, &n);
      out = std::string(s, n);
      return {};
    }
    case ValueType::Vec2: {
      double x, y;
      if (lt != LUA_TTABLE || !field(L, idx, "x", x) || !field(L, idx, "y", y))
        return mismatch(L, idx, type) + " (expected a table {x=, y=})";
      out = Vec2(x, y);
      return {};
    }
    case ValueType::Pose2: {
      Pose2 p;
      if (lt != LUA_TTABLE || !field(L, idx, "x", p.x) || !field(L, idx, "y", p.y) ||
          !field(L, idx, "theta", p.theta))
        return mismatch(L, idx, type) + " (expected a table {x=, y=, theta=})";
      out = p;
      return {};
    }
  }
  return "unknown entry type";
}

std::string storeValue(lua_State* L, int idx, Blackboard& bb, SlotId slot, bool skipIfEqual) {
  ValueType type = bb.schema().info(slot).type;
  if (type == ValueType::Any) type = bb.typeAt(slot);  // keeps the type of its first write
  // Fast paths for the scalar types, which must not allocate.
  const int lt = lua_type(L, idx);
  if (type == ValueType::Bool && lt == LUA_TBOOLEAN) {
    const bool v = lua_toboolean(L, idx);
    const bool* cur = bb.get<bool>(slot);
    if (!(skipIfEqual && cur && *cur == v)) bb.set<bool>(slot, bool(v));
    return {};
  }
  if (type == ValueType::Double && lt == LUA_TNUMBER) {
    const double v = lua_tonumber(L, idx);
    const double* cur = bb.get<double>(slot);
    if (!(skipIfEqual && cur && *cur == v)) bb.set<double>(slot, double(v));
    return {};
  }
  Value v;
  std::string err = toValue(L, idx, type, v);
  if (!err.empty()) return err;
  if (skipIfEqual && bb.holds(slot, v)) return {};
  std::visit(
      [&](auto&& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (!std::is_same_v<T, std::monostate>) bb.set<T>(slot, std::move(x));
      },
      v);
  return {};
}

}  // namespace libero::script
