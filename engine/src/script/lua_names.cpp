#include "script/lua_names.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <optional>
#include <set>

namespace libero::script {

namespace {

constexpr std::array<std::string_view, 22> kKeywords = {
    "and",      "break",  "do",   "else", "elseif", "end",  "false", "for",
    "function", "goto",   "if",   "in",   "local",  "nil",  "not",   "or",
    "repeat",   "return", "then", "true", "until",  "while"};

constexpr std::array<std::string_view, 21> kSandboxGlobals = {
    "assert",       "error",        "ipairs", "next",   "pairs",    "pcall",  "select",
    "tonumber",     "tostring",     "type",   "xpcall", "rawequal", "rawget", "rawlen",
    "getmetatable", "setmetatable", "print",  "math",   "string",   "table",  "utf8"};

constexpr std::array<std::string_view, 17> kForbidden = {
    "io",   "os",         "package", "debug",    "coroutine",      "require",
    "load", "loadstring", "dofile",  "loadfile", "collectgarbage", "rawset",
    "_G",   "_ENV",       "module",  "setfenv",  "getfenv"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& a, std::string_view s) {
  return std::find(a.begin(), a.end(), s) != a.end();
}

enum class Tok { Name, Op, Other, End };

struct Token {
  Tok kind;
  std::string_view text;
  std::size_t offset;
};

bool nameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool nameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Length of a long bracket opener `[[` / `[==[` at i, or 0.
std::size_t longOpen(std::string_view s, std::size_t i, std::size_t& level) {
  if (i >= s.size() || s[i] != '[') return 0;
  std::size_t j = i + 1;
  while (j < s.size() && s[j] == '=') ++j;
  if (j >= s.size() || s[j] != '[') return 0;
  level = j - i - 1;
  return j - i + 1;
}

std::size_t skipLong(std::string_view s, std::size_t i, std::size_t level) {
  const std::string close = "]" + std::string(level, '=') + "]";
  const std::size_t e = s.find(close, i);
  return e == std::string_view::npos ? s.size() : e + close.size();
}

// Names, operators and "other" tokens (numbers, strings); comments are skipped. Unterminated
// strings simply end the scan: Lua's parser reports them.
std::vector<Token> lex(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    std::size_t level = 0;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '-' && i + 1 < s.size() && s[i + 1] == '-') {
      std::size_t n = longOpen(s, i + 2, level);
      if (n)
        i = skipLong(s, i + 2 + n, level);
      else
        while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    const std::size_t start = i;
    if (std::size_t n = longOpen(s, i, level)) {
      i = skipLong(s, i + n, level);
      out.push_back({Tok::Other, s.substr(start, i - start), start});
    } else if (c == '"' || c == '\'') {
      for (++i; i < s.size() && s[i] != c && s[i] != '\n'; ++i)
        if (s[i] == '\\') ++i;
      i = std::min(i + 1, s.size());
      out.push_back({Tok::Other, s.substr(start, i - start), start});
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < s.size() &&
                std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      while (i < s.size() && (nameChar(s[i]) || s[i] == '.' ||
                              ((s[i] == '+' || s[i] == '-') && std::strchr("eEpP", s[i - 1]))))
        ++i;
      out.push_back({Tok::Other, s.substr(start, i - start), start});
    } else if (nameStart(c)) {
      while (i < s.size() && nameChar(s[i])) ++i;
      out.push_back({Tok::Name, s.substr(start, i - start), start});
    } else {
      static constexpr std::string_view ops[] = {
          "...", "..", "==", "~=", "<=", ">=", "//", "::", "<<", ">>"};
      std::size_t len = 1;
      for (std::string_view o : ops)
        if (s.substr(i, o.size()) == o) {
          len = o.size();
          break;
        }
      i += len;
      out.push_back({Tok::Op, s.substr(start, len), start});
    }
  }
  out.push_back({Tok::End, {}, s.size()});
  return out;
}

class Analyzer {
 public:
  Analyzer(std::string_view code, bool translated)
      : code_(code), t_(lex(code)), translated_(translated) {
    // The helpers translated code calls are locals of the chunk's header.
    if (translated) locals_ = {"__B", "__eq", "__and", "__or", "__cat"};
  }

  std::variant<NameAnalysis, NameError> run() {
    for (i_ = 0; t_[i_].kind != Tok::End; ++i_) {
      if (auto err = step()) return *err;
    }
    return out_;
  }

 private:
  bool is(std::size_t k, std::string_view text) const {
    return t_[k].kind != Tok::End && t_[k].text == text;
  }
  bool isName(std::size_t k) const { return t_[k].kind == Tok::Name && !isLuaKeyword(t_[k].text); }
  bool atBlockLevel() const { return stack_.empty() || stack_.back() == 'b'; }

  // Declares the names of `local a, b <const>`, `for k, v in`, and function parameters.
  void declareList(std::size_t& k) {
    while (isName(k) || is(k, ",") || is(k, "...") || is(k, "<") || is(k, ">")) {
      if (isName(k) && !(k > 0 && is(k - 1, "<"))) locals_.insert(std::string(t_[k].text));
      ++k;
    }
  }

  std::optional<NameError> step() {
    const Token& t = t_[i_];
    if (t.kind == Tok::Op) {
      if (t.text == "(" || t.text == "[" || t.text == "{")
        stack_.push_back(t.text[0]);
      else if ((t.text == ")" || t.text == "]" || t.text == "}") && !stack_.empty())
        stack_.pop_back();
      return std::nullopt;
    }
    if (t.kind != Tok::Name) return std::nullopt;
    if (isLuaKeyword(t.text)) {
      keyword(t.text);
      return std::nullopt;
    }
    if (i_ > 0 && (is(i_ - 1, ".") || is(i_ - 1, ":") || is(i_ - 1, "::") || is(i_ - 1, "goto")))
      return std::nullopt;  // a field, a method, or a label
    if (!stack_.empty() && stack_.back() == '{' && is(i_ + 1, "="))
      return std::nullopt;  // {key = v}
    const std::string first(t.text);
    if (locals_.count(first)) return std::nullopt;
    if (isForbiddenGlobal(first))
      return NameError{t.offset, "'" + first + "' is not available in Libero's Lua sandbox"};
    if (isSandboxGlobal(first)) return std::nullopt;
    if (!translated_ && first.rfind("__", 0) == 0)
      return NameError{t.offset, "names starting with '__' are reserved"};
    return use();
  }

  void keyword(std::string_view kw) {
    if (kw == "function" || kw == "do" || kw == "if" || kw == "repeat")
      stack_.push_back('b');
    else if ((kw == "end" || kw == "until") && !stack_.empty())
      stack_.pop_back();
    if (kw == "local") {
      std::size_t k = i_ + 1;
      if (is(k, "function")) {
        if (isName(k + 1)) locals_.insert(std::string(t_[k + 1].text));
        return;
      }
      declareList(k);
      i_ = k - 1;
    } else if (kw == "for") {
      std::size_t k = i_ + 1;
      declareList(k);
      i_ = k - 1;
    } else if (kw == "function") {
      std::size_t k = i_ + 1;
      while (!is(k, "(") && t_[k].kind != Tok::End) ++k;
      ++k;
      std::size_t params = k;
      declareList(params);
      // A named function statement (`function f()`) assigns f; leave the name to the scan.
    }
  }

  // A free name at i_: extend a dotted chain, decide read or write, record it.
  std::optional<NameError> use() {
    std::size_t k = i_;
    while (is(k + 1, ".") && isName(k + 2)) k += 2;
    NameUse u;
    u.begin = t_[i_].offset;
    u.end = t_[k].offset + t_[k].text.size();
    u.name = std::string(code_.substr(u.begin, u.end - u.begin));
    const bool write = atBlockLevel() && isAssignmentTarget(k + 1);
    addUnique(write ? out_.names.writes : out_.names.reads, u.name);
    out_.uses.push_back(std::move(u));
    i_ = k;
    return std::nullopt;
  }

  // After a target: `=` (not `==`), or `, name, name =` of a multiple assignment. Also true for
  // `function name(` statements, which assign name.
  bool isAssignmentTarget(std::size_t k) const {
    if (i_ > 0 && is(i_ - 1, "function")) return true;
    while (is(k, ",")) {
      ++k;
      if (!isName(k)) return false;
      ++k;
      while (is(k, ".") && isName(k + 1)) k += 2;
    }
    return is(k, "=");
  }

  static void addUnique(std::vector<std::string>& v, const std::string& n) {
    if (std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
  }

  std::string_view code_;
  std::vector<Token> t_;
  bool translated_;
  std::size_t i_ = 0;
  std::vector<char> stack_;  // '(' '[' '{' or 'b' for a block (function/do/if/repeat)
  std::set<std::string> locals_;
  NameAnalysis out_;
};

}  // namespace

bool isLuaKeyword(std::string_view n) { return contains(kKeywords, n); }
bool isSandboxGlobal(std::string_view n) { return contains(kSandboxGlobals, n); }
bool isForbiddenGlobal(std::string_view n) { return contains(kForbidden, n); }

std::variant<NameAnalysis, NameError> analyzeNames(std::string_view code, bool translated) {
  return Analyzer(code, translated).run();
}

}  // namespace libero::script
