// Hot reload figures: save -> live latency for a 1,000-node program, and the longest cycle and
// robot tick during a reload vs a normal cycle's. The build runs on the reloader's worker thread;
// the loop thread's cycles only poll, and one of them swaps the finished program in.
#include <libero/match.hpp>
#include <libero/reloader.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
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
  explicit Editor(Setup& s) : s_(s) {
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
        s_.save();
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
  Setup& s_;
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

// One iteration is one reload as the match loop sees it: edit the file, then run cycles
// (poll + five ticks) until the worker's program is live. The loop thread's CPU time of every
// cycle is measured; counters: the mean normal cycle (the cycles before the swap but the last
// one and the first), the cycle that swapped, the cycle just before it (the one in which the
// worker finishes), the cycle just after the last swap (the first of an iteration: it writes the
// swap's log line), the longest cycle of the reload, the longest cycle while the worker built,
// and ratios to the normal cycle. Robot ticks (steady clock) are compared with those of 4,000
// cycles run first with hot reload on and nothing edited.
void BM_CycleDuringReload(benchmark::State& state) {
  Setup s;
  Reloader reloader({s.team.get()});
  reloader.interval = 0;
  Editor editor(s);
  std::ostringstream log;
  double t = 0, normal = 0, swapCycle = 0, beforeSwap = 0, longest = 0, longestOther = 0;
  double afterSwap = 0, afterSwapPoll = 0, swapPoll = 0;
  long normalCycles = 0, afterSwaps = 0;
  // The longest robot tick of each cycle, by kind of cycle (medians: a tick is short enough
  // for one preemption to be most of a mean).
  std::vector<double> normalTick, swapTick, beforeSwapTick, afterSwapTick;
  double lastTick = 0;
  bool swappedBefore = false;
  // The baseline: cycles of the same match with hot reload on but nothing edited (the worker
  // only checks the files): the longest robot tick of each.
  std::vector<double> idleTick(4000);
  for (double& tick : idleTick) {
    reloader.poll(log);
    tick = s.tickLongest(t += 1.0 / 30);
  }
  std::vector<double> reloadLongest;  // per reload: its longest robot tick, swap cycle included
  for (auto _ : state) {
    editor.ask();
    double worst = 0, last = 0, longestTick = 0;
    bool lastNormal = false;
    for (bool first = true;; first = false) {
      const double c0 = threadCpuSeconds();
      const bool swapped = reloader.poll(log);
      const double polled = threadCpuSeconds() - c0;
      const double tick = s.tickLongest(t += 1.0 / 30);
      const double c = threadCpuSeconds() - c0;
      worst = std::max(worst, c);
      longestTick = std::max(longestTick, tick);
      if (swapped) {
        reloadLongest.push_back(longestTick);
        swapTick.push_back(tick);
        beforeSwapTick.push_back(lastTick);
        if (lastNormal) normalTick.pop_back();
        swapCycle += c;
        swapPoll += polled;
        beforeSwap += last;
        if (lastNormal) {  // counted as a normal cycle below: taken back out
          normal -= last;
          --normalCycles;
        }
        swappedBefore = true;
        break;
      }
      last = c;
      lastTick = tick;
      lastNormal = !(first && swappedBefore);
      if (!lastNormal) {
        afterSwapTick.push_back(tick);
        afterSwap += c;
        afterSwapPoll += polled;
        ++afterSwaps;
        continue;
      }
      normalTick.push_back(tick);
      normal += c;
      ++normalCycles;
      longestOther = std::max(longestOther, c);
    }
    longest = std::max(longest, worst);
  }
  const double n = static_cast<double>(state.iterations());
  const double mean = normal / static_cast<double>(std::max(1L, normalCycles));
  state.counters["normal_us"] = 1e6 * mean;
  state.counters["swap_cycle_us"] = 1e6 * swapCycle / n;
  state.counters["longest_us"] = 1e6 * longest;
  state.counters["longest_build_cycle_us"] = 1e6 * longestOther;  // while the worker builds
  state.counters["swap_poll_us"] = 1e6 * swapPoll / n;  // of swap_cycle_us: the swap itself
  state.counters["before_swap_cycle_us"] = 1e6 * beforeSwap / n;
  state.counters["swap_ratio"] = swapCycle / n / mean;
  state.counters["before_swap_ratio"] = beforeSwap / n / mean;
  const double after = afterSwap / static_cast<double>(std::max(1L, afterSwaps));
  state.counters["after_swap_cycle_us"] = 1e6 * after;
  state.counters["after_swap_ratio"] = after / mean;
  state.counters["after_swap_poll_us"] =  // of after_swap_cycle_us: the poll that asks
      1e6 * afterSwapPoll / static_cast<double>(std::max(1L, afterSwaps));
  state.counters["longest_ratio"] = longest / mean;
  // Issue #10's figure in DESIGN.md's words, where a tick is one robot's and the swap happens
  // between ticks: the longest tick of the swap cycle (and of its neighbours) against the
  // longest tick of a normal cycle.
  const double tickMedian = median(normalTick);
  state.counters["tick_us"] = 1e6 * tickMedian;
  state.counters["swap_tick_ratio"] = median(swapTick) / tickMedian;
  state.counters["before_swap_tick_ratio"] = median(beforeSwapTick) / tickMedian;
  state.counters["after_swap_tick_ratio"] = median(afterSwapTick) / tickMedian;
  // Issue #10's figure literally: the longest tick during a reload (edit to swap) against the
  // longest tick of as many cycles with nothing to reload, and the median tick while the worker
  // builds against an idle one.
  const double perReload = static_cast<double>(normalCycles + afterSwaps) / n + 2;  // and those two
  const auto window = static_cast<std::size_t>(perReload + 0.5);
  std::vector<double> idleLongest;  // the longest of each run of `window` idle cycles
  for (std::size_t i = 0; i + window <= idleTick.size(); i += window)
    idleLongest.push_back(
        *std::max_element(idleTick.begin() + static_cast<std::ptrdiff_t>(i),
                          idleTick.begin() + static_cast<std::ptrdiff_t>(i + window)));
  state.counters["idle_tick_us"] = 1e6 * median(idleTick);
  state.counters["build_tick_ratio"] = tickMedian / median(idleTick);
  state.counters["longest_tick_ratio"] = median(reloadLongest) / median(idleLongest);
  state.counters["cycles_per_reload"] = perReload;
}
BENCHMARK(BM_CycleDuringReload)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
