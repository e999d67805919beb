// SelectPassTarget: Inha-United's defender pass decision. Each teammate (not itself, not fallen,
// recently seen) is scored by the grid utility of the cells around it, with the lane from the
// ball as the occlusion line, plus a bonus for a forward receiver and a cost for a long pass.
// SUCCESS with the best target and receiver only if that score reaches pass.min_utility.
#include "skill_support.hpp"
#include "utility_params.hpp"

namespace libero::positioning {

namespace {

class SelectPassTarget final : public SyncSkill {
 public:
  explicit SelectPassTarget(NodeConfig& c)
      : SyncSkill(c),
        ball_(c.input<Vec2>("ball")),
        target_(c.output<Vec2>("target")),
        receiver_(c.output<std::int64_t>("receiver")),
        utilityOut_(c.output<double>("utility")),
        utility_(c),
        minUtility_(c.param<double>("pass.min_utility")),
        minDistance_(c.param<double>("pass.min_distance")),
        maxDistance_(c.param<double>("pass.max_distance")),
        searchRadius_(c.param<double>("pass.search_radius")),
        wForward_(c.param<double>("pass.w_forward")),
        wDistance_(c.param<double>("pass.w_distance")),
        maxAge_(c.param<double>("pass.max_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    if (!haveWorld(ctx, info())) return Status::Failure;
    const WorldModel& w = *ctx.world;
    const Vec2 ball = ball_.getOr(ctx, w.ballField);
    field_.prepare(w, ball, utility_.weights(ctx));
    const double step = utility_.step.get(ctx), radius = searchRadius_.get(ctx);
    const double minD = minDistance_.get(ctx), maxD = maxDistance_.get(ctx);
    const double forward = wForward_.get(ctx), length = wDistance_.get(ctx);
    double bestScore = -1e300;
    Vec2 bestTarget{0, 0};
    int bestReceiver = 0;
    for (const auto& mate : w.teammates) {
      if (mate.number == w.number || mate.fallen || mate.age > maxAge_.get(ctx)) continue;
      const FieldUtility::Best cell = field_.bestNear(mate.pose.position(), radius, step);
      const double dist = (cell.position - ball).norm();
      if (dist < minD || dist > maxD) continue;  // not a feasible pass
      const double score = cell.utility +
                           forward * (cell.position.x() - ball.x()) / field_.halfLength() -
                           length * dist / maxD;
      if (score > bestScore) {
        bestScore = score;
        bestTarget = cell.position;
        bestReceiver = mate.number;
      }
    }
    if (bestReceiver == 0 || bestScore < minUtility_.get(ctx)) return Status::Failure;
    target_.set(ctx, bestTarget);
    receiver_.set(ctx, static_cast<std::int64_t>(bestReceiver));
    utilityOut_.set(ctx, bestScore);
    return Status::Success;
  }

  Input<Vec2> ball_;
  Output<Vec2> target_;
  Output<std::int64_t> receiver_;
  Output<double> utilityOut_;
  UtilityParams utility_;
  Param<double> minUtility_, minDistance_, maxDistance_, searchRadius_, wForward_, wDistance_,
      maxAge_;
  FieldUtility field_;
};

}  // namespace

void registerSelectPassTarget(Registry& r) {
  NodeManifest m;
  m.id = "SelectPassTarget";
  m.category = NodeCategory::Condition;
  m.description =
      "Chooses the teammate and spot to pass to by grid utility near each receiver; SUCCESS only "
      "if the best score reaches pass.min_utility";
  m.ports = {inputPort("ball", ValueType::Vec2, "the ball, field frame", std::string("{ball_pos}")),
             outputPort("target", ValueType::Vec2, "where to pass (field frame)",
                        std::string("{pass_target}")),
             outputPort("receiver", ValueType::Int, "player number of the receiver",
                        std::string("{pass_receiver}")),
             outputPort("utility", ValueType::Double, "score of the chosen pass",
                        std::string("{pass_utility}"))};
  m.params = utilityParamSpecs();
  m.params.push_back(param("pass.min_utility", 0.6, -10.0, 10.0, "",
                           "a pass is feasible only if its score reaches this"));
  m.params.push_back(param("pass.min_distance", 0.8, 0.0, 9.0, "m", "shortest pass"));
  m.params.push_back(param("pass.max_distance", 4.0, 0.5, 10.0, "m", "longest pass"));
  m.params.push_back(param("pass.search_radius", 0.5, 0.0, 2.0, "m",
                           "cells within this square radius of a receiver are candidates"));
  m.params.push_back(param("pass.w_forward", 0.5, 0.0, 10.0, "",
                           "bonus per half field length the target is ahead of the ball"));
  m.params.push_back(param("pass.w_distance", 0.2, 0.0, 10.0, "",
                           "cost of a pass of pass.max_distance (linear in length)"));
  m.params.push_back(param("pass.max_age", 2.0, 0.0, 10.0, "s",
                           "teammates not heard of or seen for longer are not considered"));
  r.addSkill<SelectPassTarget>(std::move(m));
}

}  // namespace libero::positioning
