// ReactiveWalk: the Bembelbots potential-field walk. The target attracts, perceived robots and
// goal posts repel with a force that grows as they get closer, and the summed direction is
// low-pass filtered so the walk does not jitter.
#include <libero_skills/walk_control.hpp>

#include "motion_skills.hpp"

#include <array>

namespace libero::skills {
namespace {

constexpr double kContact = 0.3;  // m, centre distance at which two robots (r = 0.15 m) touch

class ReactiveWalk final : public Skill {
 public:
  explicit ReactiveWalk(NodeConfig& c)
      : Skill(c),
        target_(c.input<Vec2>("target")),
        maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        posTol_(c.param<double>("walk.position_tolerance")),
        radius_(c.param<double>("walk.repel_radius")),
        gain_(c.param<double>("walk.repel_gain")),
        smoothing_(c.param<double>("walk.smoothing")),
        memoryTime_(c.param<double>("walk.obstacle_memory")) {}

 private:
  Status onStart(TickContext& ctx) override {
    filtered_ = Vec2::Zero();
    count_ = 0;
    return onRunning(ctx);
  }

  // Obstacle memory (Bembelbots: kept for 3 s, merged when close). The camera sees only ahead;
  // a robot that turns aside to pass an obstacle would otherwise forget it and turn back into
  // it. Fixed capacity: no allocation; when full, the oldest entry is replaced.
  struct Remembered {
    Vec2 position{0, 0};
    double time = 0;
  };
  void remember(const Vec2& p, double now) {
    for (std::size_t i = 0; i < count_; ++i)
      if ((memory_[i].position - p).norm() < kMergeDistance) {
        memory_[i] = {p, now};
        return;
      }
    if (count_ < memory_.size()) {
      memory_[count_++] = {p, now};
      return;
    }
    std::size_t oldest = 0;
    for (std::size_t i = 1; i < count_; ++i)
      if (memory_[i].time < memory_[oldest].time) oldest = i;
    memory_[oldest] = {p, now};
  }
  void forget(double now, double keep) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < count_; ++i)
      if (now - memory_[i].time <= keep) memory_[j++] = memory_[i];
    count_ = j;
  }

  // Repulsion of one obstacle at `p`: radial, magnitude gain * (R - d) / (d - contact) (zero
  // at R, unbounded toward contact; contact = two robot radii), plus an equal sideways part for
  // obstacles ahead, so that an obstacle straight on the line to the target is passed on one side
  // instead of cancelling the attraction (a potential field's local minimum).
  Vec2 repulsion(const Vec2& self, const Vec2& p, const Vec2& towardTarget, double R,
                 double gain) const {
    const Vec2 away = self - p;
    const double d = std::max(away.norm(), 0.05);
    if (d >= R) return Vec2::Zero();
    const Vec2 radial = away / d;
    const double magnitude = gain * (R - d) / std::max(d - kContact, 0.05);
    Vec2 force = radial * magnitude;
    if (radial.dot(towardTarget) < 0) {    // the obstacle is between us and the target
      Vec2 side(-radial.y(), radial.x());  // pass it on the side the target is on (left on a tie)
      if (side.dot(towardTarget) < 0) side = -side;
      force += side * magnitude;
    }
    return force;
  }

  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const Vec2 self = w.self.position();
    const Vec2 toTarget = target_.get(ctx) - self;
    const double dist = toTarget.norm();
    if (dist <= posTol_.get(ctx)) {
      ctx.command().stop();
      return Status::Success;
    }
    const Vec2 attract = toTarget / dist;
    const double R = radius_.get(ctx), gain = gain_.get(ctx);
    Vec2 force = attract;
    for (const PerceivedRobot& r : w.teammates)
      if (r.number != w.number) remember(r.pose.position(), ctx.time - r.age);
    for (const PerceivedRobot& r : w.opponents) remember(r.pose.position(), ctx.time - r.age);
    forget(ctx.time, memoryTime_.get(ctx));
    for (std::size_t i = 0; i < count_; ++i)
      force += repulsion(self, memory_[i].position, attract, R, gain);
    const double postX = w.fieldLength / 2, postY = w.goalWidth / 2;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        force += repulsion(self, Vec2(sx * postX, sy * postY), attract, R, gain);

    // Low-pass filter of the direction with time constant `walk.smoothing`.
    const double tau = smoothing_.get(ctx);
    const double a =
        (filtered_.isZero() || tau <= 0 || ctx.dt <= 0) ? 1.0 : 1.0 - std::exp(-ctx.dt / tau);
    filtered_ += a * (force - filtered_);
    const Vec2 dir = filtered_.norm() > 1e-9 ? Vec2(filtered_ / filtered_.norm()) : attract;

    // Face the walking direction and walk along it (omnidirectional while turning).
    const double speed = std::min(maxSpeed_.get(ctx), 1.5 * dist);
    const Vec2 local = rotateToRobot(w.self, dir) * speed;
    const double omega = clampAbs(2.0 * wrapAngle(angleOf(dir) - w.self.theta), maxTurn_.get(ctx));
    ctx.command().setVelocity(local.x(), local.y(), omega);
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }

  Input<Vec2> target_;
  static constexpr double kMergeDistance = 0.3;  // m: sightings this close are one obstacle

  Param<double> maxSpeed_, maxTurn_, posTol_, radius_, gain_, smoothing_, memoryTime_;
  Vec2 filtered_ = Vec2::Zero();
  std::array<Remembered, 16> memory_{};
  std::size_t count_ = 0;
};

}  // namespace

void registerReactiveWalk(Registry& r) {
  NodeManifest m;
  m.id = "ReactiveWalk";
  m.category = NodeCategory::Action;
  m.description =
      "Walks to a point around perceived robots and goal posts (potential field, smoothed "
      "direction); "
      "SUCCESS at the target";
  m.ports = {inputPort("target", ValueType::Vec2, "point to reach, field frame (x;y)")};
  m.params = {walkMaxSpeedParam(),
              walkMaxTurnParam(),
              positionToleranceParam(),
              param("walk.repel_radius", 0.8, 0.2, 3.0, "m",
                    "obstacles closer than this repel (centre distance)"),
              param("walk.repel_gain", 0.5, 0.0, 5.0, "",
                    "repulsion strength: force gain*(R-d)/(d-0.3) against an attraction of 1"),
              param("walk.smoothing", 0.3, 0.0, 3.0, "s",
                    "time constant of the direction low-pass filter (0: none)"),
              param("walk.obstacle_memory", 3.0, 0.0, 10.0, "s",
                    "a robot seen is avoided this long after")};
  r.addSkill<ReactiveWalk>(m);
}

}  // namespace libero::skills
