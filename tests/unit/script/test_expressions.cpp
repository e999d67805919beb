// Lua conditions, values and scripts against real slots and parameters: name analysis, the
// truth rule, the type rules of assignments and run-time errors (docs/scripting.md).
#include "script/lua_stats.hpp"
#include "unit/script/script_fixture.hpp"

#include <catch2/catch.hpp>

using namespace libero;

namespace {

std::vector<std::string> v(std::initializer_list<const char*> l) { return {l.begin(), l.end()}; }

}  // namespace

TEST_CASE("parse reports the names read and written", "[script][names]") {
  test::ScriptWorld w;
  auto names = [&](const std::string& text, ExpressionUse use) {
    auto n = w.compiler->parse(text, use, Dialect::Auto, w.where, w.diag);
    REQUIRE(n);
    return *n;
  };
  ScriptNames n = names("ball_distance < 0.5 and has_ball", ExpressionUse::Condition);
  CHECK(n.reads == v({"ball_distance", "has_ball"}));
  CHECK(n.writes.empty());
  n = names("kicks = kicks + 1", ExpressionUse::Script);
  CHECK(n.reads == v({"kicks"}));
  CHECK(n.writes == v({"kicks"}));
  n = names("kicks += 1", ExpressionUse::Script);
  CHECK(n.reads == v({"kicks"}));
  CHECK(n.writes == v({"kicks"}));
  n = names("x := 5", ExpressionUse::Script);
  CHECK(n.reads.empty());
  CHECK(n.writes == v({"x"}));
  n = names("ball_distance < striker.shoot_range and math.abs(angle) < 0.2",
            ExpressionUse::Condition);
  CHECK(n.reads == v({"ball_distance", "striker.shoot_range", "angle"}));
  n = names(
      "local d = dist * 2\nfor i = 1, 3 do d = d + i end\nlabel = ({'a', 'b'})[1] .. name:upper()",
      ExpressionUse::Script);
  CHECK(n.reads == v({"dist", "name"}));
  CHECK(n.writes == v({"label"}));
  n = names("a, b = b, a -- swap\nt = {key = 1, [\"k2\"] = c}", ExpressionUse::Script);
  CHECK(n.reads == v({"b", "a", "c"}));
  CHECK(n.writes == v({"a", "b", "t"}));
  n = names("local function f(p) return p + q end\nr = f(1)", ExpressionUse::Script);
  CHECK(n.reads == v({"q"}));
  CHECK(n.writes == v({"r"}));
  CHECK(w.diag.empty());
}

TEST_CASE("conditions read slots and parameters", "[script][condition]") {
  test::ScriptWorld w;
  w.param("striker.shoot_range", 2.0);
  const Expression* e = w.compile("ball_distance < 0.5 and has_ball");
  REQUIRE(e);
  w.set<double>("ball_distance", 0.3);
  w.set<bool>("has_ball", true);
  CHECK(e->test(w.ctx));
  w.set<bool>("has_ball", false);
  CHECK_FALSE(e->test(w.ctx));
  w.set<double>("ball_distance", 0.7);
  w.set<bool>("has_ball", true);
  CHECK_FALSE(e->test(w.ctx));

  const Expression* p = w.compile("ball_distance < striker.shoot_range");
  REQUIRE(p);
  CHECK(p->test(w.ctx));
  w.params.set(w.table.find("striker.shoot_range"), 0.5);
  CHECK_FALSE(p->test(w.ctx));
  CHECK(e->source() == "ball_distance < 0.5 and has_ball");
  CHECK(e->where().line == 7);
}

TEST_CASE("a number result is true when non-zero; nil and strings are errors",
          "[script][condition]") {
  test::ScriptWorld w;
  w.set<std::int64_t>("n", 0);
  w.set<std::string>("s", "yes");
  const Expression* n = w.compile("n");
  const Expression* s = w.compile("s");
  const Expression* nil = w.compile("nil");
  REQUIRE((n && s && nil));
  CHECK_FALSE(n->test(w.ctx));  // Lua would say 0 is true
  w.set<std::int64_t>("n", 3);
  CHECK(n->test(w.ctx));
  CHECK_THROWS_WITH(s->test(w.ctx), Catch::Contains("not a string"));
  CHECK_THROWS_WITH(nil->test(w.ctx), Catch::Contains("gave nil"));
}

TEST_CASE("reading a never-written entry names it", "[script][errors]") {
  test::ScriptWorld w;
  const Expression* e = w.compile("ball_distance < 0.5");
  REQUIRE(e);
  try {
    e->test(w.ctx);
    FAIL("expected a ScriptError");
  } catch (const ScriptError& err) {
    const std::string msg = err.what();
    CHECK(msg.find("tree.xml:7:20") == 0);
    CHECK(msg.find("'ball_distance' was never written") == std::string::npos);
    CHECK(msg.find("never written: 'ball_distance'") != std::string::npos);
    CHECK(err.where().line == 7);
  }
  w.set<double>("ball_distance", 0.1);
  CHECK(e->test(w.ctx));  // the state is fine afterwards
}

TEST_CASE("values are numbers", "[script][value]") {
  test::ScriptWorld w;
  w.set<double>("d", 1.5);
  w.param("striker.gain", 2.0);
  const Expression* e = w.compile("d * striker.gain + 1", ExpressionUse::Value);
  REQUIRE(e);
  CHECK(e->number(w.ctx) == 4.0);
  const Expression* b = w.compile("d > 1", ExpressionUse::Value);
  REQUIRE(b);
  CHECK(b->number(w.ctx) == 1.0);
  const Expression* s = w.compile("'x'", ExpressionUse::Value);
  REQUIRE(s);
  CHECK_THROWS_AS(s->number(w.ctx), ScriptError);
}

TEST_CASE("scripts store into slots with the slot's type", "[script][assign]") {
  test::ScriptWorld w;
  w.slot("i", ValueType::Int);
  w.slot("d", ValueType::Double);
  w.slot("b", ValueType::Bool);
  w.slot("s", ValueType::String);
  w.slot("p", ValueType::Pose2);
  const Expression* ok = w.compile(
      "i = 4; d = 3; b = true; s = 'hi'; p = {x = 1, y = 2, theta = 0.5}", ExpressionUse::Script);
  REQUIRE(ok);
  ok->run(w.ctx);
  CHECK(*w.get<std::int64_t>("i") == 4);
  CHECK(*w.get<double>("d") == 3.0);
  CHECK(*w.get<bool>("b") == true);
  CHECK(*w.get<std::string>("s") == "hi");
  CHECK(w.get<Pose2>("p")->theta == 0.5);

  const Expression* whole = w.compile("i = 8.0", ExpressionUse::Script);
  REQUIRE(whole);
  whole->run(w.ctx);
  CHECK(*w.get<std::int64_t>("i") == 8);
  auto fails = [&](const std::string& text, const std::string& part) {
    const Expression* e = w.compile(text, ExpressionUse::Script);
    REQUIRE(e);
    CHECK_THROWS_WITH(e->run(w.ctx), Catch::Contains(part));
  };
  fails("i = i + 0.5", "not a whole number");
  fails("b = 1", "type bool");
  fails("d = 'x'", "type double");
  fails("s = 5", "type string");
  fails("i = {}", "type int");
  CHECK(*w.get<std::int64_t>("i") == 8);  // nothing was stored by the failed scripts
}

TEST_CASE("an Any slot takes the Lua type of its first write, then keeps it", "[script][assign]") {
  test::ScriptWorld w;
  const Expression* e = w.compile("n = 1; f = 0.5; b = false; s = 'x'", ExpressionUse::Script);
  REQUIRE(e);
  e->run(w.ctx);
  CHECK(*w.get<std::int64_t>("n") == 1);
  CHECK(*w.get<double>("f") == 0.5);
  CHECK(*w.get<bool>("b") == false);
  CHECK(*w.get<std::string>("s") == "x");
  const Expression* bad = w.compile("n = n + 0.5", ExpressionUse::Script);
  REQUIRE(bad);
  CHECK_THROWS_WITH(bad->run(w.ctx), Catch::Contains("'n'"));
  const Expression* inc = w.compile("kicks = (kicks or 0) + 1", ExpressionUse::Script);
  REQUIRE(inc);
  inc->run(w.ctx);
  inc->run(w.ctx);
  CHECK(*w.get<std::int64_t>("kicks") == 2);
}

TEST_CASE("a script writes only what it assigned", "[script][assign]") {
  test::ScriptWorld w;
  w.set<double>("x", 1.0);
  const Expression* e = w.compile("if go then x = x + 1 end", ExpressionUse::Script);
  REQUIRE(e);
  w.set<bool>("go", false);
  const auto before = w.bb->writeCount(w.schema.find("x"));
  e->run(w.ctx);
  CHECK(w.bb->writeCount(w.schema.find("x")) == before);
  w.set<bool>("go", true);
  e->run(w.ctx);
  CHECK(*w.get<double>("x") == 2.0);
  CHECK(w.bb->writeCount(w.schema.find("x")) == before + 1);
}

TEST_CASE("parameters cannot be assigned", "[script][assign]") {
  test::ScriptWorld w;
  w.param("striker.speed", 1.0);
  CHECK(w.compile("striker.speed = 2", ExpressionUse::Script) == nullptr);
  REQUIRE(w.diag.size() == 1);
  CHECK(w.diag.items()[0].message.find("parameter") != std::string::npos);
}

TEST_CASE("syntax errors are diagnostics at the attribute with Lua's message", "[script][errors]") {
  test::ScriptWorld w;
  CHECK_FALSE(w.compiler->parse("ball_distance < ", ExpressionUse::Condition, Dialect::Lua, w.where,
                                w.diag));
  REQUIRE(w.diag.size() == 1);
  const Diagnostic& d = w.diag.items()[0];
  CHECK(d.where.str() == "tree.xml:7:20");
  CHECK(d.message.find("syntax error") == 0);
  CHECK(d.message.find("[string") == std::string::npos);
  CHECK(d.message.find("expr:") == std::string::npos);
  CHECK_FALSE(w.compiler->parse("  ", ExpressionUse::Condition, Dialect::Lua, w.where, w.diag));
  CHECK(w.diag.items().back().message == "empty expression");
  CHECK_FALSE(w.compiler->parse("x = = 1", ExpressionUse::Script, Dialect::Lua, w.where, w.diag));
  CHECK_FALSE(
      w.compiler->parse("__x > 1", ExpressionUse::Condition, Dialect::Lua, w.where, w.diag));
  CHECK(w.diag.items().back().message.find("reserved") != std::string::npos);
}

TEST_CASE("run-time errors give a ScriptError with the source location", "[script][errors]") {
  test::ScriptWorld w;
  const Expression* e = w.compile("error('boom')", ExpressionUse::Script);
  REQUIRE(e);
  CHECK_THROWS_WITH(e->run(w.ctx),
                    Catch::StartsWith("tree.xml:7:20: script `error('boom')`: boom"));
  const Expression* multi = w.compile("local a = 1\nlocal b = nil + a", ExpressionUse::Script);
  REQUIRE(multi);
  try {
    multi->run(w.ctx);
    FAIL("expected a ScriptError");
  } catch (const ScriptError& err) {
    CHECK(err.where().line == 8);  // the second line of the script
  }
  const Expression* dotted = w.compile("striker.range + 1 > 0");
  REQUIRE(dotted);
  CHECK_THROWS_WITH(dotted->test(w.ctx),
                    Catch::Contains("'striker.range'") && !Catch::Contains("__p"));
}

TEST_CASE("syntax errors name the line of a multi-line script and the end of the text",
          "[script][errors]") {
  test::ScriptWorld w;
  CHECK_FALSE(
      w.compiler->parse("x = 1\ny = = 2", ExpressionUse::Script, Dialect::Lua, w.where, w.diag));
  REQUIRE(w.diag.size() == 1);
  CHECK(w.diag.items()[0].where.line == 8);
  CHECK_THAT(w.diag.items()[0].message, Catch::EndsWith(" in 'y = = 2'"));  // its line only
  CHECK_FALSE(w.compiler->parse("ball_distance < ", ExpressionUse::Condition, Dialect::Lua, w.where,
                                w.diag));
  REQUIRE(w.diag.size() == 2);
  CHECK(w.diag.items()[1].message ==
        "syntax error: unexpected symbol at the end of the expression in 'ball_distance < '");
  CHECK(w.diag.items()[1].where.line == 7);
}

TEST_CASE("numeric and boolean evaluations allocate nothing in Lua", "[script][perf]") {
  test::ScriptWorld w;
  w.set<double>("ball_distance", 0.3);
  w.set<bool>("has_ball", true);
  w.set<std::int64_t>("kicks", 0);
  const Expression* c = w.compile("ball_distance < 0.5 and has_ball");
  const Expression* s = w.compile("kicks = kicks + 1", ExpressionUse::Script);
  REQUIRE((c && s));
  c->test(w.ctx);  // warm up (the first call may grow Lua's call info list)
  s->run(w.ctx);
  const std::uint64_t before = script::luaAllocationCount();
  int trues = 0;
  for (int i = 0; i < 1000; ++i) {
    trues += c->test(w.ctx);
    s->run(w.ctx);
  }
  CHECK(script::luaAllocationCount() == before);
  CHECK(trues == 1000);
  CHECK(*w.get<std::int64_t>("kicks") == 1001);
}
