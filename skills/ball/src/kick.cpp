// Kick: kicks the ball toward a target under the kick lock.
//
// Deliberate choice: a Kick asked while the ball is not in reach FAILs at once instead of
// approaching by itself. The tree composes ApproachBall -> AlignToKick -> Kick (and sees, traces
// and tunes each phase); a Kick that walked would hide the approach inside the kick.
#include "ball_control.hpp"
#include "ball_skills.hpp"

namespace libero::skills {
namespace {

class Kick final : public Skill {
 public:
  explicit Kick(NodeConfig& c)
      : Skill(c),
        target_(c.input<Vec2>("target")),
        strength_(c.input<double>("strength")),
        lockTime_(c.param<double>("ball.kick_lock_time")),
        release_(c.param<double>("ball.kick_lock_release")),
        reach_(c.param<double>("ball.reach")),
        halfWidth_(c.param<double>("ball.kick_half_width")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status onStart(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    if (!b.known || !b.own || !ballInFront(b, reach_.get(ctx), halfWidth_.get(ctx))) {
      ctx.command().stop();
      return Status::Failure;  // out of reach: approach first
    }
    lock_.start(ctx.time, angleOf(target_.get(ctx) - b.field),
                std::clamp(strength_.get(ctx), 0.0, 1.0));
    return lock_.update(ctx.time, b.distance(), lockTime_.get(ctx), release_.get(ctx),
                        ctx.command());
  }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    return lock_.update(ctx.time, w.ballRelative.norm(), lockTime_.get(ctx), release_.get(ctx),
                        ctx.command());
  }
  void onHalted(TickContext& ctx) override {
    lock_.cancel();
    stopIfUncommanded(ctx);
  }

  Input<Vec2> target_;
  Input<double> strength_;
  Param<double> lockTime_, release_, reach_, halfWidth_, knownAge_;
  KickLock lock_;
};

}  // namespace

void registerKick(Registry& r) {
  NodeManifest m;
  m.id = "Kick";
  m.category = NodeCategory::Action;
  m.description =
      "Kicks toward the target; the kick is enforced for ball.kick_lock_time (RUNNING) unless the "
      "ball gets "
      "farther than ball.kick_lock_release, then SUCCESS; FAILURE at once when the ball is not in "
      "reach";
  m.ports = {
      inputPort("target", ValueType::Vec2, "kick target, field frame", std::string("4.5;0")),
      inputPort("strength", ValueType::Double, "0..1 of the strongest kick", std::string("1.0"))};
  m.params = {kickLockTimeParam(), kickLockReleaseParam(), ballReachParam(),
              ballKickHalfWidthParam(), ballKnownAgeParam()};
  r.addSkill<Kick>(m);
}

}  // namespace libero::skills
