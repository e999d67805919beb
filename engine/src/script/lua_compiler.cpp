// The ScriptCompiler of script_compiler.hpp, backed by one LuaSandbox. An expression becomes
//   return function(<reads>, <write-only names>) <body> return (<value>), <writes> end
// loaded once at build time and kept in the registry (see lua_expression.hpp).
#include "script/bt_translator.hpp"
#include "script/lua_expression.hpp"
#include "script/lua_names.hpp"
#include "script/lua_sandbox.hpp"

#include <algorithm>
#include <cctype>
#include <map>

namespace libero {

namespace {

using script::LuaSandbox;

struct Prepared {
  std::string body;  // Lua: statements, then `return (value\n)`
  bool translated = false;
  script::NameAnalysis names;
  std::vector<std::string> params;  // reads, then names only written
  std::vector<std::pair<std::string, std::string>> aliases;
};

SourceLocation at(const SourceLocation& where, int line, int column) {
  SourceLocation loc = where;
  if (line > 1)
    loc.line += line - 1, loc.column = column;
  else if (loc.column > 0)
    loc.column += column - 1;
  return loc;
}

bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); });
}

class LuaScriptCompiler final : public ScriptCompiler {
 public:
  explicit LuaScriptCompiler(const ScriptLimits& limits) : sandbox_(limits) {}
  ~LuaScriptCompiler() override { expressions_.clear(); }  // they unref from the state

  std::optional<ScriptNames> parse(const std::string& text, ExpressionUse use, Dialect dialect,
                                   const SourceLocation& where, Diagnostics& diag) override {
    std::optional<Prepared> p = prepare(text, use, dialect, where, diag);
    if (!p) return std::nullopt;
    lua_State* L = sandbox_.state();
    sandbox_.pushEnvironment();
    std::string error;
    int line = 0;
    if (!sandbox_.load(chunk(*p), script::kExprChunk, error, &line)) {
      syntaxError(text, *p, where, error, line, diag);
      return std::nullopt;
    }
    lua_pop(L, 1);
    return p->names.names;
  }

  const Expression* compile(const std::string& text, ExpressionUse use, Dialect dialect,
                            const SourceLocation& where, const std::vector<ResolvedName>& names,
                            Diagnostics& diag) override {
    std::optional<Prepared> p = prepare(text, use, dialect, where, diag);
    if (!p) return nullptr;
    std::map<std::string, const ResolvedName*> byName;
    for (const ResolvedName& n : names) byName[n.name] = &n;
    script::ExprSpec spec;
    spec.use = use;
    spec.where = where;
    spec.source = text;
    spec.aliases = p->aliases;
    bool ok = true;
    auto resolved = [&](const std::string& n) -> const ResolvedName* {
      auto it = byName.find(n);
      if (it != byName.end()) return it->second;
      diag.error(where, "'" + n + "' was not resolved to a blackboard entry or parameter");
      ok = false;
      return nullptr;
    };
    const ScriptNames& sn = p->names.names;
    for (const std::string& n : sn.reads) {
      if (const ResolvedName* r = resolved(n)) {
        const bool param = r->kind == ResolvedName::Kind::Param;
        spec.inputs.push_back({param, param ? r->param : r->slot, n});
      }
    }
    for (const std::string& n : sn.writes) {
      const ResolvedName* r = resolved(n);
      if (!r) continue;
      if (r->kind == ResolvedName::Kind::Param || r->slot == kNoSlot) {
        diag.error(where, "'" + n + "' is a parameter; expressions cannot assign parameters");
        ok = false;
        continue;
      }
      const bool alsoRead = std::find(sn.reads.begin(), sn.reads.end(), n) != sn.reads.end();
      spec.outputs.push_back({r->slot, alsoRead, n});
    }
    if (!ok) return nullptr;
    spec.ref = instantiate(*p, text, where, diag);
    if (spec.ref == LUA_NOREF) return nullptr;
    expressions_.push_back(std::make_unique<script::LuaExpression>(sandbox_, std::move(spec)));
    return expressions_.back().get();
  }

 private:
  std::optional<Prepared> prepare(const std::string& text, ExpressionUse use, Dialect dialect,
                                  const SourceLocation& where, Diagnostics& diag) const {
    Prepared p;
    if (dialect == Dialect::Auto)
      dialect = script::looksLikeBtScript(text) ? Dialect::BtScript : Dialect::Lua;
    if (blank(text)) {
      diag.error(where, "empty expression");
      return std::nullopt;
    }
    if (dialect == Dialect::BtScript) {
      auto r = script::translateBtScript(text);
      if (auto* e = std::get_if<script::TranslateError>(&r)) {
        diag.error(at(where, e->line, e->column), "BT script: " + e->message);
        return std::nullopt;
      }
      auto& code = std::get<script::LuaCode>(r);
      // A script's value is unused; returning the assigned name would count it as a read.
      const bool noValue = use == ExpressionUse::Script && code.endsWithAssignment;
      p.body = code.statements + "return (" + (noValue ? std::string("nil") : code.value) + ")";
      p.translated = true;
    } else if (use == ExpressionUse::Script) {
      p.body = text + "\nreturn (nil)";
    } else {
      p.body = "return (" + text + "\n)";
    }
    auto names = script::analyzeNames(p.body, p.translated);
    if (auto* e = std::get_if<script::NameError>(&names)) {
      int line = 1, column = 1;
      for (std::size_t i = 0; i < e->offset; ++i) {
        if (p.body[i] == '\n')
          ++line, column = 1;
        else
          ++column;
      }
      // Columns are exact for Lua text ("return (" precedes a condition on its first line).
      if (!p.translated && use != ExpressionUse::Script && line == 1) column -= 8;
      diag.error(p.translated ? where : at(where, line, column), e->message);
      return std::nullopt;
    }
    p.names = std::move(std::get<script::NameAnalysis>(names));
    p.params = p.names.names.reads;
    for (const std::string& w : p.names.names.writes)
      if (std::find(p.params.begin(), p.params.end(), w) == p.params.end()) p.params.push_back(w);
    for (const std::string& n : p.params)
      if (n.find('.') != std::string::npos)
        p.aliases.emplace_back("__p" + std::to_string(p.aliases.size() + 1), n);
    return p;
  }

  static std::string identifier(const Prepared& p, const std::string& name) {
    for (const auto& [id, dotted] : p.aliases)
      if (dotted == name) return id;
    return name;
  }

  static std::string join(const Prepared& p, const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + identifier(p, n);
    return s;
  }

  // The chunk's first line holds the header and the script's first line, so Lua's line
  // numbers are the script's.
  static std::string chunk(const Prepared& p) {
    std::string body;
    std::size_t pos = 0;
    for (const script::NameUse& u : p.names.uses) {
      body.append(p.body, pos, u.begin - pos);
      body += identifier(p, u.name);
      pos = u.end;
    }
    body.append(p.body, pos, std::string::npos);
    std::string out;
    if (p.translated) out += "local " + std::string(script::kBtHelpers) + " = ... ";
    out += "return function(" + join(p, p.params) + ") " + body;
    if (!p.names.names.writes.empty()) out += ", " + join(p, p.names.names.writes);
    return out + " end";
  }

  // Line `line` (1-based; the last one past the end) of a script, as a diagnostic quotes it, as
  // unknown names are quoted ("... in 'ball_seen =='"): one line, at most 80 characters, cut
  // between UTF-8 characters.
  static std::string quotedLine(const std::string& text, int line) {
    std::size_t begin = 0;
    for (int l = 1; l < line; ++l) {
      const std::size_t nl = text.find('\n', begin);
      if (nl == std::string::npos) break;
      begin = nl + 1;
    }
    std::string s = text.substr(begin, text.find('\n', begin) - begin);
    if (s.size() > 80) {
      std::size_t cut = 77;
      while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
      s = s.substr(0, cut) + "...";
    }
    return s;
  }

  // Lua's line numbers are the text's (see chunk()); a line past the text is the wrapper's
  // closing `)`/`end`, which the author never wrote, so "near ')'" becomes "at the end".
  static void syntaxError(const std::string& text, const Prepared& p, const SourceLocation& where,
                          std::string error, int line, Diagnostics& diag) {
    error = script::unalias(std::move(error), p.aliases);
    const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    SourceLocation loc = where;
    if (!p.translated && line > lines) {
      if (std::size_t near = error.rfind(" near "); near != std::string::npos) error.erase(near);
      error += " at the end of the expression";
    } else if (!p.translated && line > 1) {
      loc.line += line - 1;
      loc.column = 0;
    }
    diag.error(loc, "syntax error: " + error + " in '" + quotedLine(text, line) + "'");
  }

  // Runs the chunk once to get the function and keeps it in the registry.
  int instantiate(const Prepared& p, const std::string& text, const SourceLocation& where,
                  Diagnostics& diag) {
    lua_State* L = sandbox_.state();
    const int base = lua_gettop(L);
    sandbox_.pushEnvironment();
    std::string error;
    int line = 0;
    if (!sandbox_.load(chunk(p), script::kExprChunk, error, &line)) {
      syntaxError(text, p, where, error, line, diag);
      return LUA_NOREF;
    }
    const int nargs = p.translated ? sandbox_.pushBtHelpers() : 0;
    sandbox_.arm();
    if (lua_pcall(L, nargs, 1, 0) != LUA_OK || !lua_isfunction(L, -1)) {
      diag.error(where, "cannot compile: " + sandbox_.errorText(-1));
      lua_settop(L, base);
      return LUA_NOREF;
    }
    return luaL_ref(L, LUA_REGISTRYINDEX);
  }

  LuaSandbox sandbox_;
  std::vector<std::unique_ptr<script::LuaExpression>> expressions_;
};

}  // namespace

std::unique_ptr<ScriptCompiler> makeLuaScriptCompiler(const ScriptLimits& limits) {
  return std::make_unique<LuaScriptCompiler>(limits);
}

}  // namespace libero
