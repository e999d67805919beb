// sim2d step cost and full-match time, 5 v 5, with a trivial behaviour: every robot walks
// behind the ball (as it perceives it) and kicks toward the opponent goal.
#include <benchmark/benchmark.h>

#include <sim2d/sim.hpp>

#include <cmath>

namespace {

using namespace libero;
using namespace libero::sim2d;

MotionCommand trivialBehaviour(const Sim& sim, int team, int robot) {
  const Perception& p = sim.perception(team, robot);
  MotionCommand c;
  if (p.fallen) {
    c.specialMotion(SpecialMotion::GetUp);
    return c;
  }
  if (p.game == GameState::Ready) {
    c.walkTo(sim.kickoffPose(team, robot, p.kickoffTeam));
    return c;
  }
  if (p.game != GameState::Playing) return c;
  if (!std::isfinite(p.ballAge) || p.ballAge > 2.0) {
    c.setVelocity(0, 0, 0.8);
    c.head(0.8 * std::sin(p.time * 2), 0.3);
    return c;
  }
  const Vec2 ball = p.lastBallField;
  const Vec2 goal(attackSign(team) * sim.field().halfLength(), 0);
  const double dir = std::atan2(goal.y() - ball.y(), goal.x() - ball.x());
  const Vec2 behind = ball - 0.22 * Vec2(std::cos(dir), std::sin(dir));
  if ((behind - p.pose.position()).norm() < 0.08 && std::abs(wrapAngle(p.pose.theta - dir)) < 0.3) {
    c.kick(dir, 1.0);
  } else {
    c.walkTo({behind.x(), behind.y(), dir});
  }
  c.head(std::atan2(p.lastBallRelative.y(), p.lastBallRelative.x()), 0.3);
  return c;
}

void commandAll(Sim& sim) {
  for (int t = 0; t < 2; ++t) {
    for (int r = 0; r < sim.teamSize(t); ++r) sim.setCommand(t, r, trivialBehaviour(sim, t, r));
  }
}

SimConfig playingConfig() {
  SimConfig c;
  c.game.startInKickoffPositions = true;
  return c;
}

// One step of 10 robots including perception, plus the trivial behaviour's commands.
void BM_Sim2dStep5v5(benchmark::State& state) {
  const bool withBehaviour = state.range(0) != 0;
  Sim sim(playingConfig(), 1);
  sim.setGameState(GameState::Playing);
  for (auto _ : state) {
    if (withBehaviour) commandAll(sim);
    sim.step();
    if (sim.gameState() == GameState::Finished) {
      state.PauseTiming();
      sim = Sim(playingConfig(), sim.state().step);
      sim.setGameState(GameState::Playing);
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(sim.stateHash());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(withBehaviour ? "with trivial behaviour" : "step only");
}
BENCHMARK(BM_Sim2dStep5v5)->Arg(1)->Arg(0);

// 36,000 steps (2 x 10 min at 30 Hz of sim time) from construction, as one iteration.
void BM_Sim2dMatch36k(benchmark::State& state) {
  std::uint64_t seed = 1;
  int goals = 0;
  for (auto _ : state) {
    Sim sim(SimConfig{}, seed++);
    for (int i = 0; i < 36000; ++i) {
      commandAll(sim);
      sim.step();
    }
    goals = sim.state().score[0] + sim.state().score[1];
    benchmark::DoNotOptimize(sim.stateHash());
  }
  state.counters["goals"] = goals;
  state.counters["ns_per_step"] =
      benchmark::Counter(36000.0 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Sim2dMatch36k)->Unit(benchmark::kMillisecond)->Iterations(3);

// A whole match until Finished: two 600 s halves of playing time plus Initial, Ready and Set.
void BM_Sim2dFullMatch(benchmark::State& state) {
  std::uint64_t seed = 100;
  double steps = 0, goals = 0;
  for (auto _ : state) {
    Sim sim(SimConfig{}, seed++);
    while (sim.gameState() != GameState::Finished) {
      commandAll(sim);
      sim.step();
    }
    steps = static_cast<double>(sim.state().step);
    goals = sim.state().score[0] + sim.state().score[1];
  }
  state.counters["steps"] = steps;
  state.counters["goals"] = goals;
}
BENCHMARK(BM_Sim2dFullMatch)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
