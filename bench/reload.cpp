// Hot reload figures: save -> live latency for a 1,000-node program, and the longest cycle and
// robot tick during a reload vs a normal cycle's (bench/match_reload.cpp: the same in the
// shipped team's match). The build runs on the reloader's worker thread; the loop thread's
// cycles only poll, and one of them swaps the finished program in.
#include <libero/match.hpp>
#include <libero/reloader.hpp>

#include "reload_support.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

using namespace libero;
using namespace libero::bench;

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
  fs::path dir = scratchDir();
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
  // As an editor saves: the whole text to a new file, which then replaces the old one at once,
  // so that a check running meanwhile never reads half of it.
  void save() {
    const auto t = fs::last_write_time(file);
    const std::string next = file + ".new";
    std::ofstream(next) << tree(++edits);
    fs::last_write_time(next, t + std::chrono::seconds(1));
    fs::rename(next, file);
  }
  void tick(double t) {
    for (auto& r : team->robots()) r.agent->tick(t, nullptr);
  }
  // The same, noting each robot's tick in `c` (wall seconds, steady clock: 30 ns a read, where
  // the thread's CPU clock is a system call).
  void tick(double t, Cycle& c) {
    for (auto& r : team->robots()) {
      const auto t0 = std::chrono::steady_clock::now();
      r.agent->tick(t, nullptr);
      c.addTick(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
};

// Save -> live, excluding the polling interval: write the file, then check() has the worker
// build it and swaps it in. Counters: the worker's build and the loop thread's swap.
void BM_SaveToLive(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  std::ostringstream log;
  state.counters["nodes"] = static_cast<double>(s.team->program("big")->nodes().size());
  double build = 0, swap = 0;
  for (auto _ : state) {
    s.edit();
    if (!reloader.check(log)) state.SkipWithError("reload failed");
    build += reloader.stats().lastBuildSeconds;
    swap += reloader.stats().lastSwapSeconds;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["build_ms"] = 1e3 * build / n;
  state.counters["swap_ms"] = 1e3 * swap / n;
}
BENCHMARK(BM_SaveToLive)->Unit(benchmark::kMillisecond);

// A normal cycle: five robots tick, the reloader polls (interval not reached: nothing to do).
void BM_CycleNormal(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  std::ostringstream log;
  double t = 0, longest = 0;
  for (auto _ : state) {
    const double c0 = threadCpuSeconds();
    reloader.poll(log);
    s.tick(t += 1.0 / 30);
    longest = std::max(longest, threadCpuSeconds() - c0);
  }
  // The baseline of BM_CycleDuringReload's longest cycle: the longest of as many cycles or more
  // with no reload at all (what the machine's own noise gives a maximum).
  state.counters["longest_us"] = 1e6 * longest;
}
BENCHMARK(BM_CycleNormal)->Unit(benchmark::kMicrosecond);

// One iteration is one reload as the match loop sees it, then as many cycles with nothing to
// reload. The reload: edit the file, run cycles (poll + five ticks) until the worker's program
// is live, and one cycle more (it writes the swap's log line). The idle cycles that follow are
// the baseline, taken in turn with the reloads so that the machine's drift cancels out; the
// worker only checks the files in them.
//
// Cycles are measured in the loop thread's CPU time: the mean normal cycle (those of the reload
// but the last one before the swap, the swap's and the one after), the cycle that swapped, the
// cycles just before and after it, the longest cycle, and ratios to the normal cycle. Robot
// ticks are measured on the steady clock (30 ns a read, where the thread's CPU clock is a system
// call): issue #10's figure is the longest tick of a reload against the longest tick of the
// idle cycles that follow it (medians over the reloads).
void BM_CycleDuringReload(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  reloader.interval = 0;
  Editor editor([&s] { s.save(); });
  std::ostringstream log;
  double t = 0;
  auto cycle = [&] {
    Cycle c;
    const double c0 = threadCpuSeconds();
    c.swapped = reloader.poll(log);
    c.poll = threadCpuSeconds() - c0;
    s.tick(t += 1.0 / 30, c);
    c.time = threadCpuSeconds() - c0;
    return c;
  };
  double normal = 0, swapCycle = 0, beforeSwap = 0, afterSwap = 0, swapPoll = 0, afterPoll = 0;
  double longest = 0, longestNormal = 0;
  long normalCycles = 0, reloadCycles = 0;
  // Longest robot ticks: per cycle by kind of cycle, and per reload and per idle run (medians:
  // a tick is short enough for one preemption to be most of a mean).
  std::vector<double> normalTick, swapTick, beforeSwapTick, afterSwapTick, idleTick;
  RobotTicks robotTicks;
  std::vector<double> reloadLongest, idleLongest, controlLongest, controlTick;
  std::vector<Cycle> reload;
  for (auto _ : state) {
    runReload(editor, cycle, reload);
    const std::size_t n = reload.size(), swap = n - 2;
    double longestTick = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Cycle& c = reload[k];
      longestTick = std::max(longestTick, c.tick);
      longest = std::max(longest, c.time);
      if (k + 1 < swap) {  // a normal cycle: the worker checks, or builds
        normal += c.time;
        ++normalCycles;
        normalTick.push_back(c.tick);
        robotTicks.addNormal(c);
        longestNormal = std::max(longestNormal, c.time);
      }
    }
    if (swap > 0) {
      beforeSwap += reload[swap - 1].time;
      beforeSwapTick.push_back(reload[swap - 1].tick);
    }
    swapCycle += reload[swap].time;
    swapPoll += reload[swap].poll;
    swapTick.push_back(reload[swap].tick);
    robotTicks.addSwap(reload[swap]);
    afterSwap += reload[n - 1].time;
    afterPoll += reload[n - 1].poll;
    afterSwapTick.push_back(reload[n - 1].tick);
    reloadLongest.push_back(longestTick);
    reloadCycles += static_cast<long>(n);
    // The baseline: as many cycles with nothing to reload.
    idleLongest.push_back(runIdle(cycle, n, idleTick));
    // The control: a second idle run against the first, as longest_tick_ratio compares a reload
    // with one. Its spread is what the machine alone gives such a ratio of two maxima.
    controlLongest.push_back(runIdle(cycle, n, controlTick));
    robotTicks.addControl(cycle());  // a cycle as far from any swap as the idle runs go
  }
  const double reloads = static_cast<double>(state.iterations());
  const double mean = normal / static_cast<double>(std::max(1L, normalCycles));
  state.counters["normal_us"] = 1e6 * mean;
  state.counters["swap_cycle_us"] = 1e6 * swapCycle / reloads;
  state.counters["swap_poll_us"] = 1e6 * swapPoll / reloads;  // of swap_cycle_us: the swap itself
  state.counters["before_swap_cycle_us"] = 1e6 * beforeSwap / reloads;
  state.counters["after_swap_cycle_us"] = 1e6 * afterSwap / reloads;
  state.counters["after_swap_poll_us"] = 1e6 * afterPoll / reloads;  // writes the log line
  state.counters["longest_us"] = 1e6 * longest;
  state.counters["longest_build_cycle_us"] = 1e6 * longestNormal;  // while the worker builds
  state.counters["swap_ratio"] = swapCycle / reloads / mean;
  state.counters["before_swap_ratio"] = beforeSwap / reloads / mean;
  state.counters["after_swap_ratio"] = afterSwap / reloads / mean;
  state.counters["longest_ratio"] = longest / mean;
  state.counters["cycles_per_reload"] = static_cast<double>(reloadCycles) / reloads;
  // Robot ticks. tick_us: a normal cycle's longest; the swap cycle's and its neighbours' against
  // it. swap_robot_tick_ratio: each robot's median tick in the swap cycle against its own in the
  // normal cycles, the worst robot's, and idle_robot_tick_ratio its control (RobotTicks).
  // longest_tick_ratio: issue #10's figure, the longest tick of a reload against the longest of as
  // many idle cycles, and idle_longest_tick_ratio the same for two idle runs, its control;
  // build_tick_ratio: a normal cycle's tick against an idle one's.
  const double tick = median(normalTick), idle = median(idleTick);
  state.counters["tick_us"] = 1e6 * tick;
  state.counters["idle_tick_us"] = 1e6 * idle;
  state.counters["swap_tick_ratio"] = median(swapTick) / tick;
  state.counters["swap_robot_tick_ratio"] = robotTicks.worstSwapRatio();
  state.counters["idle_robot_tick_ratio"] = robotTicks.worstControlRatio();
  state.counters["before_swap_tick_ratio"] = median(beforeSwapTick) / tick;
  state.counters["after_swap_tick_ratio"] = median(afterSwapTick) / tick;
  state.counters["build_tick_ratio"] = tick / idle;
  state.counters["longest_tick_ratio"] = median(reloadLongest) / median(idleLongest);
  state.counters["idle_longest_tick_ratio"] = median(controlLongest) / median(idleLongest);
}
BENCHMARK(BM_CycleDuringReload)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
