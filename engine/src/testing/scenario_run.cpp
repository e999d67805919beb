// Runs a loaded scenario: the tick loop (world -> agent -> expectations -> physics) and the
// evaluation of expectations over their windows.
#include <libero/world_keys.hpp>

#include "testing/coverage_keys.hpp"
#include "testing/inspect.hpp"
#include "testing/probe.hpp"
#include "testing/scenario_data.hpp"
#include "testing/trace_recorder.hpp"
#include "tree/trace_path.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

namespace libero::testing {

namespace {

constexpr double kEps = 1e-9;

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Tracked {
  const Expectation* x;
  bool done = false;       // decided (passed or failed)
  bool satisfied = false;  // eventually: seen
  // Eventually: what the window showed instead, each kind once (its text with the numbers
  // taken out, so a walk whose speed changes is one kind), with the time it was first seen.
  std::vector<std::pair<std::string, double>> seen;
  std::set<std::string> kinds;
};

constexpr std::size_t kSeenKinds = 4;

// `text` with every number replaced by '#': the kind of an observation. A number starts where no
// name goes on (digits in `attack1` are the name's).
std::string kindOf(const std::string& text) {
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  auto word = [&](char c) {
    return digit(c) || c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
  };
  std::string k;
  for (std::size_t i = 0; i < text.size();) {
    const bool sign = text[i] == '-' && i + 1 < text.size() && digit(text[i + 1]);
    if ((digit(text[i]) || sign) && (i == 0 || !word(text[i - 1]))) {
      std::size_t j = i + 1;
      while (j < text.size() && (digit(text[j]) || text[j] == '.')) ++j;
      k += '#';
      i = j;
    } else {
      k += text[i++];
    }
  }
  return k;
}

}  // namespace

std::string Expectation::describe() const {
  std::string p = probe->expected();
  switch (when) {
    case When::At:
      return (atTick >= 0 ? "at tick " + std::to_string(atTick) : "at " + fmt(at) + " s") + ": " +
             p;
    case When::AtEnd: return "at the end: " + p;
    case When::Eventually:
      return "eventually" + (until >= 0 ? " within " + fmt(until) + " s" : std::string()) +
             (from > 0 ? " after " + fmt(from) + " s" : std::string()) + ": " + p;
    case When::Always:
    case When::Never:
      return std::string(when == When::Always ? "always" : "never") +
             (from > 0 ? " after " + fmt(from) + " s" : std::string()) +
             (until >= 0 ? " within " + fmt(until) + " s" : std::string()) + ": " + p;
  }
  return p;
}

std::string Expectation::expectedText() const {
  const std::string p = probe->expected();
  switch (when) {
    case When::Never: return "never " + p;
    case When::Eventually:
      return p + " at some tick from " + fmt(from) + " s to " +
             (until >= 0 ? fmt(until) + " s" : std::string("the end"));
    case When::At:
    case When::AtEnd:
    case When::Always: break;
  }
  return p;
}

ScenarioResult runScenario(ScenarioData& d) {
  const auto wallStart = std::chrono::steady_clock::now();
  ScenarioResult result;
  result.name = d.name;
  result.file = d.file;
  for (const auto& m : d.mocks) {
    result.calls[m->label];
    m->instances = 0;
  }
  for (const auto& m : d.mocks) m->log = &result.calls[m->label];

  Agent agent(d.schema, d.paramTable, d.seed);
  ParameterComposer composer(d.paramTable, d.tactics.get());
  Diagnostics ignored;  // checked when the scenario was loaded
  configureScenarioComposer(d, composer, ignored);
  composer.attach(agent);
  agent.setProgram(d.program);
  const Behavior& root = *agent.root();
  for (auto& x : d.expectations) x.probe->bind(root);

  std::vector<const Behavior*> machines, arbitrators;
  forEachNode(root, [&](const Behavior& b, int) {
    if (isStateMachine(b)) machines.push_back(&b);
    if (isArbitrator(b)) arbitrators.push_back(&b);
  });
  std::vector<std::vector<std::string>> stateKeyOf, optionKeyOf;
  for (const Behavior* m : machines) stateKeyOf.push_back(stateKeys(*m));
  for (const Behavior* a : arbitrators) optionKeyOf.push_back(optionKeys(*a));
  result.coverage = d.coverageItems;

  std::unique_ptr<Physics> physics;
  if (!d.physics.empty()) physics = makePhysics(d.physics, d.setup);
  const double dt = physics ? physics->period() : 1.0 / d.rate;

  WorldModel world;
  world.team = 0;
  world.number = d.setup.number;
  world.gameState = GameState::Playing;
  world.timeLeft = 600;
  applyPatch(d.setup.world, world);
  if (world.penalized) world.penaltyRemaining = d.setup.penaltySeconds;
  const int ownAtStart = world.scoreOwn, opponentAtStart = world.scoreOpponent;

  TraceRecorder trace(d.program->nodes().size());
  std::vector<const Behavior*> active;
  std::vector<Tracked> tracked;
  for (const auto& x : d.expectations) tracked.emplace_back().x = &x;
  std::vector<bool> stepDone(d.script.size(), false);

  auto fail = [&](const Expectation& x, const Observation& o, const Tracked* window = nullptr) {
    Failure f;
    f.where = x.where;
    f.expectation = x.describe();
    f.tick = o.tick;
    f.time = o.time;
    f.expected = x.expectedText();
    f.actual = x.probe->actual(o);
    if (window) {
      // The last tick alone may hide what the window held (a kick the wrong way, then a walk).
      std::string earlier;
      for (const auto& [text, at] : window->seen)
        if (kindOf(text) != kindOf(f.actual))
          earlier += (earlier.empty() ? "" : "; ") + text + " at " + fmt(at) + " s";
      if (!earlier.empty()) f.actual += " (the window's last tick; before it: " + earlier + ")";
    }
    std::string path = describeActive(*agent.root());
    f.activePath = path.empty() ? "-" : path;
    f.recent = trace.recent();
    result.failures.push_back(std::move(f));
  };

  Observation o;
  o.agent = &agent;
  o.world = &world;
  o.active = &active;
  o.calls = &result.calls;
  const int ticks = d.ticks;
  for (int tick = 0; tick < ticks; ++tick) {
    const double t = tick * dt;
    trace.time = t;
    if (physics) {
      physics->sense(world);
      world.scoreOwn += ownAtStart;
      world.scoreOpponent += opponentAtStart;
    } else {
      Blackboard& bb = agent.blackboard();
      bb.sync();
      for (std::size_t i = 0; i < d.script.size(); ++i) {
        const ScriptStep& s = d.script[i];
        if (stepDone[i] || !(s.tick >= 0 ? tick >= s.tick : t + kEps >= s.time)) continue;
        stepDone[i] = true;
        const bool wasPenalized = world.penalized;
        applyPatch(s.world, world);
        if (world.penalized && !wasPenalized) world.penaltyRemaining = d.setup.penaltySeconds;
        for (const auto& a : s.blackboard) bb.setValue(a.slot, a.value);
      }
      advanceScriptedWorld(world, t, tick == 0 ? 0 : dt);
    }
    o.cycle = agent.cycle();
    o.status = agent.tick(t, &world, &trace);
    o.tick = tick;
    o.time = t;
    o.scored = world.scoreOwn - ownAtStart;
    o.conceded = world.scoreOpponent - opponentAtStart;
    activePath(*agent.root(), active);
    for (const Behavior* b : active) trace.markReached(b->info().index);
    result.finalStatus = o.status;

    for (std::size_t i = 0; i < machines.size(); ++i)
      if (int k = stateIndexIn(*machines[i], o.cycle); k >= 0)
        result.coverage.reached.insert(stateKeyOf[i][static_cast<std::size_t>(k)]);
    for (std::size_t i = 0; i < arbitrators.size(); ++i)
      if (int k = intentionIndex(*arbitrators[i]); k >= 0)
        result.coverage.reached.insert(optionKeyOf[i][static_cast<std::size_t>(k)]);

    const bool last = tick == ticks - 1;
    for (auto& tr : tracked) {
      if (tr.done) continue;
      const Expectation& x = *tr.x;
      const bool inWindow = t + kEps >= x.from && (x.until < 0 || t <= x.until + kEps);
      const bool lastInWindow = last || (x.until >= 0 && t + dt > x.until + kEps);
      switch (x.when) {
        case When::At:
          if (x.atTick >= 0 ? tick == x.atTick : t + kEps >= x.at) {
            tr.done = true;
            if (!x.probe->holds(o)) fail(x, o);
          }
          break;
        case When::AtEnd:
          if (last) {
            tr.done = true;
            if (!x.probe->holds(o)) fail(x, o);
          }
          break;
        case When::Eventually:
          if (!inWindow) break;
          if (x.probe->holds(o)) {
            tr.done = tr.satisfied = true;
            break;
          }
          if (tr.seen.size() < kSeenKinds) {
            std::string text = x.probe->actual(o);
            if (tr.kinds.insert(kindOf(text)).second) tr.seen.emplace_back(std::move(text), t);
          }
          if (lastInWindow) tr.done = true, fail(x, o, &tr);
          break;
        case When::Always:
        case When::Never:
          if (!inWindow) break;
          if (x.probe->holds(o) != (x.when == When::Always))
            tr.done = true, fail(x, o);
          else if (lastInWindow)
            tr.done = true;
          break;
      }
    }
    // The tick's motion command moves the robot: one simulator step (the next tick senses it).
    if (physics) physics->act(agent.command());
  }
  // Expectations whose moment never came (at 12 s in a 10 s run, a window after the end).
  for (auto& tr : tracked) {
    if (tr.done || tr.x->when == When::Always || tr.x->when == When::Never) continue;
    Failure f;
    f.where = tr.x->where;
    f.expectation = tr.x->describe();
    f.tick = ticks - 1;
    f.time = (ticks - 1) * dt;
    f.expected = tr.x->expectedText();
    f.actual =
        "the run ended first (" + std::to_string(ticks) + " ticks, " + fmt(ticks * dt) + " s)";
    f.activePath = "-";
    f.recent = trace.recent();
    result.failures.push_back(std::move(f));
  }
  for (const NodeInfo* n : d.program->nodes())
    if (n->index < trace.reached().size() && trace.reached()[n->index])
      result.coverage.reached.insert(nodeKey(*n));
  for (const auto& m : d.mocks) m->log = nullptr;
  result.ticks = ticks;
  result.simulated = ticks * dt;
  result.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

}  // namespace libero::testing
