#pragma once
// What the hot reload benchmarks share (bench/reload.cpp, bench/match_reload.cpp): the scratch
// folder, the editor thread that saves a file when asked, the loop's cycles around a reload,
// and small statistics.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <functional>
#include <thread>
#include <vector>

#include <pthread.h>
#include <sched.h>

namespace libero::bench {

namespace fs = std::filesystem;

// The bench's files live in memory (tmpfs) where there is one. On this machine kind (a VM whose
// disk is emulated by the host), saving a file to disk stalled the loop thread's core for tens of
// microseconds 10-20 cycles later, even with no reloader polling at all: a cost of the VM's
// disk, not of a reload, and one a robot's editor (another machine, or another process writing
// to a real disk) does not put on the loop thread.
inline fs::path scratchDir() {
  std::error_code ec;
  const fs::path shm = "/dev/shm";
  return (fs::is_directory(shm, ec) ? shm : fs::temp_directory_path()) / "libero-bench-reload";
}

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

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A cycle of the loop: its time (the loop thread's CPU time, or wall time where the platform
// runs too), its poll's, whether it swapped, its longest robot tick and each robot's.
struct Cycle {
  static constexpr std::size_t kRobots = 16;
  double time = 0, poll = 0, tick = 0;
  bool swapped = false;
  std::array<double, kRobots> robotTicks{};  // in robot order (room for two teams of eight)
  std::size_t robots = 0;

  // The next robot's tick.
  void addTick(double seconds) {
    tick = std::max(tick, seconds);
    if (robots < kRobots) robotTicks[robots++] = seconds;
  }
};

// Each robot's ticks in the swap cycles and in the normal ones. The longest tick of a cycle is
// one preemption away from any value; a robot's median tick is what its code costs. So the
// figure that shows whether a swap slows the ticks after it is each robot's median tick in the
// swap cycles against its own median in the normal ones, for the robot the swap slows most.
//
// Its control is the same figure for one cycle of each idle run, which swaps nothing: a median of
// as few samples, of the worst of the robots, spreads with the machine's noise alone.
class RobotTicks {
 public:
  void addNormal(const Cycle& c) { add(c, normal_); }
  void addSwap(const Cycle& c) { add(c, swap_); }
  void addControl(const Cycle& c) { add(c, control_); }
  // Robots [first, end) only: in a match, the other team's, which no reload touches.
  double worstSwapRatio(std::size_t first = 0, std::size_t end = SIZE_MAX) const {
    return worstRatio(swap_, first, end);
  }
  double worstControlRatio() const { return worstRatio(control_); }

 private:
  double worstRatio(const std::vector<std::vector<double>>& of, std::size_t first = 0,
                    std::size_t end = SIZE_MAX) const {
    double worst = 0;
    for (std::size_t r = first; r < std::min({normal_.size(), of.size(), end}); ++r) {
      const double normal = median(normal_[r]);
      if (normal > 0) worst = std::max(worst, median(of[r]) / normal);
    }
    return worst;
  }
  static void add(const Cycle& c, std::vector<std::vector<double>>& to) {
    if (to.size() < c.robots) to.resize(c.robots);
    for (std::size_t r = 0; r < c.robots; ++r) to[r].push_back(c.robotTicks[r]);
  }
  std::vector<std::vector<double>> normal_, swap_, control_;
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

}  // namespace libero::bench
