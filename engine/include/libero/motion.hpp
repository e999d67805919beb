#pragma once
#include <libero/types.hpp>

#include <cstdint>

namespace libero {

// Special motions a platform executes on its own, outside walking.
enum class SpecialMotion : std::uint8_t {
  None,
  Stand,
  GetUp,
  GoalkeeperBlockLeft,
  GoalkeeperBlockRight,
  GoalkeeperBlockCentre
};
enum class Foot : std::uint8_t { Auto, Left, Right };

// What the robot is told to do this cycle. Skills fill it through the motion interface of the
// tick context; the platform executes it after the tick. Body and head are independent, as in
// NUbots' general trick and head trick: a walk and a head motion can be commanded together.
struct MotionCommand {
  enum class Body : std::uint8_t { None, Velocity, WalkTo, Kick, Special };
  Body body = Body::None;
  Vec2 velocity{0, 0};       // Velocity: m/s in the robot frame (x forward, y left)
  double turnRate = 0;       // Velocity: rad/s
  Pose2 walkTarget;          // WalkTo: field frame
  double kickDirection = 0;  // Kick: radians in the field frame
  double kickStrength = 0;   // Kick: 0..1 of the platform's strongest kick
  Foot kickFoot = Foot::Auto;
  SpecialMotion special = SpecialMotion::None;

  bool headSet = false;
  double headYaw = 0, headPitch = 0;  // radians relative to the body

  void clear() { *this = MotionCommand{}; }
  void setVelocity(double vx, double vy, double omega) {
    body = Body::Velocity;
    velocity = {vx, vy};
    turnRate = omega;
  }
  void walkTo(const Pose2& target) {
    body = Body::WalkTo;
    walkTarget = target;
  }
  void kick(double direction, double strength, Foot foot = Foot::Auto) {
    body = Body::Kick;
    kickDirection = direction;
    kickStrength = strength;
    kickFoot = foot;
  }
  void specialMotion(SpecialMotion m) {
    body = Body::Special;
    special = m;
  }
  void stop() { setVelocity(0, 0, 0); }
  void head(double yaw, double pitch) {
    headSet = true;
    headYaw = yaw;
    headPitch = pitch;
  }
};

}  // namespace libero
