// TeamBall: the team's ball estimate from the own sighting and the teammates' (world.teamBalls),
// fused by TeamBallFusion and smoothed by an exponential filter.
#include "skill_support.hpp"
#include "team_ball_fusion.hpp"

namespace libero::positioning {

namespace {

class TeamBall final : public SyncSkill {
 public:
  explicit TeamBall(NodeConfig& c)
      : SyncSkill(c),
        ball_(c.output<Vec2>("ball")),
        maxAge_(c.param<double>("teamball.max_age")),
        radius_(c.param<double>("teamball.cluster_radius")),
        alpha_(c.param<double>("teamball.alpha")),
        smoothing_(c.param<double>("teamball.smoothing")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    if (!haveWorld(ctx, info())) return Status::Failure;
    const WorldModel& w = *ctx.world;
    const double maxAge = maxAge_.get(ctx);
    fusion_.clear();
    if (w.ballAge < maxAge) fusion_.add(w.ballField, w.ballRelative.norm());
    for (const auto& o : w.teamBalls)
      if (o.age < maxAge && o.number != w.number) fusion_.add(o.ball, o.distance);
    const TeamBallFusion::Result r = fusion_.fuse(radius_.get(ctx), alpha_.get(ctx));
    if (r.clusterSize == 0) {
      have_ = false;
      return Status::Failure;
    }
    // Smooth small changes; a jump beyond the cluster radius is a new situation, taken as is.
    const double s = smoothing_.get(ctx);
    if (have_ && (r.ball - smoothed_).norm() <= radius_.get(ctx))
      smoothed_ = s * smoothed_ + (1 - s) * r.ball;
    else
      smoothed_ = r.ball;
    have_ = true;
    ball_.set(ctx, smoothed_);
    return Status::Success;
  }

  Output<Vec2> ball_;
  Param<double> maxAge_, radius_, alpha_, smoothing_;
  TeamBallFusion fusion_;
  Vec2 smoothed_{0, 0};
  bool have_ = false;
};

}  // namespace

void registerTeamBall(Registry& r) {
  NodeManifest m;
  m.id = "TeamBall";
  m.category = NodeCategory::Condition;
  m.description =
      "Team ball: largest cluster of the own and the teammates' ball sightings, weighted by "
      "e^(-alpha d), exponentially smoothed; FAILURE when nobody saw the ball recently";
  m.ports = {outputPort("ball", ValueType::Vec2, "the team ball, field frame",
                        std::string("{team_ball}"))};
  m.params = {
      param("teamball.max_age", 2.0, 0.0, 10.0, "s", "sightings older than this are ignored"),
      param("teamball.cluster_radius", 0.5, 0.05, 3.0, "m",
            "sightings within this distance of each other are one cluster"),
      param("teamball.alpha", 0.5, 0.0, 5.0, "1/m",
            "confidence e^(-alpha d) of a sighting made from distance d"),
      param("teamball.smoothing", 0.5, 0.0, 0.99, "",
            "weight of the previous estimate in the exponential filter (0: none)")};
  r.addSkill<TeamBall>(std::move(m));
}

}  // namespace libero::positioning
