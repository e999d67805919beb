#pragma once
// Geometry shared by the soccer skills: angle wrapping, frame changes, the world check.
// Field frame from the robot's own side: +x toward the opponent goal (docs/world.md).
#include <libero/behavior.hpp>
#include <libero/context.hpp>
#include <libero/node.hpp>
#include <libero/world.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace libero::skills {

inline constexpr double kPi = std::numbers::pi;

// Angle wrapped into [-pi, pi].
inline double wrapAngle(double a) { return std::remainder(a, 2 * kPi); }
inline double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }
inline Vec2 unitVector(double angle) { return {std::cos(angle), std::sin(angle)}; }
inline double clampAbs(double v, double limit) { return std::clamp(v, -limit, limit); }

// A field-frame direction (not a point) seen in the robot frame.
inline Vec2 rotateToRobot(const Pose2& self, const Vec2& fieldVector) {
  const double c = std::cos(self.theta), s = std::sin(self.theta);
  return {c * fieldVector.x() + s * fieldVector.y(), -s * fieldVector.x() + c * fieldVector.y()};
}
// A field-frame point seen from the robot.
inline Vec2 toRobotFrame(const Pose2& self, const Vec2& fieldPoint) {
  return rotateToRobot(self, fieldPoint - self.position());
}

// The world model, or an exception that fails the node with a clear message (the skill
// base classes turn it into FAILURE plus an error report). Only the error path allocates.
inline const WorldModel& requireWorld(const TickContext& ctx, const NodeInfo& node) {
  if (ctx.world == nullptr)
    throw std::runtime_error("no world model: " + node.path() +
                             " reads TickContext::world, which is null (run it on a platform, "
                             "or set ctx.world in a test)");
  return *ctx.world;
}

// What a halted walking skill does: stop the robot, unless another node has already commanded
// the body this tick (the engine clears the command before every tick). A guard such as
// CheckAndStandUp ticks first and its GetUp must survive the halt of the walk it preempts.
inline void stopIfUncommanded(TickContext& ctx) {
  if (ctx.command().body == MotionCommand::Body::None) ctx.command().stop();
}

// Inside the opponent's penalty area (field frame).
inline bool inOpponentPenaltyArea(const WorldModel& w, const Vec2& p) {
  return p.x() >= w.fieldLength / 2 - w.penaltyAreaLength && p.x() <= w.fieldLength / 2 &&
         std::abs(p.y()) <= w.penaltyAreaWidth / 2;
}

}  // namespace libero::skills
