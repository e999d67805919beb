// Hot reload figures: save -> live latency for a 1,000-node program, and the longest cycle and
// robot tick during a reload vs a normal cycle's, for that program and for the shipped team's
// match on sim2d. The build runs on the reloader's worker thread; the loop thread's cycles only
// poll, and one of them swaps the finished program in.
#include <libero/match.hpp>
#include <libero/platform.hpp>
#include <libero/plugin_loader.hpp>
#include <libero/reloader.hpp>
#include <libero/roles.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <vector>

#include <pthread.h>
#include <sched.h>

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

// The bench's files live in memory (tmpfs) where there is one. On this machine kind (a VM whose
// disk is emulated by the host), saving a file to disk stalled the loop thread's core for tens of
// microseconds 10-20 cycles later, even with no reloader polling at all: a cost of the VM's
// disk, not of a reload, and one a robot's editor (another machine, or another process writing
// to a real disk) does not put on the loop thread.
fs::path scratchDir() {
  std::error_code ec;
  const fs::path shm = "/dev/shm";
  return (fs::is_directory(shm, ec) ? shm : fs::temp_directory_path()) / "libero-bench-reload";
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
  // The same, returning the longest robot's tick (wall seconds, steady clock: 30 ns a read,
  // where the thread's CPU clock is a system call).
  double tickLongest(double t) {
    double longest = 0;
    for (auto& r : team->robots()) {
      const auto t0 = std::chrono::steady_clock::now();
      r.agent->tick(t, nullptr);
      longest = std::max(
          longest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return longest;
  }
};

// The editor: another process in a match, here a thread on another core than the loop thread,
// which saves the next version of the file when asked. Made on the loop thread, the edit (its
// text, the file system's code) evicted the lines the next cycle ticks (+50 us, measured), and
// a loop thread that waited for it, even spinning, lost its core and its cache to the machine's
// other work when that was busy: neither is the reloader's. So the loop thread only asks (an
// atomic) and goes on with its cycles; the editor looks every 200 us. Checks that start before
// the file is saved find nothing and are normal cycles, as in a match.
class Editor {
 public:
  explicit Editor(std::function<void()> save) : save_(std::move(save)) {
    const int loop = sched_getcpu();
    cpu_set_t mine, others;
    CPU_ZERO(&mine);
    CPU_ZERO(&others);
    for (int c = 0; c < CPU_SETSIZE; ++c) CPU_SET(c, c == loop ? &mine : &others);
    pinned_ = loop >= 0 && std::thread::hardware_concurrency() > 1 &&
              pthread_getaffinity_np(pthread_self(), sizeof(saved_), &saved_) == 0 &&
              pthread_setaffinity_np(pthread_self(), sizeof(mine), &mine) == 0;
    thread_ = std::thread([this, others] {
      if (pinned_) pthread_setaffinity_np(pthread_self(), sizeof(others), &others);
      for (int made = 0; !stop_.load();) {
        if (asked_.load() == made) {
          std::this_thread::sleep_for(std::chrono::microseconds(200));
          continue;
        }
        save_();
        ++made;
      }
    });
  }
  ~Editor() {
    stop_.store(true);
    thread_.join();
    if (pinned_) pthread_setaffinity_np(pthread_self(), sizeof(saved_), &saved_);
  }
  void ask() { asked_.fetch_add(1); }

 private:
  std::function<void()> save_;
  cpu_set_t saved_{};
  bool pinned_ = false;
  std::atomic<int> asked_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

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

// A cycle of the loop: its time (the loop thread's CPU time, or wall time where the platform
// runs too), its poll's, whether it swapped, and its longest robot tick.
struct Cycle {
  double time = 0, poll = 0, tick = 0;
  bool swapped = false;
};

// One reload as the loop sees it: ask the editor, then cycle until the poll that swaps, and one
// cycle more (it writes the swap's log line).
template <class F>
void runReload(Editor& editor, F cycle, std::vector<Cycle>& out) {
  editor.ask();
  out.clear();
  do out.push_back(cycle());
  while (!out.back().swapped);
  out.push_back(cycle());
}

// The baseline after a reload: as many cycles with nothing to reload. Appends their longest
// ticks to `ticks` and returns the longest.
template <class F>
double runIdle(F cycle, std::size_t n, std::vector<double>& ticks) {
  double longest = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ticks.push_back(cycle().tick);
    longest = std::max(longest, ticks.back());
  }
  return longest;
}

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
    c.tick = s.tickLongest(t += 1.0 / 30);
    c.time = threadCpuSeconds() - c0;
    return c;
  };
  double normal = 0, swapCycle = 0, beforeSwap = 0, afterSwap = 0, swapPoll = 0, afterPoll = 0;
  double longest = 0, longestNormal = 0;
  long normalCycles = 0, reloadCycles = 0;
  // Longest robot ticks: per cycle by kind of cycle, and per reload and per idle run (medians:
  // a tick is short enough for one preemption to be most of a mean).
  std::vector<double> normalTick, swapTick, beforeSwapTick, afterSwapTick, idleTick;
  std::vector<double> reloadLongest, idleLongest;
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
    afterSwap += reload[n - 1].time;
    afterPoll += reload[n - 1].poll;
    afterSwapTick.push_back(reload[n - 1].tick);
    reloadLongest.push_back(longestTick);
    reloadCycles += static_cast<long>(n);
    // The baseline: as many cycles with nothing to reload.
    idleLongest.push_back(runIdle(cycle, n, idleTick));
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
  // it. longest_tick_ratio: issue #10's figure, the longest tick of a reload against the longest
  // of as many idle cycles; build_tick_ratio: a normal cycle's tick against an idle one's.
  const double tick = median(normalTick), idle = median(idleTick);
  state.counters["tick_us"] = 1e6 * tick;
  state.counters["idle_tick_us"] = 1e6 * idle;
  state.counters["swap_tick_ratio"] = median(swapTick) / tick;
  state.counters["before_swap_tick_ratio"] = median(beforeSwapTick) / tick;
  state.counters["after_swap_tick_ratio"] = median(afterSwapTick) / tick;
  state.counters["build_tick_ratio"] = tick / idle;
  state.counters["longest_tick_ratio"] = median(reloadLongest) / median(idleLongest);
}
BENCHMARK(BM_CycleDuringReload)->Unit(benchmark::kMillisecond);

}  // namespace

// The shipped team's match on sim2d (docs/getting-started.md), as an author edits
// trees/striker.xml while it runs: each edit moves the kick target of the striker's
// TacticalApproach a centimetre, so one leaf of a role three robots play changes. The team files
// are copied into the scratch folder. Per cycle: poll, then Match::cycle (sense, director,
// tuners, tick and act for each of the ten robots, then the simulator's step); a robot's tick is
// the time from one robot's afterTick to the next one's. The same figures as above, against the
// cycles after each reload.
struct MatchSetup {
  fs::path dir = scratchDir() / "match";
  Registry registry;
  PluginLoader plugins;
  std::unique_ptr<TeamRuntime> home, away;
  std::unique_ptr<Platform> platform;
  std::unique_ptr<Match> match;
  std::string striker, text;
  int edits = 0;
  MatchSetup() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* d : {"roles", "trees"})
      fs::copy(fs::path(LIBERO_SOURCE_DIR) / d, dir / d, fs::copy_options::recursive);
    striker = (dir / "trees" / "striker.xml").string();
    std::ostringstream in;
    in << std::ifstream(striker).rdbuf();
    text = in.str();
    Diagnostics diag;
    registerBuiltinNodes(registry);
    plugins.addDefaultFolders();
    plugins.loadAll(registry, diag);
    home = team((dir / "roles" / "libero.yaml").string(), 0, diag);
    away = team((dir / "roles" / "baseline.yaml").string(), 1, diag);
    PlatformConfig pc;
    pc.robotsPerTeam = 5;
    pc.options["half_duration"] = "100000";
    if (home && away) platform = plugins.createPlatform("sim2d", pc, registry, diag);
    if (!platform) throw std::runtime_error(diag.str());
    match = std::make_unique<Match>(*platform, std::vector<TeamRuntime*>{home.get(), away.get()});
    for (int c = 0; c < 600; ++c) match->cycle();  // to kick-off and into play
  }
  std::unique_ptr<TeamRuntime> team(const std::string& file, int side, Diagnostics& diag) {
    TeamDef def;
    if (!loadTeam(file, def, diag)) return nullptr;
    def.robots.resize(5);
    // Roles stay put: this bench's cycles run back to back, 40 of them (1.3 s of play) while the
    // worker builds, and the dynamic striker rule then swaps roles under most reloads, which a
    // match at 30 Hz does not see (a role swap in that window makes a robot rebuild its instance
    // on the loop thread).
    def.assignment = "fixed";
    def.assignmentOptions.clear();
    auto t = std::make_unique<TeamRuntime>(side, std::move(def), registry);
    return t->build(diag) ? std::move(t) : nullptr;
  }
  // As Setup::save: the whole text to a new file, renamed over the old one.
  void save() {
    const std::string from = "<Kick target=\"4.5;0\"/>";
    std::string next = text;
    next.replace(next.find(from), from.size(),
                 "<Kick target=\"4.5;0.0" + std::to_string(++edits % 2 + 1) + "\"/>");
    const auto t = fs::last_write_time(striker);
    std::ofstream(striker + ".new") << next;
    fs::last_write_time(striker + ".new", t + std::chrono::seconds(1));
    fs::rename(striker + ".new", striker);
  }
};

void BM_MatchCycleDuringReload(benchmark::State& state) {
  MatchSetup s;
  Reloader reloader({s.home.get(), s.away.get()});
  reloader.interval = 0;
  Editor editor([&s] { s.save(); });
  std::ostringstream log;
  using Clock = std::chrono::steady_clock;
  Clock::time_point last;
  double longestTick = 0;
  s.match->afterTick = [&](TeamRuntime&, TeamRobot&) {
    const auto now = Clock::now();
    longestTick = std::max(longestTick, std::chrono::duration<double>(now - last).count());
    last = now;
  };
  auto cycle = [&] {
    Cycle c;
    const auto t0 = Clock::now();
    c.swapped = reloader.poll(log);
    last = Clock::now();
    c.poll = std::chrono::duration<double>(last - t0).count();
    longestTick = 0;
    s.match->cycle();
    c.tick = longestTick;
    c.time = std::chrono::duration<double>(Clock::now() - t0).count();
    return c;
  };
  std::vector<double> normal, normalTick, swapCycle, swapPoll, swapTick, idleTick;
  std::vector<double> reloadLongest, idleLongest;
  std::vector<Cycle> reload;
  for (auto _ : state) {
    runReload(editor, cycle, reload);
    const std::size_t n = reload.size(), swap = n - 2;
    double longest = 0;
    for (std::size_t k = 0; k < n; ++k) {
      longest = std::max(longest, reload[k].tick);
      if (k + 1 < swap) {
        normal.push_back(reload[k].time);
        normalTick.push_back(reload[k].tick);
      }
    }
    swapCycle.push_back(reload[swap].time);
    swapPoll.push_back(reload[swap].poll);
    swapTick.push_back(reload[swap].tick);
    reloadLongest.push_back(longest);
    idleLongest.push_back(runIdle(cycle, n, idleTick));
    if (s.match->finished()) state.SkipWithError("the match ended");
  }
  const double cycleMedian = median(normal), tick = median(normalTick);
  state.counters["normal_us"] = 1e6 * cycleMedian;
  state.counters["swap_poll_us"] = 1e6 * median(swapPoll);
  state.counters["swap_ratio"] = median(swapCycle) / cycleMedian;
  state.counters["tick_us"] = 1e6 * tick;
  state.counters["swap_tick_ratio"] = median(swapTick) / tick;
  state.counters["build_tick_ratio"] = tick / median(idleTick);
  state.counters["longest_tick_ratio"] = median(reloadLongest) / median(idleLongest);
  state.counters["cycles_per_reload"] =
      static_cast<double>(normal.size() + 2 * swapCycle.size()) / state.iterations();
}
BENCHMARK(BM_MatchCycleDuringReload)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
