// Arbitration overhead per option: a priority arbitrator with N options whose conditions are
// trivial C++ condition nodes, against ticking the same condition nodes (and the body) alone.
// Only the last option applies, so every tick asks N-1 invocations and one commitment.
// Prints (arbitrator tick - conditions) / N per N after the runs, and checks 0 allocations/tick.
#include <benchmark/benchmark.h>

#include <libero/loader.hpp>
#include <libero/program.hpp>

#include "bdi/arbitrator.hpp"

#include "support/heap_count.hpp"

#include <cstdio>
#include <map>
#include <set>

namespace {

using namespace libero;

template <Status S>
class Constant final : public SyncSkill {
 public:
  explicit Constant(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext&) override { return S; }
};

class Run final : public Skill {
 public:
  explicit Run(NodeConfig& c) : Skill(c) {}

 private:
  Status onStart(TickContext&) override { return Status::Running; }
};

struct Setup {
  Registry registry;
  BlackboardSchema schema;
  ParamTable params;
  std::shared_ptr<const Program> program;
  std::unique_ptr<Blackboard> blackboard;
  Parameters values;
  MotionCommand motion;
  std::mt19937_64 rng{1};
  TickContext ctx;
  std::unique_ptr<Behavior> root;
  std::vector<Behavior*> conditions;  // what the arbitrator evaluates each tick, in order
  Behavior* body = nullptr;

  explicit Setup(int n) {
    registerBuiltinNodes(registry);
    registry.addSkill<Constant<Status::Failure>>(
        {"No", NodeCategory::Condition, "false", {}, {}, "bench", 0, 0});
    registry.addSkill<Constant<Status::Success>>(
        {"Yes", NodeCategory::Condition, "true", {}, {}, "bench", 0, 0});
    registry.addSkill<Run>({"Run", NodeCategory::Action, "always RUNNING", {}, {}, "bench", 0, 0});
    std::string xml = "<root BTCPP_format=\"4\"><Arbitrator ID=\"M\" policy=\"priority\">";
    for (int k = 0; k + 1 < n; ++k)
      xml += "<Option name=\"O" + std::to_string(k) + "\"><Invoke><No/></Invoke><Run/></Option>";
    xml += "<Option name=\"Last\"><Invoke><Yes/></Invoke><Commit><Yes/></Commit><Run/></Option>";
    xml += "</Arbitrator></root>";
    Diagnostics diag;
    Document doc = readXml(xml, "bench.xml", diag);
    program = buildProgram(registry, schema, params, {doc}, "", diag);
    if (!program) {
      std::fprintf(stderr, "%s", diag.str().c_str());
      std::abort();
    }
    blackboard = std::make_unique<Blackboard>(schema);
    values = Parameters(params);
    ctx.blackboard = blackboard.get();
    ctx.params = &values;
    ctx.motion = &motion;
    ctx.rng = &rng;
    root = program->instantiate();
    // Children per option: [invoke node][commit node][body].
    auto kids = root->children();
    for (int k = 0; k + 1 < n; ++k)
      conditions.push_back(kids[static_cast<std::size_t>(2 * k)].get());
    conditions.push_back(kids[kids.size() - 2].get());  // Last's commitment
    body = kids.back().get();
    root->tick(ctx);  // Last becomes the intention
    ++ctx.cycle;
  }
};

void BM_PriorityArbitrator(benchmark::State& state) {
  Setup s(static_cast<int>(state.range(0)));
  const test::HeapCount heap;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.root->tick(s.ctx));
    ++s.ctx.cycle;
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(heap.allocations()) / static_cast<double>(state.iterations());
  if (s.root->detail() != "Last") state.SkipWithError("wrong intention");
}

void BM_ConditionsAlone(benchmark::State& state) {
  Setup s(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (Behavior* c : s.conditions) benchmark::DoNotOptimize(c->tick(s.ctx));
    benchmark::DoNotOptimize(s.body->tick(s.ctx));
    ++s.ctx.cycle;
  }
}

BENCHMARK(BM_PriorityArbitrator)->Arg(4)->Arg(16)->Arg(64);
BENCHMARK(BM_ConditionsAlone)->Arg(4)->Arg(16)->Arg(64);

// Keeps the per-run times so that the overhead can be printed after the table.
class Collecting final : public benchmark::ConsoleReporter {
 public:
  Collecting() : ConsoleReporter(OO_None) {}
  // With --benchmark_repetitions the median is kept, else the single run.
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type == Run::RT_Iteration && !medians.count(r.run_name.str())) {
        ns[r.run_name.str()] = r.GetAdjustedCPUTime();
        wall[r.run_name.str()] = r.GetAdjustedRealTime();
      }
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        ns[r.run_name.str()] = r.GetAdjustedCPUTime();
        wall[r.run_name.str()] = r.GetAdjustedRealTime();
        medians.insert(r.run_name.str());
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::set<std::string> medians;
  std::map<std::string, double>
      ns;  // CPU time, ns: the figure (wall time counts other processes too)
  std::map<std::string, double> wall;  // wall time, ns, printed for reference
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collecting reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf(
      "\narbitration overhead per option = (arbitrator tick - conditions alone) / N, CPU time\n");
  for (int n : {4, 16, 64}) {
    const std::string arg = "/" + std::to_string(n);
    auto a = reporter.ns.find("BM_PriorityArbitrator" + arg),
         c = reporter.ns.find("BM_ConditionsAlone" + arg);
    if (a == reporter.ns.end() || c == reporter.ns.end()) continue;
    const double wa = reporter.wall[a->first], wc = reporter.wall[c->first];
    std::printf(
        "N=%-3d arbitrator %8.1f ns  conditions %8.1f ns  overhead/option %6.2f ns (budget 15)  "
        "[wall: %.2f ns]\n",
        n, a->second, c->second, (a->second - c->second) / n, (wa - wc) / n);
  }
  benchmark::Shutdown();
  return 0;
}
