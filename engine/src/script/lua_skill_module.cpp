// Loading a Lua skill file: run it once in its sandbox and turn the table it returns into a
// NodeManifest. The declaration is read with raw accesses, so no metamethod of the file runs
// outside the protected call that executed it.
#include "script/lua_skill_module.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace libero::script {

namespace {

// The first line of text containing needle (1-based), or 1: where to point for file-level
// problems (the skill's name, a missing function), which Lua gives no line for.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = needle.empty() ? std::string::npos : text.find(needle);
  if (at == std::string::npos) return 1;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

int rawField(lua_State* L, int table, const char* key) {
  lua_pushstring(L, key);
  return lua_rawget(L, table < 0 ? table - 1 : table);
}

std::string stringField(lua_State* L, int table, const char* key) {
  std::string s;
  if (rawField(L, table, key) == LUA_TSTRING) s = lua_tostring(L, -1);
  lua_pop(L, 1);
  return s;
}

double numberField(lua_State* L, int table, const char* key, double fallback) {
  double d = fallback;
  if (rawField(L, table, key) == LUA_TNUMBER) d = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return d;
}

// A default as the text of a port attribute ("0.5", "true", "1;2;0").
std::optional<std::string> defaultText(lua_State* L, int idx) {
  char buf[64];
  switch (lua_type(L, idx)) {
    case LUA_TSTRING: return std::string(lua_tostring(L, idx));
    case LUA_TBOOLEAN: return std::string(lua_toboolean(L, idx) ? "true" : "false");
    case LUA_TNUMBER:
      if (lua_isinteger(L, idx))
        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(lua_tointeger(L, idx)));
      else
        std::snprintf(buf, sizeof buf, "%.17g", lua_tonumber(L, idx));
      return std::string(buf);
    default: return std::nullopt;
  }
}

class DeclarationReader {
 public:
  DeclarationReader(LuaSkillModule& m, const std::string& text, Diagnostics& diag)
      : m_(m), L_(m.sandbox.state()), text_(text), diag_(diag) {}

  // The declaration table is on top of the stack.
  bool read() {
    const int before = static_cast<int>(diag_.size());
    NodeManifest& man = m_.manifest;
    man.id = stringField(L_, -1, "name");
    int nameLine = lineOf(text_, "\"" + man.id + "\"");
    if (nameLine == 1) nameLine = lineOf(text_, "'" + man.id + "'");
    m_.nameLine = nameLine;
    if (man.id.empty()) error(1, "a Lua skill needs a name (name = \"MySkill\")");
    man.description = stringField(L_, -1, "description");
    man.plugin = "lua:" + m_.path;
    const std::string category = stringField(L_, -1, "category");
    if (category == "condition")
      man.category = NodeCategory::Condition;
    else if (!category.empty() && category != "action")
      error(lineOf(text_, "category"),
            "category must be \"action\" or \"condition\", not \"" + category + "\"");
    list("ports", [&](int line) { port(line); });
    list("params", [&](int line) { param(line); });
    m_.startRef = function("start", false, nameLine);
    m_.tickRef = function("tick", true, nameLine);
    m_.haltRef = function("halt", false, nameLine);
    return static_cast<int>(diag_.size()) == before;
  }

 private:
  void error(int line, std::string message) { diag_.error({m_.path, line, 0}, std::move(message)); }

  template <class F>
  void list(const char* key, F each) {
    const int t = rawField(L_, -1, key);
    if (t == LUA_TTABLE) {
      const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L_, -1));
      for (lua_Integer i = 1; i <= n; ++i) {
        lua_rawgeti(L_, -1, i);
        if (lua_type(L_, -1) == LUA_TTABLE && rawField(L_, -1, "line") == LUA_TNUMBER) {
          const int line = static_cast<int>(lua_tointeger(L_, -1));
          lua_pop(L_, 1);
          each(line);
        } else {
          lua_pop(L_, lua_type(L_, -1) == LUA_TTABLE ? 1 : 0);
          error(lineOf(text_, key),
                std::string(key) + "[" + std::to_string(i) + "] must be made with declare.*");
        }
        lua_pop(L_, 1);
      }
    } else if (t != LUA_TNIL) {
      error(lineOf(text_, key), std::string(key) + " must be a list");
    }
    lua_pop(L_, 1);
  }

  std::optional<ValueType> type(int line, const std::string& what, const std::string& name) {
    const std::string t = stringField(L_, -1, "type");
    auto vt = valueTypeFromString(t);
    if (!vt)
      error(line, what + " '" + name + "': unknown type '" + t +
                      "' (bool, int, double, string, vec2, pose2, any)");
    return vt;
  }

  void port(int line) {
    PortSpec p;
    p.name = stringField(L_, -1, "name");
    const std::string dir = stringField(L_, -1, "direction");
    if (dir == "param") return error(line, "'" + p.name + "' is a parameter; list it under params");
    p.direction = dir == "input"    ? PortDirection::Input
                  : dir == "output" ? PortDirection::Output
                                    : PortDirection::InOut;
    auto vt = type(line, "port", p.name);
    if (!vt) return;
    p.type = *vt;
    p.description = stringField(L_, -1, "description");
    rawField(L_, -1, "default");
    p.defaultValue = defaultText(L_, -1);
    lua_pop(L_, 1);
    if (p.defaultValue && !p.defaultValue->empty() && p.defaultValue->front() != '{' &&
        !parseLiteral(p.type, *p.defaultValue))
      return error(line, "port '" + p.name + "': default '" + *p.defaultValue + "' is not a " +
                             std::string(toString(p.type)));
    if (m_.manifest.port(p.name)) return error(line, "port '" + p.name + "' is declared twice");
    m_.manifest.ports.push_back(std::move(p));
  }

  void param(int line) {
    ParamSpec s;
    s.name = stringField(L_, -1, "name");
    if (stringField(L_, -1, "direction") != "param")
      return error(line, "'" + s.name + "' is a port; list it under ports");
    auto vt = type(line, "parameter", s.name);
    if (!vt) return;
    s.type = *vt;
    s.description = stringField(L_, -1, "description");
    rawField(L_, -1, "default");
    std::optional<std::string> def = defaultText(L_, -1);
    lua_pop(L_, 1);
    std::optional<Value> v = def ? parseLiteral(s.type, *def) : std::nullopt;
    if (!v)
      return error(line, "parameter '" + s.name + "' needs a default of type " +
                             std::string(toString(s.type)));
    s.defaultValue = *v;
    if (rawField(L_, -1, "options") == LUA_TTABLE) {
      s.min = numberField(L_, -1, "min", s.min);
      s.max = numberField(L_, -1, "max", s.max);
      s.unit = stringField(L_, -1, "unit");
    }
    lua_pop(L_, 1);
    m_.manifest.params.push_back(std::move(s));
  }

  int function(const char* key, bool required, int line) {
    const int t = rawField(L_, -1, key);
    if (t == LUA_TFUNCTION) return luaL_ref(L_, LUA_REGISTRYINDEX);
    lua_pop(L_, 1);
    if (t != LUA_TNIL)
      error(lineOf(text_, key), std::string(key) + " must be a function");
    else if (required)
      error(line, "skill '" + m_.manifest.id + "' has no " + key + " function");
    return LUA_NOREF;
  }

  LuaSkillModule& m_;
  lua_State* L_;
  const std::string& text_;
  Diagnostics& diag_;
};

}  // namespace

LuaSkillModule::~LuaSkillModule() = default;  // the state, and every reference, goes with sandbox

std::string LuaSkillModule::locate(std::string message, SourceLocation& where) const {
  where.file = path;
  const std::string prefix = path + ":";
  if (message.rfind(prefix, 0) == 0) {
    std::size_t i = prefix.size(), j = i;
    while (j < message.size() && message[j] >= '0' && message[j] <= '9') ++j;
    if (j > i && j + 1 < message.size() && message[j] == ':' && message[j + 1] == ' ') {
      where.line = std::stoi(message.substr(i, j - i));
      message = message.substr(j + 2);
    }
  }
  return message;
}

std::shared_ptr<LuaSkillModule> loadLuaSkillModule(const std::string& path,
                                                   const ScriptLimits& limits, Diagnostics& diag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.error({path, 0, 0}, "cannot read Lua skill file");
    return nullptr;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();

  auto m = std::make_shared<LuaSkillModule>(limits);
  m->path = path;
  lua_State* L = m->sandbox.state();
  pushSkillEnvironment(*m);
  std::string error;
  if (!m->sandbox.load(text, ("@" + path).c_str(), error)) {
    SourceLocation where;
    error = m->locate(error, where);
    diag.error(where, "syntax error: " + error);
    return nullptr;
  }
  m->sandbox.arm();
  if (lua_pcall(L, 0, 1, 0) != LUA_OK) {
    SourceLocation where;
    std::string msg = m->locate(m->sandbox.errorText(-1), where);
    lua_pop(L, 1);
    diag.error(where, "error while loading: " + msg);
    return nullptr;
  }
  if (!lua_istable(L, -1)) {
    lua_pop(L, 1);
    diag.error({path, 1, 0}, "a Lua skill file must return its declaration table");
    return nullptr;
  }
  const bool ok = DeclarationReader(*m, text, diag).read();
  lua_pop(L, 1);
  return ok ? m : nullptr;
}

}  // namespace libero::script
