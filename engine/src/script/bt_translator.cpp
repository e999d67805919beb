#include "script/bt_translator.hpp"

#include "script/lua_names.hpp"

#include <cctype>
#include <vector>

namespace libero::script {

namespace {

enum class Tok { Number, String, Name, Op, End };

struct Token {
  Tok kind = Tok::End;
  std::string text;  // the operator, the name, the number as written, or the string's contents
  std::size_t offset = 0;
};

// Thrown inside the translator only; translateBtScript turns it into a TranslateError.
struct Failure {
  std::size_t offset;
  std::string message;
};

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Longest first, so that `:=` is not read as `:` then `=`.
constexpr const char* kOperators[] = {
    ":=", "+=", "-=", "*=", "/=", "||", "&&", "==", "!=", "<=", ">=", "..", "=", "?", ":",
    "<",  ">",  "|",  "^",  "&",  "+",  "-",  "*",  "/",  "!",  "~",  "(",  ")", ";"};

class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
      if (i_ >= s_.size()) break;
      out.push_back(next());
    }
    out.push_back({Tok::End, "", s_.size()});
    return out;
  }

 private:
  Token next() {
    const std::size_t start = i_;
    const char c = s_[i_];
    if (isDigit(c)) return number(start);
    if (c == '.' && i_ + 1 < s_.size() && isDigit(s_[i_ + 1]))
      throw Failure{start, "a number cannot start with '.' (write 0.5, not .5)"};
    if (isNameStart(c)) return name(start);
    if (c == '\'') return string(start);
    if (c == '"') throw Failure{start, "strings use single quotes in BT scripts ('text')"};
    if (c == '@')
      throw Failure{start, "'@' (root blackboard) is not supported; remap the entry instead"};
    for (const char* op : kOperators) {
      std::string_view o(op);
      if (s_.substr(i_, o.size()) == o) {
        i_ += o.size();
        return {Tok::Op, std::string(o), start};
      }
    }
    throw Failure{start, std::string("unexpected character '") + c + "'"};
  }

  Token number(std::size_t start) {
    if (s_[i_] == '0' && i_ + 1 < s_.size() && (s_[i_ + 1] == 'x' || s_[i_ + 1] == 'X')) {
      i_ += 2;
      const std::size_t digits = i_;
      while (i_ < s_.size() && std::isxdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      if (i_ == digits) throw Failure{start, "a hex number needs digits after 0x"};
    } else {
      while (i_ < s_.size() && isDigit(s_[i_])) ++i_;
      if (i_ < s_.size() && s_[i_] == '.' && !(i_ + 1 < s_.size() && s_[i_ + 1] == '.')) {
        ++i_;
        if (i_ >= s_.size() || !isDigit(s_[i_]))
          throw Failure{start, "a real number needs digits after '.' (write 5.0, not 5.)"};
        while (i_ < s_.size() && isDigit(s_[i_])) ++i_;
      }
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        std::size_t j = i_ + 1;
        if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
        if (j >= s_.size() || !isDigit(s_[j])) throw Failure{start, "an exponent needs digits"};
        i_ = j;
        while (i_ < s_.size() && isDigit(s_[i_])) ++i_;
      }
    }
    if (i_ < s_.size() && (isNameChar(s_[i_]) || s_[i_] == '.'))
      throw Failure{start,
                    "'" + std::string(s_.substr(start, i_ - start + 1)) + "' is not a number"};
    return {Tok::Number, std::string(s_.substr(start, i_ - start)), start};
  }

  // Dotted names (`striker.shoot_range`) are one name: BT has no field access, and Libero's
  // parameters are dotted.
  Token name(std::size_t start) {
    while (i_ < s_.size()) {
      if (isNameChar(s_[i_]))
        ++i_;
      else if (s_[i_] == '.' && i_ + 1 < s_.size() && isNameStart(s_[i_ + 1]))
        ++i_;
      else
        break;
    }
    std::string n(s_.substr(start, i_ - start));
    if (n != "true" && n != "false") {
      if (isLuaKeyword(n))
        throw Failure{start, "'" + n + "' is a Lua keyword and cannot name an entry"};
      if (n.rfind("__", 0) == 0) throw Failure{start, "names starting with '__' are reserved"};
      std::string first = n.substr(0, n.find('.'));
      if (isSandboxGlobal(first) || isForbiddenGlobal(first))
        throw Failure{start,
                      "'" + first + "' names a Lua library function and cannot name an entry"};
    }
    return {Tok::Name, std::move(n), start};
  }

  Token string(std::size_t start) {
    const std::size_t end = s_.find('\'', start + 1);
    if (end == std::string_view::npos) throw Failure{start, "unterminated string"};
    i_ = end + 1;
    return {Tok::String, std::string(s_.substr(start + 1, end - start - 1)), start};
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

std::string luaString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"')
      out += '\\', out += c;
    else if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else
      out += c;
  }
  return out + "\"";
}

// Precedence climbing over the levels of bt-semantics §10.1. Every sub-expression comes out
// parenthesised, so Lua's own precedence never matters. A ternary is hoisted into an if/else
// that assigns a temporary (prelude statements), because the closure form would allocate on
// every evaluation and `c and x or y` is wrong when x is false.
class Parser {
 public:
  explicit Parser(std::vector<Token> toks) : t_(std::move(toks)) {}

  LuaCode script() {
    LuaCode out;
    if (peek().kind == Tok::End) throw Failure{0, "empty script"};
    while (peek().kind != Tok::End) {
      std::string pre;
      std::string value = statement(pre);
      out.statements += pre;
      while (isOp(";")) ++p_;
      if (peek().kind == Tok::End) {
        out.value = value;
        out.endsWithAssignment = isAssignment_;
      } else if (!isAssignment_) {
        out.statements += "local _ = " + value + " ";
      }
    }
    return out;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const { return t_[std::min(p_ + ahead, t_.size() - 1)]; }
  bool isOp(const char* op, std::size_t ahead = 0) const {
    return peek(ahead).kind == Tok::Op && peek(ahead).text == op;
  }
  static bool isAssignOp(const Token& t) {
    return t.kind == Tok::Op && (t.text == ":=" || t.text == "=" || t.text == "+=" ||
                                 t.text == "-=" || t.text == "*=" || t.text == "/=");
  }
  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    if (t.kind == Tok::End) throw Failure{t.offset, what + ", found the end of the script"};
    throw Failure{t.offset, what + ", found '" + t.text + "'"};
  }

  std::string statement(std::string& pre) {
    isAssignment_ = false;
    if (peek().kind == Tok::Name && isAssignOp(peek(1))) {
      const std::string target = peek().text;
      const std::string op = peek(1).text;
      p_ += 2;
      const std::string rhs = ternary(pre);
      if (op == ":=" || op == "=")
        pre += target + " = " + rhs + " ";
      else
        pre += target + " = (" + target + " " + op.substr(0, 1) + " " + rhs + ") ";
      isAssignment_ = true;
      return target;
    }
    return ternary(pre);
  }

  // Each nesting (a parenthesis, a ternary's branch) is a recursion of this parser, and a level
  // of Lua's, which stops at about 200 (C stack overflow): limits below Lua's keep a pathological
  // script from overflowing the stack (a fuzzer found one of 1,800 parentheses) and give the
  // author this parser's message. The script itself is the first level.
  static constexpr int kMaxNesting = 100, kMaxPrefixOperators = 50;
  struct Nested {
    explicit Nested(Parser& p) : parser(p) {
      if (++parser.nesting_ > kMaxNesting + 1)
        throw Failure{parser.peek().offset,
                      "the script nests deeper than " + std::to_string(kMaxNesting) + " levels"};
    }
    ~Nested() { --parser.nesting_; }
    Parser& parser;
  };

  std::string ternary(std::string& pre) {
    const Nested nested(*this);
    std::string cond = binary(pre, 0);
    if (!isOp("?")) return cond;
    ++p_;
    std::string thenPre, elsePre;
    std::string thenValue = ternary(thenPre);
    if (!isOp(":")) fail(peek(), "expected ':' of the ternary");
    ++p_;
    std::string elseValue = ternary(elsePre);
    const std::string tmp = "__t" + std::to_string(++temps_);
    pre += "local " + tmp + " if __B(" + cond + ") then " + thenPre + tmp + " = " + thenValue +
           " else " + elsePre + tmp + " = " + elseValue + " end ";
    return tmp;
  }

  // Binary levels from loosest to tightest (§10.1 levels 3..9).
  static int levelOf(const Token& t) {
    if (t.kind != Tok::Op) return -1;
    const std::string& o = t.text;
    if (o == "||") return 0;
    if (o == "&&") return 1;
    if (o == "==" || o == "!=" || o == "<" || o == ">" || o == "<=" || o == ">=") return 2;
    if (o == "|" || o == "^") return 3;
    if (o == "&") return 4;
    if (o == "+" || o == "-" || o == "..") return 5;
    if (o == "*" || o == "/") return 6;
    return -1;
  }

  std::string binary(std::string& pre, int level) {
    if (level > 6) return unary(pre);
    std::string left = binary(pre, level + 1);
    if (level == 2) return comparisons(pre, std::move(left));
    while (levelOf(peek()) == level) {
      const std::string op = peek().text;
      ++p_;
      std::string right = binary(pre, level + 1);
      left = combine(op, left, right);
    }
    return left;
  }

  // `a < b < c` means a<b and b<c (§10.1 level 5). A middle operand is evaluated once, into a
  // local: repeating its text doubled the translation at every level of nested chains (a
  // 145-character condition grew past a gigabyte, found by a fuzzer). BT expressions have no
  // side effects (assignments only start statements), so evaluating it first changes nothing.
  std::string comparisons(std::string& pre, std::string left) {
    std::string chain;
    while (levelOf(peek()) == 2) {
      const std::string op = peek().text;
      ++p_;
      std::string right = binary(pre, 3);
      if (levelOf(peek()) == 2) {  // `right` is the next comparison's left operand too
        const std::string tmp = "__t" + std::to_string(++temps_);
        pre += "local " + tmp + " = " + right + " ";
        right = tmp;
      }
      std::string pair = combine(op, left, right);
      chain = chain.empty() ? pair : "(" + chain + " and " + pair + ")";
      left = std::move(right);
    }
    return chain.empty() ? left : chain;
  }

  static std::string combine(const std::string& op, const std::string& a, const std::string& b) {
    if (op == "||") return "__or(" + a + ", " + b + ")";  // both sides always evaluated, as BT
    if (op == "&&") return "__and(" + a + ", " + b + ")";
    if (op == "==") return "__eq(" + a + ", " + b + ")";
    if (op == "!=") return "(not __eq(" + a + ", " + b + "))";
    if (op == "..") return "__cat(" + a + ", " + b + ")";
    if (op == "^") return "(" + a + " ~ " + b + ")";  // BT's xor is Lua's binary ~
    return "(" + a + " " + op + " " + b + ")";
  }

  // Prefix operators in a loop, not a recursion each: `!!!...` is as deep as it is long.
  std::string unary(std::string& pre) {
    std::string open, close;
    for (int n = 0; isOp("-") || isOp("!") || isOp("~"); ++n) {
      if (n == kMaxPrefixOperators)
        fail(peek(),
             "at most " + std::to_string(kMaxPrefixOperators) + " prefix operators in a row");
      const std::string& op = peek().text;
      open += op == "-" ? "(-" : op == "!" ? "(not __B(" : "(~";
      close.insert(0, op == "!" ? "))" : ")");
      ++p_;
    }
    return open + primary(pre) + close;
  }

  std::string primary(std::string& pre) {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::Number: ++p_; return t.text;
      case Tok::String: ++p_; return luaString(t.text);
      case Tok::Name:
        if (isAssignOp(peek(1)))
          throw Failure{peek(1).offset, "an assignment can only start a statement"};
        ++p_;
        return t.text;
      case Tok::Op:
        if (t.text == "(") {
          ++p_;
          std::string inner = ternary(pre);
          if (!isOp(")")) fail(peek(), "expected ')'");
          ++p_;
          return "(" + inner + ")";
        }
        break;
      case Tok::End: break;
    }
    fail(t, "expected a value");
  }

  std::vector<Token> t_;
  std::size_t p_ = 0;
  int temps_ = 0;
  int nesting_ = 0;
  bool isAssignment_ = false;
};

}  // namespace

std::variant<LuaCode, TranslateError> translateBtScript(std::string_view text) {
  try {
    return Parser(Lexer(text).run()).script();
  } catch (const Failure& f) {
    TranslateError e;
    for (std::size_t i = 0; i < f.offset && i < text.size(); ++i) {
      if (text[i] == '\n')
        ++e.line, e.column = 1;
      else
        ++e.column;
    }
    e.message = f.message;
    return e;
  }
}

bool looksLikeBtScript(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const char n = i + 1 < s.size() ? s[i + 1] : '\0';
    if (c == '"') {  // skip a Lua string; single-quoted strings mean the same in both dialects
      for (++i; i < s.size() && s[i] != '"'; ++i)
        if (s[i] == '\\') ++i;
      continue;
    }
    if (c == '\'') {
      for (++i; i < s.size() && s[i] != '\''; ++i)
        if (s[i] == '\\') ++i;
      continue;
    }
    if (c == '-' && n == '-') {  // a Lua comment runs to the end of the line
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    if ((c == '&' && n == '&') || (c == '|' && n == '|') || c == '!' || c == '?') return true;
    if (n == '=' && (c == ':' || c == '+' || c == '-' || c == '*' || c == '/')) return true;
  }
  return false;
}

}  // namespace libero::script
