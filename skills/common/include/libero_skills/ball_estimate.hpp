#pragma once
// Which ball estimate a skill acts on: the robot's own sighting while it is younger than
// `ball.known_age`, else the freshest teammate sighting (Inha-United: a robot that does not
// see the ball uses the team's), else none.
#include <libero_skills/geometry.hpp>

namespace libero::skills {

struct BallEstimate {
  bool known = false;
  bool own = false;     // from this robot's own sighting
  Vec2 field{0, 0};     // field frame
  Vec2 relative{0, 0};  // robot frame
  double distance() const { return relative.norm(); }
};

inline BallEstimate estimateBall(const WorldModel& w, double knownAge) {
  BallEstimate b;
  if (w.ballAge < knownAge) {
    b.known = b.own = true;
    b.field = w.ballField;
    b.relative = w.ballRelative;
    return b;
  }
  const TeamBallObservation* best = nullptr;
  for (const TeamBallObservation& t : w.teamBalls)
    if (t.age < knownAge && (best == nullptr || t.age < best->age)) best = &t;
  if (best != nullptr) {
    b.known = true;
    b.field = best->ball;
    b.relative = toRobotFrame(w.self, best->ball);
  }
  return b;
}

}  // namespace libero::skills
