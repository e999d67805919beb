// Hot reload figures: save -> live latency for a 1,000-node program, and the cycle (and the
// tick) during a reload vs a normal one. The rebuild runs between ticks on the loop thread.
#include <libero/match.hpp>
#include <libero/reloader.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace libero;
namespace fs = std::filesystem;

namespace {

// A tree of ~1,000 nodes: 110 sequences of 8 AlwaysSuccess leaves under a ReactiveSequence
// (every node ticks every cycle), ending in a Sleep whose attribute each edit changes: an edit
// changes exactly one node.
std::string tree(int edit) {
  std::ostringstream x;
  x << "<root main_tree_to_execute=\"M\"><BehaviorTree ID=\"M\"><ReactiveSequence name=\"top\">\n";
  for (int i = 0; i < 110; ++i) {
    x << "<Sequence name=\"s" << i << "\">";
    for (int k = 0; k < 8; ++k) x << "<AlwaysSuccess name=\"l" << i << "_" << k << "\"/>";
    x << "</Sequence>\n";
  }
  x << "<Sleep name=\"edit\" msec=\"" << 1000 + edit << "\"/>";
  x << "</ReactiveSequence></BehaviorTree></root>\n";
  return x.str();
}

struct Setup {
  fs::path dir = fs::temp_directory_path() / "libero-bench-reload";
  Registry registry;
  std::unique_ptr<TeamRuntime> team;
  std::string file;
  int edits = 0;
  Setup() {
    fs::create_directories(dir);
    registerBuiltinNodes(registry);
    file = (dir / "big.xml").string();
    std::ofstream(file) << tree(0);
    TeamDef def;
    RoleDef role;
    role.name = "big";
    role.behavior = file;
    def.roles["big"] = role;
    for (int n = 1; n <= 5; ++n) def.robots.push_back({n, "big", {}});
    team = std::make_unique<TeamRuntime>(0, def, registry);
    Diagnostics diag;
    if (!team->build(diag)) throw std::runtime_error(diag.str());
  }
  void edit() {
    auto t = fs::last_write_time(file);
    std::ofstream(file) << tree(++edits);
    fs::last_write_time(file, t + std::chrono::seconds(1));
  }
  void tick(double t) {
    for (auto& r : team->robots()) r.agent->tick(t, nullptr);
  }
};

// Save -> live, excluding the polling interval: write the file, then one check() swaps it.
void BM_SaveToLive(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  std::ostringstream log;
  state.counters["nodes"] = static_cast<double>(s.team->program("big")->nodes().size());
  for (auto _ : state) {
    s.edit();
    if (!reloader.check(log)) state.SkipWithError("reload failed");
  }
}
BENCHMARK(BM_SaveToLive)->Unit(benchmark::kMillisecond);

// A normal cycle: five robots tick, the reloader polls (interval not reached: nothing to do).
void BM_CycleNormal(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  std::ostringstream log;
  double t = 0;
  for (auto _ : state) {
    reloader.poll(log);
    s.tick(t += 1.0 / 30);
  }
}
BENCHMARK(BM_CycleNormal)->Unit(benchmark::kMicrosecond);

// A normal cycle whose reloader checks the files (interval 0): the polling cost.
void BM_CyclePolling(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  reloader.interval = 0;
  std::ostringstream log;
  double t = 0;
  for (auto _ : state) {
    reloader.poll(log);
    s.tick(t += 1.0 / 30);
  }
}
BENCHMARK(BM_CyclePolling)->Unit(benchmark::kMicrosecond);

// A cycle with a reload in it (the file changed): build + swap + the five ticks.
void BM_CycleWithReload(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  reloader.interval = 0;
  std::ostringstream log;
  double t = 0;
  for (auto _ : state) {
    state.PauseTiming();
    s.edit();
    state.ResumeTiming();
    reloader.poll(log);
    s.tick(t += 1.0 / 30);
  }
}
BENCHMARK(BM_CycleWithReload)->Unit(benchmark::kMillisecond);

// The first tick right after a reload vs a normal tick (the tick itself, not the cycle).
void BM_TickAfterReload(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  std::ostringstream log;
  double t = 0;
  for (auto _ : state) {
    state.PauseTiming();
    s.edit();
    reloader.check(log);
    state.ResumeTiming();
    s.tick(t += 1.0 / 30);
  }
}
BENCHMARK(BM_TickAfterReload)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
