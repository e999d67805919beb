#include <sim2d/adapter.hpp>

#include <cmath>

namespace libero::sim2d {

libero::GameState toGameState(GameState s) {
  switch (s) {
    case GameState::Initial: return libero::GameState::Initial;
    case GameState::Ready: return libero::GameState::Ready;
    case GameState::Set: return libero::GameState::Set;
    case GameState::Playing: return libero::GameState::Playing;
    case GameState::Finished: return libero::GameState::Finished;
  }
  return libero::GameState::Initial;
}

Vec2 BallVelocityFilter::update(bool seen, const Vec2& ball, double time) {
  if (!seen) return velocity_;
  if (has_ && time > lastTime_) {
    Vec2 measured = (ball - last_) / (time - lastTime_);
    velocity_ = 0.7 * velocity_ + 0.3 * measured;  // measurement noise dominates at 30 Hz
  }
  has_ = true;
  last_ = ball;
  lastTime_ = time;
  return velocity_;
}

void toWorldModel(const Sim& sim, int team, int number, WorldModel& w, BallVelocityFilter* filter) {
  const Perception& p = sim.perception(team, number - 1);
  const FieldConfig& f = sim.config().field;
  w.time = p.time;
  w.team = team;
  w.number = number;
  w.self = p.pose;
  w.selfStd = p.poseStdXY;
  w.fallen = p.fallen;
  w.penalized = p.penalized;
  w.penaltyRemaining = p.penaltyRemaining;
  w.ballSeen = p.ballSeen;
  w.ballAge = std::isfinite(p.ballAge) ? p.ballAge : 1e9;
  w.ballField = p.ballSeen ? p.ballField : p.lastBallField;
  w.ballRelative = p.ballSeen ? p.ballRelative : p.lastBallRelative;
  w.ballVelocity = filter ? filter->update(p.ballSeen, p.ballField, p.time) : Vec2(0, 0);
  w.teammates.clear();
  w.opponents.clear();
  for (const auto& r : p.robots) {
    libero::PerceivedRobot o;
    o.number = r.number + 1;
    o.pose = r.pose;
    o.teammate = r.teammate;
    o.fallen = r.fallen;
    o.age = 0;
    (r.teammate ? w.teammates : w.opponents).push_back(o);
  }
  w.gameState = toGameState(p.game);
  w.kickoffOwn = p.ownKickoff;
  w.scoreOwn = p.scoreOwn;
  w.scoreOpponent = p.scoreOpponent;
  w.timeLeft = p.halfTimeLeft;
  w.half = p.half;
  w.fieldLength = f.length;
  w.fieldWidth = f.width;
  w.goalWidth = f.goalWidth;
  w.penaltyAreaLength = f.penaltyAreaLength;
  w.penaltyAreaWidth = f.penaltyAreaWidth;
  // Team 1 attacks -x in the simulator; every robot sees the field from its own side, so that
  // one strategy plays for both teams: +x is always toward the opponent goal.
  if (team == 1) {
    auto flip = [](Pose2& q) {
      q.x = -q.x;
      q.y = -q.y;
      q.theta = std::remainder(q.theta + M_PI, 2 * M_PI);
    };
    flip(w.self);
    w.ballField = -w.ballField;
    w.ballVelocity = -w.ballVelocity;
    for (auto& r : w.teammates) flip(r.pose);
    for (auto& r : w.opponents) flip(r.pose);
  }
  w.messages.clear();
  for (const auto& m : sim.receive(team, number - 1)) w.messages.push_back(m.bytes);
}

void toFieldView(const Sim& sim, FieldView& v) {
  const WorldState& s = sim.state();
  const FieldConfig& f = sim.config().field;
  v.time = s.time;
  v.gameState = toGameState(s.game);
  v.half = s.half;
  v.score[0] = s.score[0];
  v.score[1] = s.score[1];
  v.timeLeft = s.halfTimeLeft;
  v.ball = s.ball.position;
  v.ballVelocity = s.ball.velocity;
  v.robots.resize(s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotState& r = s.robots[i];
    v.robots[i] = {r.team, r.number + 1, r.pose, r.fallen, r.penalized};
  }
  v.events.clear();
  for (const auto& e : s.events) {
    using K = FieldView::Event::Kind;
    switch (e.type) {
      case EventType::Goal: v.events.push_back({K::Goal, e.team, 0}); break;
      case EventType::Kick: v.events.push_back({K::Kick, e.team, e.robot + 1}); break;
      case EventType::Fall: v.events.push_back({K::Fall, e.team, e.robot + 1}); break;
      case EventType::Penalty: v.events.push_back({K::Penalty, e.team, e.robot + 1}); break;
      case EventType::OutOfField: v.events.push_back({K::BallOut, e.team, 0}); break;
      default: break;
    }
  }
  v.fieldLength = f.length;
  v.fieldWidth = f.width;
  v.goalWidth = f.goalWidth;
  v.penaltyAreaLength = f.penaltyAreaLength;
  v.penaltyAreaWidth = f.penaltyAreaWidth;
  v.centreCircleRadius = f.centreCircleRadius;
}

}  // namespace libero::sim2d
