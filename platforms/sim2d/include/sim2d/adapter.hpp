#pragma once
// sim2d seen through Libero's platform types: what one robot perceives as a WorldModel, and
// the ground truth as a FieldView. The sim2d platform plugin is built from these; skill tests
// use them to run skills on the simulator without loading plugins.
#include <libero/platform.hpp>
#include <libero/world.hpp>
#include <sim2d/sim.hpp>

namespace libero::sim2d {

// Estimates the ball velocity per robot from its own sightings (an exponential filter), so
// that the WorldModel carries one as a real robot's ball filter would.
class BallVelocityFilter {
 public:
  Vec2 update(bool seen, const Vec2& ballField, double time);

 private:
  bool has_ = false;
  Vec2 last_{0, 0}, velocity_{0, 0};
  double lastTime_ = 0;
};

// number is 1-based, as on the field.
void toWorldModel(const Sim& sim, int team, int number, WorldModel& out,
                  BallVelocityFilter* filter = nullptr);
void toFieldView(const Sim& sim, FieldView& out);
libero::GameState toGameState(GameState s);

}  // namespace libero::sim2d
