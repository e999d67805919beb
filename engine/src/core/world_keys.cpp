#include <libero/world_keys.hpp>

#include <cmath>

namespace libero {

WorldSlots declareWorldKeys(BlackboardSchema& s) {
  auto d = [&](const char* key, ValueType t) { return s.declare(key, t, Scope::World); };
  WorldSlots w{};
  w.time = d("time", ValueType::Double);
  w.selfPose = d("self_pose", ValueType::Pose2);
  w.selfX = d("self_x", ValueType::Double);
  w.selfY = d("self_y", ValueType::Double);
  w.selfTheta = d("self_theta", ValueType::Double);
  w.selfStd = d("self_std", ValueType::Double);
  w.fallen = d("fallen", ValueType::Bool);
  w.penalized = d("penalized", ValueType::Bool);
  w.penaltyRemaining = d("penalty_remaining", ValueType::Double);
  w.ballSeen = d("ball_seen", ValueType::Bool);
  w.ballAge = d("ball_age", ValueType::Double);
  w.ballKnown = d("ball_known", ValueType::Bool);
  w.ballPos = d("ball_pos", ValueType::Vec2);
  w.ballX = d("ball_x", ValueType::Double);
  w.ballY = d("ball_y", ValueType::Double);
  w.ballRel = d("ball_rel", ValueType::Vec2);
  w.ballDistance = d("ball_distance", ValueType::Double);
  w.ballAngle = d("ball_angle", ValueType::Double);
  w.gameState = d("game_state", ValueType::String);
  w.playing = d("playing", ValueType::Bool);
  w.kickoffOwn = d("kickoff_own", ValueType::Bool);
  w.scoreOwn = d("score_own", ValueType::Int);
  w.scoreOpponent = d("score_opponent", ValueType::Int);
  w.scoreDiff = d("score_diff", ValueType::Int);
  w.timeLeft = d("time_left", ValueType::Double);
  w.half = d("half", ValueType::Int);
  w.teammatesActive = d("teammates_active", ValueType::Int);
  w.opponentsSeen = d("opponents_seen", ValueType::Int);
  w.number = d("number", ValueType::Int);
  return w;
}

void writeWorld(Blackboard& bb, const WorldSlots& w, const WorldModel& m) {
  bb.set(w.time, m.time);
  bb.set(w.selfPose, m.self);
  bb.set(w.selfX, m.self.x);
  bb.set(w.selfY, m.self.y);
  bb.set(w.selfTheta, m.self.theta);
  bb.set(w.selfStd, m.selfStd);
  bb.set(w.fallen, m.fallen);
  bb.set(w.penalized, m.penalized);
  bb.set(w.penaltyRemaining, m.penaltyRemaining);
  bb.set(w.ballSeen, m.ballSeen);
  bb.set(w.ballAge, m.ballAge);
  bb.set(w.ballKnown, m.ballAge < kBallKnownAge);
  bb.set(w.ballPos, m.ballField);
  bb.set(w.ballX, m.ballField.x());
  bb.set(w.ballY, m.ballField.y());
  bb.set(w.ballRel, m.ballRelative);
  bb.set(w.ballDistance, m.ballRelative.norm());
  bb.set(w.ballAngle, std::atan2(m.ballRelative.y(), m.ballRelative.x()));
  // game_state is a short constant string: assignment reuses the slot's capacity.
  std::string_view gs = toString(m.gameState);
  if (const std::string* cur = bb.get<std::string>(w.gameState); !cur || *cur != gs)
    bb.set(w.gameState, std::string(gs));
  bb.set(w.playing, m.gameState == GameState::Playing && !m.penalized);
  bb.set(w.kickoffOwn, m.kickoffOwn);
  bb.set(w.scoreOwn, std::int64_t{m.scoreOwn});
  bb.set(w.scoreOpponent, std::int64_t{m.scoreOpponent});
  bb.set(w.scoreDiff, std::int64_t{m.scoreOwn - m.scoreOpponent});
  bb.set(w.timeLeft, m.timeLeft);
  bb.set(w.half, std::int64_t{m.half});
  std::int64_t active = 0;
  for (const auto& t : m.teammates) active += t.age < 2.0;
  bb.set(w.teammatesActive, active);
  bb.set(w.opponentsSeen, static_cast<std::int64_t>(m.opponents.size()));
  bb.set(w.number, std::int64_t{m.number});
}

}  // namespace libero
