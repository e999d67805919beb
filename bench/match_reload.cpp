// Hot reload in the shipped team's match on sim2d, while trees/striker.xml is edited: the swap
// cycle, the first ticks after the swap and the longest tick of a reload, against the cycles of
// the reload and as many idle cycles after it (docs/reload.md, "Figures").
#include <libero/match.hpp>
#include <libero/platform.hpp>
#include <libero/plugin_loader.hpp>
#include <libero/reloader.hpp>
#include <libero/roles.hpp>

#include "reload_support.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

using namespace libero;
using namespace libero::bench;

namespace {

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
  Cycle* current = nullptr;  // the cycle whose robots tick
  s.match->afterTick = [&](TeamRuntime&, TeamRobot&) {
    const auto now = Clock::now();
    current->addTick(std::chrono::duration<double>(now - last).count());
    last = now;
  };
  auto cycle = [&] {
    Cycle c;
    current = &c;
    const auto t0 = Clock::now();
    c.swapped = reloader.poll(log);
    last = Clock::now();
    c.poll = std::chrono::duration<double>(last - t0).count();
    s.match->cycle();
    c.time = std::chrono::duration<double>(Clock::now() - t0).count();
    return c;
  };
  std::vector<double> normal, normalTick, swapCycle, swapPoll, swapTick, idleTick;
  std::vector<double> reloadLongest, idleLongest, controlLongest, controlTick;
  RobotTicks robotTicks;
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
        robotTicks.addNormal(reload[k]);
      }
    }
    swapCycle.push_back(reload[swap].time);
    swapPoll.push_back(reload[swap].poll);
    swapTick.push_back(reload[swap].tick);
    robotTicks.addSwap(reload[swap]);
    reloadLongest.push_back(longest);
    idleLongest.push_back(runIdle(cycle, n, idleTick));
    // The control: a second idle run against the first, as longest_tick_ratio compares a reload
    // with one. Its spread is what the machine alone gives such a ratio of two maxima.
    controlLongest.push_back(runIdle(cycle, n, controlTick));
    robotTicks.addControl(cycle());  // a cycle as far from any swap as the idle runs go
    if (s.match->finished()) state.SkipWithError("the match ended");
  }
  const double cycleMedian = median(normal), tick = median(normalTick);
  state.counters["normal_us"] = 1e6 * cycleMedian;
  state.counters["swap_poll_us"] = 1e6 * median(swapPoll);
  state.counters["swap_ratio"] = median(swapCycle) / cycleMedian;
  state.counters["tick_us"] = 1e6 * tick;
  state.counters["swap_tick_ratio"] = median(swapTick) / tick;
  state.counters["swap_robot_tick_ratio"] = robotTicks.worstSwapRatio();
  state.counters["idle_robot_tick_ratio"] = robotTicks.worstControlRatio();
  // The same as swap_robot_tick_ratio for the away team's robots (they tick after the home
  // team's), whose programs no reload touches: what the swap cycle costs a robot apart from its
  // own edit.
  state.counters["untouched_robot_tick_ratio"] = robotTicks.worstSwapRatio(5);
  state.counters["build_tick_ratio"] = tick / median(idleTick);
  state.counters["longest_tick_ratio"] = median(reloadLongest) / median(idleLongest);
  state.counters["idle_longest_tick_ratio"] = median(controlLongest) / median(idleLongest);
  state.counters["cycles_per_reload"] =
      static_cast<double>(normal.size() + 2 * swapCycle.size()) / state.iterations();
}
BENCHMARK(BM_MatchCycleDuringReload)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
