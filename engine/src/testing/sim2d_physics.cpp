// The "sim2d" physics of scenarios: a micro-match on the embedded simulator from the
// scenario's initial situation. Built into libero_scenario_sim2d (not the engine library, which
// does not depend on a platform); registerSim2dPhysics() makes it available.
#include <sim2d/adapter.hpp>
#include <sim2d/sim.hpp>

#include "testing/physics_setup.hpp"

#include <cmath>

namespace libero::testing {

namespace {

constexpr double kForever = 1e9;  // seconds: a robot penalized for this long is off the field

sim2d::GameState toSim(GameState g) {
  switch (g) {
    case GameState::Initial: return sim2d::GameState::Initial;
    case GameState::Ready: return sim2d::GameState::Ready;
    case GameState::Set: return sim2d::GameState::Set;
    case GameState::Playing: return sim2d::GameState::Playing;
    case GameState::Finished: return sim2d::GameState::Finished;
  }
  return sim2d::GameState::Playing;
}

sim2d::SimConfig configFor(const PhysicsSetup& s) {
  sim2d::SimConfig c;
  const int mates = s.world.teammates ? static_cast<int>(s.world.teammates->size()) : 0;
  const int opponents = s.world.opponents ? static_cast<int>(s.world.opponents->size()) : 0;
  c.robots = {std::min(sim2d::kMaxRobotsPerTeam, std::max(s.number, mates + 1)),
              std::min(sim2d::kMaxRobotsPerTeam, std::max(1, opponents))};
  if (s.world.timeLeft) c.game.halfDuration = std::max(1.0, *s.world.timeLeft);
  c.game.penaltyDuration = s.penaltySeconds;
  return c;
}

class Sim2dPhysics final : public Physics {
 public:
  explicit Sim2dPhysics(const PhysicsSetup& s)
      : sim_(configFor(s), s.seed), number_(s.number), others_(s.others) {
    const WorldPatch& w = s.world;
    const int size0 = sim_.teamSize(0), size1 = sim_.teamSize(1);
    // Team 0: the tested robot and its teammates in the order listed (numbers other than its own).
    std::vector<bool> placed0(static_cast<std::size_t>(size0), false);
    sim_.placeRobot(0, number_ - 1, w.self.value_or(Pose2{}));
    placed0[static_cast<std::size_t>(number_ - 1)] = true;
    if (w.teammates) {
      int next = 0;
      for (const auto& p : *w.teammates) {
        while (placed0[static_cast<std::size_t>(next)]) ++next;
        sim_.placeRobot(0, next, p);
        placed0[static_cast<std::size_t>(next)] = true;
      }
    }
    const int opponents = w.opponents ? static_cast<int>(w.opponents->size()) : 0;
    for (int i = 0; i < opponents; ++i)
      sim_.placeRobot(1, i, (*w.opponents)[static_cast<std::size_t>(i)]);
    sim_.placeBall(w.ball.value_or(Vec2{0, 0}), w.ballVelocity.value_or(Vec2{0, 0}));
    sim_.setGameState(toSim(w.gameState.value_or(GameState::Playing)));
    // Robots the sizes need but the scenario does not place are taken off the field.
    for (int i = 0; i < size0; ++i)
      if (!placed0[static_cast<std::size_t>(i)]) sim_.penalize(0, i, kForever);
    for (int i = opponents; i < size1; ++i) sim_.penalize(1, i, kForever);
    if (w.penalized.value_or(false)) sim_.penalize(0, number_ - 1, s.penaltySeconds);
    if (w.fallen.value_or(false)) sim_.knockDown(0, number_ - 1);
    // One step so that every robot has perceived the situation before the first tick.
    sim_.step();
  }

  double period() const override { return sim_.dt(); }

  void sense(WorldModel& out) override {
    sim2d::toWorldModel(sim_, 0, number_, out, &filter_);
    // The simulator perceives once when it is made, with every robot at its default pose and
    // the ball at the centre, before the scenario places them. A sighting as old as the
    // simulator is from then, not from the scenario's situation: the ball was never seen.
    if (out.ballAge >= sim_.state().time - 1e-9) out.ballAge = 1e9;
  }

  void act(const MotionCommand& command) override {
    sim_.setCommand(0, number_ - 1, command);
    if (others_ == Others::Simple) moveOthers();
    sim_.step();
  }

 private:
  // `simple` robots walk to the ball and kick it toward the goal their team attacks.
  void moveOthers() {
    const auto& st = sim_.state();
    const Vec2 ball = st.ball.position;
    const double half = sim_.config().field.length / 2;
    for (int team = 0; team < 2; ++team)
      for (int i = 0; i < sim_.teamSize(team); ++i) {
        if (team == 0 && i == number_ - 1) continue;
        const sim2d::RobotState& r = st.robot(team, i);
        if (r.penalized) continue;
        const Vec2 goal{team == 0 ? half : -half, 0};
        const double aim = std::atan2(goal.y() - ball.y(), goal.x() - ball.x());
        MotionCommand c;
        if ((ball - r.pose.position()).norm() < 0.3)
          c.kick(aim, 0.8);
        else
          c.walkTo({ball.x() - 0.2 * std::cos(aim), ball.y() - 0.2 * std::sin(aim), aim});
        sim_.setCommand(team, i, c);
      }
  }

  sim2d::Sim sim_;
  int number_;
  Others others_;
  sim2d::BallVelocityFilter filter_;
};

}  // namespace

void registerSim2dPhysics() {
  registerPhysics("sim2d", [](const PhysicsSetup& s) -> std::unique_ptr<Physics> {
    return std::make_unique<Sim2dPhysics>(s);
  });
}

}  // namespace libero::testing
