#pragma once
#include <libero/blackboard.hpp>
#include <libero/motion.hpp>
#include <libero/params.hpp>
#include <libero/trace.hpp>
#include <libero/world.hpp>

#include <cstdint>
#include <random>

namespace libero {

// Everything a behaviour may use during one tick of one robot. Made by the engine loop
// (or a test) per robot; nodes never keep pointers to it across ticks.
struct TickContext {
  double time = 0;                 // seconds of the platform clock
  double dt = 0;                   // seconds since the previous tick
  std::uint64_t cycle = 0;         // tick counter of this robot, from 0
  std::mt19937_64* rng = nullptr;  // the run's seeded random source for this robot
  Blackboard* blackboard = nullptr;
  const Parameters* params = nullptr;
  MotionCommand* motion = nullptr;    // what the robot does after this tick
  TraceSink* trace = nullptr;         // null when nobody listens
  const WorldModel* world = nullptr;  // what the robot perceives this cycle (null in pure tests)
  bool wakeUpRequested = false;       // set by yielding nodes (BT.CPP's wake-up signal)

  Blackboard& bb() const { return *blackboard; }
  MotionCommand& command() const { return *motion; }
  void requestWakeUp() { wakeUpRequested = true; }
};

}  // namespace libero
