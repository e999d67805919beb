// BehaviorTree.CPP script syntax: translation to Lua, evaluation of the translated code, and
// errors that name the column (docs/scripting.md, "BT script syntax").
#include "script/bt_translator.hpp"
#include "unit/script/script_fixture.hpp"

#include <catch2/catch.hpp>

using namespace libero;
using libero::script::looksLikeBtScript;
using libero::script::LuaCode;
using libero::script::translateBtScript;
using libero::script::TranslateError;

namespace {

LuaCode lua(const std::string& text) {
  auto r = translateBtScript(text);
  if (auto* e = std::get_if<TranslateError>(&r)) FAIL("unexpected error: " << e->message);
  return std::get<LuaCode>(r);
}

TranslateError error(const std::string& text) {
  auto r = translateBtScript(text);
  if (!std::holds_alternative<TranslateError>(r)) FAIL("expected an error for " << text);
  return std::get<TranslateError>(r);
}

}  // namespace

TEST_CASE("BT translation: operators map to Lua and helpers", "[script][bt]") {
  CHECK(lua("a && b").value == "__and(a, b)");
  CHECK(lua("a || b").value == "__or(a, b)");
  CHECK(lua("!a").value == "(not __B(a))");
  CHECK(lua("a != b").value == "(not __eq(a, b))");
  CHECK(lua("a == b").value == "__eq(a, b)");
  CHECK(lua("a < b").value == "(a < b)");
  CHECK(lua("a + b * c").value == "(a + (b * c))");
  CHECK(lua("(a + b) * c").value == "(((a + b)) * c)");
  CHECK(lua("-a - -b").value == "((-a) - (-b))");
  CHECK(lua("'say \"hi\"'").value == "\"say \\\"hi\\\"\"");
  CHECK(lua("a ^ b").value == "(a ~ b)");
  CHECK(lua("a .. b + c").value == "(__cat(a, b) + c)");    // `..` binds like `+`, left to right
  CHECK(lua("a < b < c").statements == "local __t1 = b ");  // the middle operand, once
  CHECK(lua("a < b < c").value == "((a < __t1) and (__t1 < c))");
  CHECK(lua("0x1F + 2.5e-2 + 3.5 + 1e3").value == "(((0x1F + 2.5e-2) + 3.5) + 1e3)");
  CHECK(lua("striker.shoot_range > 2").value == "(striker.shoot_range > 2)");
}

TEST_CASE("BT translation: assignments and statements", "[script][bt]") {
  LuaCode c = lua("x := 5");
  CHECK(c.statements == "x = 5 ");
  CHECK(c.value == "x");
  CHECK(lua("x = y").statements == "x = y ");
  CHECK(lua("k += 1").statements == "k = (k + 1) ");
  CHECK(lua("k -= 1").statements == "k = (k - 1) ");
  CHECK(lua("k *= 2").statements == "k = (k * 2) ");
  CHECK(lua("k /= 2").statements == "k = (k / 2) ");
  c = lua("a := 1; b := 2; a + b");
  CHECK(c.statements == "a = 1 b = 2 ");
  CHECK(c.value == "(a + b)");
  CHECK(lua("a:=1 b:=2").statements == "a = 1 b = 2 ");  // whitespace separates statements too
  CHECK(lua("a; b").statements == "local _ = a ");
}

TEST_CASE("BT translation: ternary is hoisted into if/else", "[script][bt]") {
  LuaCode c = lua("x := a > 1 ? 'big' : 'small'");
  CHECK(c.statements ==
        "local __t1 if __B((a > 1)) then __t1 = \"big\" else __t1 = \"small\" end x = __t1 ");
  LuaCode nested = lua("a ? 1 : b ? 2 : 3");
  CHECK(nested.value == "__t2");
}

TEST_CASE("BT translation: errors name the column", "[script][bt]") {
  auto check = [](const std::string& text, int column, const std::string& part) {
    TranslateError e = error(text);
    INFO(text << " -> " << e.message);
    CHECK(e.line == 1);
    CHECK(e.column == column);
    CHECK(e.message.find(part) != std::string::npos);
  };
  check("", 1, "empty");
  check("a := \"x\"", 6, "single quotes");
  check("a := .5", 6, "0.5");
  check("a := 5.", 6, "5.0");
  check("a := 3foo", 6, "not a number");
  check("a := 0x", 6, "hex");
  check("a := 1e", 6, "exponent");
  check("a := 'open", 6, "unterminated");
  check("@root > 1", 1, "root blackboard");
  check("a + b := 1", 7, "only start a statement");
  check("(a + b", 7, "expected ')'");
  check("a ? b", 6, "expected ':'");
  check("a > ", 5, "expected a value");
  check("end > 1", 1, "Lua keyword");
  check("math > 1", 1, "Lua library");
  check("x # 1", 3, "unexpected character");
  check("__B > 1", 1, "reserved");
  TranslateError multi = error("a := 1\n  b := $");
  CHECK(multi.line == 2);
  CHECK(multi.column == 8);
}

// Inputs a fuzzer found: nesting without end overflowed the parser's stack, and nested
// comparison chains doubled the translation at every level.
TEST_CASE("BT translation: deep nesting is an error, chains translate in linear size",
          "[script][bt]") {
  const std::string open(101, '('), close(101, ')');
  CHECK(error("a := " + open + "1" + close).message.find("nests deeper than 100 levels") !=
        std::string::npos);
  CHECK(error(std::string(51, '!') + "true").message.find("at most 50 prefix operators") !=
        std::string::npos);
  CHECK(lua("!!!!true").value == "(not __B((not __B((not __B((not __B(true))))))))");
  // The most the translator takes, Lua takes too: its message, not Lua's, says what is wrong.
  test::ScriptWorld w;
  CHECK(w.compile(std::string(100, '(') + "1 < 2" + std::string(100, ')'), ExpressionUse::Condition,
                  Dialect::BtScript));
  CHECK(w.compile(std::string(50, '!') + "true", ExpressionUse::Condition, Dialect::BtScript));
  // !(1<(1<( ... (1)<1)<1 ...): each chain's middle operand once, in a local.
  std::string chain = "1";
  for (int i = 0; i < 24; ++i) chain = "1<(" + chain + ")<1";
  const LuaCode code = lua("!(" + chain + ")");
  const std::size_t size = code.statements.size() + code.value.size();
  INFO(size);
  CHECK(size < 100 * chain.size());
}

TEST_CASE("Dialect::Auto picks BT script on BT-only operators", "[script][bt]") {
  CHECK(looksLikeBtScript("a && b"));
  CHECK(looksLikeBtScript("a || b"));
  CHECK(looksLikeBtScript("!a"));
  CHECK(looksLikeBtScript("a != b"));
  CHECK(looksLikeBtScript("x := 5"));
  CHECK(looksLikeBtScript("kicks += 1"));
  CHECK(looksLikeBtScript("a ? b : c"));
  CHECK_FALSE(looksLikeBtScript("ball_distance < 0.5 and has_ball"));
  CHECK_FALSE(looksLikeBtScript("kicks = kicks + 1"));
  CHECK_FALSE(looksLikeBtScript("a ~= b"));
  CHECK_FALSE(looksLikeBtScript("name == 'x'"));           // single quotes mean the same in both
  CHECK_FALSE(looksLikeBtScript("s == \"a && b\""));       // inside a Lua string
  CHECK_FALSE(looksLikeBtScript("x > 1 -- is it != 2?"));  // inside a Lua comment
  CHECK_FALSE(looksLikeBtScript("x = -1"));
}

TEST_CASE("BT scripts evaluate with BT.CPP semantics", "[script][bt]") {
  test::ScriptWorld w;
  w.set<double>("a", 2.0);
  w.set<double>("b", 0.0);
  w.set<bool>("flag", true);
  auto cond = [&](const std::string& text) {
    const Expression* e = w.compile(text, ExpressionUse::Condition, Dialect::BtScript);
    REQUIRE(e);
    return e->test(w.ctx);
  };
  CHECK(cond("a && flag"));
  CHECK_FALSE(cond("a && b"));  // 0 is false, unlike Lua
  CHECK(cond("a || b"));
  CHECK(cond("!b"));
  CHECK(cond("a != b"));
  CHECK(cond("a == 2.0000001"));  // absolute tolerance 1.1920929e-7
  CHECK(cond("1 < a < 3"));
  CHECK(cond("1 < a < 3 < 4"));
  CHECK_FALSE(cond("1 < a < 2"));
  CHECK(cond("(1 < a < 3) == (0 < b + 1 < 2)"));
  CHECK_FALSE(cond("3 < a < 5"));
  CHECK(cond("a > 1 ? flag : b"));
  CHECK(cond("0x10 == 16"));
  CHECK(cond("'10' == 10"));  // a string compared with a number is converted
  CHECK(cond("true == 1"));

  const Expression* s = w.compile("count := 0; count += 2; count *= 3; msg := 'n=' .. count",
                                  ExpressionUse::Script, Dialect::BtScript);
  REQUIRE(s);
  s->run(w.ctx);
  CHECK(*w.get<std::int64_t>("count") == 6);
  CHECK(*w.get<std::string>("msg") == "n=6");
  const Expression* t =
      w.compile("label := a > 1 ? 'far' : 'near'", ExpressionUse::Script, Dialect::Auto);
  REQUIRE(t);
  t->run(w.ctx);
  CHECK(*w.get<std::string>("label") == "far");
  const Expression* f = w.compile("ratio := a / 4; ratio", ExpressionUse::Value, Dialect::BtScript);
  REQUIRE(f);
  CHECK(f->number(w.ctx) == Approx(0.5).epsilon(0));
  CHECK(w.diag.empty());
}

TEST_CASE("BT script errors point at the attribute plus the column", "[script][bt]") {
  test::ScriptWorld w;
  CHECK(w.compile("a := 5.", ExpressionUse::Script, Dialect::BtScript) == nullptr);
  REQUIRE(w.diag.size() == 1);
  const Diagnostic& d = w.diag.items()[0];
  CHECK(d.where.file == "tree.xml");
  CHECK(d.where.line == 7);
  CHECK(d.where.column == 20 + 5);
  CHECK(d.message.find("BT script") != std::string::npos);
}
