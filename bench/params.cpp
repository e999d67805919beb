// Parameter composition per robot per tick: 50 parameters, 10 active tuners (director flags
// included). Baseline in the same run: composing the same 50 parameters with no tactics (the
// default and role layers only). Every benchmark reports allocations per tick.
#include <libero/tactics.hpp>
#include <libero/world_keys.hpp>

#include "params/tactics_data.hpp"
#include "script/script_compiler.hpp"

#include <benchmark/benchmark.h>

#include "support/heap_count.hpp"

#include <string>

namespace {

using namespace libero;

constexpr int kParams = 50, kTuners = 10;
const char* kModes[] = {"", "max", "min", "sum", "blend"};

// 50 parameters; flag f<i> follows the bool entry on<i> (or a Lua condition); tuner T<i> has
// priority i and sets `perTuner` parameters with every merge mode in turn.
std::string tacticsText(int perTuner, bool lua) {
  std::string y = "params:\n";
  for (int p = 0; p < kParams; ++p)
    y += "  p" + std::to_string(p) + ": {default: 1.0, min: -100, max: 100}\n";
  if (perTuner <= 0) return y;  // the baseline: declarations only
  y += "director:\n  flags:\n";
  for (int i = 0; i < kTuners; ++i) {
    std::string cond =
        lua ? "\"on" + std::to_string(i) + " and ball_x > -10\"" : "on" + std::to_string(i);
    y += "    f" + std::to_string(i) + ": {when: " + cond + "}\n";
  }
  y += "tuners:\n";
  for (int i = 0; i < kTuners; ++i) {
    y += "  - name: T" + std::to_string(i) + "\n    when: f" + std::to_string(i) +
         "\n    priority: " + std::to_string(i) + "\n    set:\n";
    for (int k = 0; k < perTuner; ++k) {
      int p = (5 * i + k) % kParams;
      const char* mode = kModes[(i + k) % 5];
      std::string v = std::to_string(0.5 + 0.1 * k);
      y += "      p" + std::to_string(p) + ": ";
      if (!*mode)
        y += v + "\n";
      else if (std::string(mode) == "blend")
        y += "{blend: " + v + ", weight: 0.5}\n";
      else
        y += "{" + std::string(mode) + ": " + v + "}\n";
    }
  }
  return y;
}

struct Robot {
  BlackboardSchema schema;
  ParamTable table;
  std::unique_ptr<Tactics> tactics;
  std::unique_ptr<Blackboard> bb;
  std::unique_ptr<ParameterComposer> composer;
  Parameters values;
  TickContext ctx;

  // perTuner < 0: no tactics, only the 50 declared parameters.
  bool setUp(int perTuner, bool lua, std::string& error) {
    declareWorldKeys(schema);
    for (int i = 0; i < kTuners; ++i)
      schema.declare("on" + std::to_string(i), ValueType::Bool, Scope::World);
    Diagnostics diag;
    tactics = Tactics::parse(tacticsText(perTuner < 0 ? 0 : perTuner, lua), "bench.yaml", schema,
                             table, diag);
    if (!tactics) {
      error = diag.str();
      return false;
    }
    bb = std::make_unique<Blackboard>(schema);
    for (int i = 0; i < kTuners; ++i) bb->set(schema.find("on" + std::to_string(i)), true);
    bb->set(schema.find("ball_x"), 0.0);
    composer = std::make_unique<ParameterComposer>(table, perTuner < 0 ? nullptr : tactics.get());
    values = Parameters(table);
    ctx.blackboard = bb.get();
    ctx.params = &values;
    composer->compose(ctx, values);
    return true;
  }
};

void run(benchmark::State& state, int perTuner, bool lua) {
  Robot r;
  std::string error;
  if (!r.setUp(perTuner, lua, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const test::HeapCount heap;
  double t = 0;
  for (auto _ : state) {
    r.ctx.time = t += 0.01;
    r.composer->compose(r.ctx, r.values);
    benchmark::DoNotOptimize(r.values.value(0));
  }
  state.counters["allocs_per_tick"] = benchmark::Counter(static_cast<double>(heap.allocations()),
                                                         benchmark::Counter::kAvgIterations);
}

// What Lua itself costs in the Lua-flag case: the ten flag conditions evaluated directly, with no
// director, tuners or composition around them.
void BM_LuaFlagConditionsAlone(benchmark::State& state) {
  Robot r;
  std::string error;
  if (!r.setUp(10, true, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const auto& flags = r.tactics->data().flags;
  const test::HeapCount heap;
  for (auto _ : state) {
    bool all = true;
    for (const auto& f : flags) all = f.when.eval(r.ctx) && all;
    benchmark::DoNotOptimize(all);
  }
  state.counters["allocs_per_tick"] = benchmark::Counter(static_cast<double>(heap.allocations()),
                                                         benchmark::Counter::kAvgIterations);
}

void BM_Baseline_DefaultsOnly(benchmark::State& s) { run(s, -1, false); }
void BM_Compose_10Tuners_10Setpoints(benchmark::State& s) { run(s, 10, false); }
void BM_Compose_10Tuners_50Setpoints(benchmark::State& s) { run(s, 50, false); }
void BM_Compose_LuaFlags_10Tuners_10Setpoints(benchmark::State& s) { run(s, 10, true); }
void BM_Compose_LuaFlags_10Tuners_50Setpoints(benchmark::State& s) { run(s, 50, true); }

BENCHMARK(BM_Baseline_DefaultsOnly);
BENCHMARK(BM_Compose_10Tuners_10Setpoints);
BENCHMARK(BM_Compose_10Tuners_50Setpoints);
BENCHMARK(BM_Compose_LuaFlags_10Tuners_10Setpoints);
BENCHMARK(BM_Compose_LuaFlags_10Tuners_50Setpoints);
BENCHMARK(BM_LuaFlagConditionsAlone);

}  // namespace

BENCHMARK_MAIN();
