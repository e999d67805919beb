#pragma once
// A positioning skill in a one-node tree, ticked against a hand-made or simulated WorldModel.
#include <libero/world_keys.hpp>

#include "skill_support.hpp"
#include "support/fixtures.hpp"

#include <stdexcept>
#include <string>

namespace positioning_test {

using namespace libero;

struct Rig {
  test::Fixture f;
  WorldModel world;
  WorldSlots slots;

  // `node` is the XML of the single skill, e.g. `<DefenderPosition/>`.
  explicit Rig(const std::string& node) {
    positioning::registerPositioningSkills(f.registry);
    slots = declareWorldKeys(f.schema);
    const std::string xml =
        R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + node + "</BehaviorTree></root>";
    if (!f.load(xml)) throw std::runtime_error("rig did not load: " + f.diag.str());
    f.ctx.world = &world;
  }
  Status tick() {
    f.ctx.time = world.time;
    writeWorld(*f.blackboard, slots, world);
    return f.tick();
  }
  void setParam(const std::string& name, double v) {
    const ParamId id = f.params.find(name);
    if (id == kNoParam) throw std::runtime_error("no parameter " + name);
    f.values.set(id, Value(v));
  }
  template <class T>
  T out(const std::string& key) const {
    const SlotId s = f.schema.find(key);
    if (s == kNoSlot) throw std::runtime_error("no key " + key);
    const T* v = f.blackboard->get<T>(s);
    if (!v) throw std::runtime_error("key never written: " + key);
    return *v;
  }
};

inline PerceivedRobot robotAt(int number, double x, double y, bool teammate) {
  PerceivedRobot r;
  r.number = number;
  r.pose = Pose2{x, y, 0};
  r.teammate = teammate;
  return r;
}

inline void seeBall(WorldModel& w, const Vec2& ball) {
  w.ballSeen = true;
  w.ballAge = 0;
  w.ballField = ball;
  const Vec2 d = ball - w.self.position();
  const double c = std::cos(w.self.theta), s = std::sin(w.self.theta);
  w.ballRelative = {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

}  // namespace positioning_test
