// Escapes from the sandbox, each with its expected error, and the state still working after
// each failure (docs/scripting.md, "Sandbox").
#include "unit/script/script_fixture.hpp"

#include <catch2/catch.hpp>

using namespace libero;

namespace {

// A load error (the name is not available) with the given message part.
void rejectedAtLoad(test::ScriptWorld& w, const std::string& text, const std::string& part) {
  INFO(text);
  Diagnostics diag;
  CHECK_FALSE(w.compiler->parse(text, ExpressionUse::Script, Dialect::Lua, w.where, diag));
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.items()[0].message, Catch::Contains(part));
}

// A run-time ScriptError with the given message part; then an ordinary expression still works.
void failsAtRun(test::ScriptWorld& w, const std::string& text, const std::string& part) {
  INFO(text);
  const Expression* e = w.compile(text, ExpressionUse::Script, Dialect::Lua);
  REQUIRE(e);
  CHECK_THROWS_WITH(e->run(w.ctx), Catch::Contains(part));
  const Expression* next = w.compile("probe = (probe or 0) + 1", ExpressionUse::Script);
  REQUIRE(next);
  next->run(w.ctx);
  CHECK(w.get<std::int64_t>("probe"));
}

}  // namespace

TEST_CASE("removed libraries and loaders are load errors", "[script][sandbox]") {
  test::ScriptWorld w;
  rejectedAtLoad(w, "io.open('/etc/passwd')", "'io' is not available");
  rejectedAtLoad(w, "os.execute('ls')", "'os' is not available");
  rejectedAtLoad(w, "require('socket')", "'require' is not available");
  rejectedAtLoad(w, "load('return 1')()", "'load' is not available");
  rejectedAtLoad(w, "loadstring('return 1')", "'loadstring' is not available");
  rejectedAtLoad(w, "dofile('/tmp/x.lua')", "'dofile' is not available");
  rejectedAtLoad(w, "loadfile('/tmp/x.lua')", "'loadfile' is not available");
  rejectedAtLoad(w, "debug.getregistry()", "'debug' is not available");
  rejectedAtLoad(w, "coroutine.wrap(function() while true do end end)()",
                 "'coroutine' is not available");
  rejectedAtLoad(w, "collectgarbage('stop')", "'collectgarbage' is not available");
  rejectedAtLoad(w, "_G.x = 1", "'_G' is not available");
  rejectedAtLoad(w, "_ENV.x = 1", "'_ENV' is not available");
  rejectedAtLoad(w, "local e = _ENV", "'_ENV' is not available");
  rejectedAtLoad(w, "rawset(string, 'x', 1)", "'rawset' is not available");
}

TEST_CASE("an endless loop hits the instruction budget", "[script][sandbox]") {
  test::ScriptWorld w;
  failsAtRun(w, "while true do end", "instruction budget of 100000 exceeded");
  // pcall cannot swallow the budget: every later instruction fails too.
  failsAtRun(w, "while true do pcall(function() while true do end end) end", "instruction budget");
  const Expression* cond =
      w.compile("(function() while true do end end)()", ExpressionUse::Condition);
  REQUIRE(cond);
  CHECK_THROWS_WITH(cond->test(w.ctx), Catch::Contains("instruction budget"));
}

TEST_CASE("a memory bomb hits the memory limit", "[script][sandbox]") {
  test::ScriptWorld w(ScriptLimits{2u << 20, 1000000});
  failsAtRun(w, "s = string.rep('x', 1 << 30)", "not enough memory");
  failsAtRun(w, "local t = {} for i = 1, 1e7 do t[i] = i end", "not enough memory");
  failsAtRun(w, "local s = 'x' while true do s = s .. s end", "not enough memory");
}

TEST_CASE("deep recursion fails cleanly", "[script][sandbox]") {
  test::ScriptWorld w;
  const Expression* e =
      w.compile("local function f(n) return 1 + f(n + 1) end\nr = f(1)", ExpressionUse::Script);
  REQUIRE(e);
  CHECK_THROWS_AS(e->run(w.ctx), ScriptError);
  failsAtRun(w, "local function f(n) return 1 + f(n + 1) end\nr = f(1)", "");
}

TEST_CASE("library tables and the string metatable are read-only", "[script][sandbox]") {
  test::ScriptWorld w;
  failsAtRun(w, "getmetatable('').__index.upper = nil", "attempt to index a boolean value");
  failsAtRun(w, "math.abs = nil", "read-only");
  failsAtRun(w, "string.len = print", "read-only");
  failsAtRun(w, "setmetatable(math, nil)", "protected metatable");
  failsAtRun(w, "local x = string.dump(print)", "attempt to call a nil value");
  failsAtRun(w, "setmetatable({}, {__gc = function() while true do end end})", "__gc");
  // Still intact for the next expression:
  const Expression* e = w.compile("math.abs(-2) == 2 and ('ab'):upper() == 'AB'");
  REQUIRE(e);
  CHECK(e->test(w.ctx));
}

TEST_CASE("globals cannot leak between expressions", "[script][sandbox]") {
  test::ScriptWorld w;
  // A free name is a blackboard entry, never a global: it is declared and stored there.
  const Expression* a = w.compile("leak = 42", ExpressionUse::Script);
  REQUIRE(a);
  a->run(w.ctx);
  CHECK(*w.get<std::int64_t>("leak") == 42);
  // Assigning a name of the sandbox itself is refused at run time and changes nothing.
  failsAtRun(w, "print = 1", "cannot assign global print");
  failsAtRun(w, "function tostring() end", "cannot assign global tostring");
  const Expression* b = w.compile("type(print) == 'function' and type(tostring) == 'function'");
  REQUIRE(b);
  CHECK(b->test(w.ctx));
}

TEST_CASE("errors raised by scripts keep the state usable", "[script][sandbox]") {
  test::ScriptWorld w;
  failsAtRun(w, "error('custom failure')", "custom failure");
  failsAtRun(w, "error({})", "error object is a table");
  failsAtRun(w, "local x = nil; x.y = 1", "attempt to index a nil value");
  for (int i = 0; i < 100; ++i) {
    const Expression* e = w.compile("n = " + std::to_string(i) + " + nil", ExpressionUse::Script);
    REQUIRE(e);
    CHECK_THROWS_AS(e->run(w.ctx), ScriptError);
  }
}
