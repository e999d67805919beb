// Cost of evaluating a compiled Lua condition against the same condition written in C++.
// Target: `ball_distance < 0.5 and has_ball` in <= 150 ns with 0 heap allocations. Both the
// C++ heap (global operator new) and Lua's allocator are counted, per evaluation.
#include "script/lua_stats.hpp"
#include "script/script_compiler.hpp"

#include <libero/context.hpp>

#include <benchmark/benchmark.h>

#include "support/heap_count.hpp"

namespace {

using namespace libero;

struct Robot {
  BlackboardSchema schema;
  ParamTable table;
  SlotId distance = schema.declare("ball_distance", ValueType::Double, Scope::World);
  SlotId hasBall = schema.declare("has_ball", ValueType::Bool, Scope::World);
  SlotId kicks = schema.declare("kicks", ValueType::Int, Scope::Role);
  Blackboard bb{schema};
  Parameters params{table};
  TickContext ctx;
  std::unique_ptr<ScriptCompiler> compiler = makeLuaScriptCompiler();

  Robot() {
    bb.set<double>(distance, 0.3);
    bb.set<bool>(hasBall, true);
    bb.set<std::int64_t>(kicks, 0);
    ctx.blackboard = &bb;
    ctx.params = &params;
  }

  const Expression* compile(const std::string& text, ExpressionUse use,
                            Dialect dialect = Dialect::Auto) {
    Diagnostics diag;
    SourceLocation where{"bench.xml", 1, 1};
    auto names = compiler->parse(text, use, dialect, where, diag);
    if (!names) throw std::runtime_error(diag.str());
    std::vector<ResolvedName> resolved;
    for (const auto* list : {&names->reads, &names->writes})
      for (const std::string& n : *list)
        resolved.push_back({n, ResolvedName::Kind::Slot, schema.find(n), kNoParam});
    const Expression* e = compiler->compile(text, use, dialect, where, resolved, diag);
    if (!e) throw std::runtime_error(diag.str());
    return e;
  }
};

// The baseline: the same condition as a C++ Expression (same virtual call, same slot reads).
class CppCondition final : public Expression {
 public:
  CppCondition(SlotId d, SlotId b) : d_(d), b_(b) {}
  bool test(TickContext& ctx) const override {
    const double* d = ctx.blackboard->get<double>(d_);
    const bool* b = ctx.blackboard->get<bool>(b_);
    if (!d || !b) throw ScriptError(where_, "never written");
    return *d < 0.5 && *b;
  }
  void run(TickContext& ctx) const override { test(ctx); }
  double number(TickContext& ctx) const override { return test(ctx); }
  const SourceLocation& where() const override { return where_; }
  const std::string& source() const override { return source_; }

 private:
  SlotId d_, b_;
  SourceLocation where_;
  std::string source_ = "ball_distance < 0.5 && has_ball";
};

// Runs f per iteration, flipping has_ball every 64 evaluations so neither branch is constant,
// and reports allocations per evaluation.
template <class F>
void measure(benchmark::State& state, Robot& r, F f) {
  const test::HeapCount heap;
  const std::uint64_t luas = script::luaAllocationCount();
  std::uint64_t n = 0;
  for (auto _ : state) {
    if ((++n & 63) == 0) r.bb.set<bool>(r.hasBall, (n & 64) != 0);
    benchmark::DoNotOptimize(f());
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["heap_allocs_per_eval"] = static_cast<double>(heap.allocations()) / iters;
  state.counters["lua_allocs_per_eval"] =
      static_cast<double>(script::luaAllocationCount() - luas) / iters;
}

void BM_CppCondition(benchmark::State& state) {
  Robot r;
  CppCondition c(r.distance, r.hasBall);
  const Expression& e = c;
  measure(state, r, [&] { return e.test(r.ctx); });
}
BENCHMARK(BM_CppCondition);

void BM_LuaCondition(benchmark::State& state) {
  Robot r;
  const Expression* e = r.compile("ball_distance < 0.5 and has_ball", ExpressionUse::Condition);
  measure(state, r, [&] { return e->test(r.ctx); });
}
BENCHMARK(BM_LuaCondition);

void BM_BtScriptCondition(benchmark::State& state) {
  Robot r;
  const Expression* e = r.compile("ball_distance < 0.5 && has_ball", ExpressionUse::Condition);
  measure(state, r, [&] { return e->test(r.ctx); });
}
BENCHMARK(BM_BtScriptCondition);

void BM_LuaScriptIncrement(benchmark::State& state) {
  Robot r;
  const Expression* e = r.compile("kicks = kicks + 1", ExpressionUse::Script);
  measure(state, r, [&] {
    e->run(r.ctx);
    return 0;
  });
}
BENCHMARK(BM_LuaScriptIncrement);

}  // namespace

BENCHMARK_MAIN();
