// The good test plugin: a stateful counter skill and a condition with vector ports.
#include <libero/plugin.hpp>

namespace {

using namespace libero;

// RUNNING until it has been ticked `target` times, then SUCCESS; writes the count each tick.
// Each tick adds the parameter test.step (default 1) to the count.
class TestCounter final : public Skill {
 public:
  explicit TestCounter(NodeConfig& c)
      : Skill(c),
        target_(c.input<std::int64_t>("target")),
        count_(c.output<std::int64_t>("count")),
        step_(c.param<double>("test.step")) {}

 private:
  Status onStart(TickContext& ctx) override {
    n_ = 0;
    return onRunning(ctx);
  }
  Status onRunning(TickContext& ctx) override {
    n_ += static_cast<std::int64_t>(step_.get(ctx));
    count_.set(ctx, n_);
    return n_ >= target_.get(ctx) ? Status::Success : Status::Running;
  }
  Input<std::int64_t> target_;
  Output<std::int64_t> count_;
  Param<double> step_;
  std::int64_t n_ = 0;
};

// SUCCESS when `where` is within `tolerance` of `goal`.
class TestAt final : public SyncSkill {
 public:
  explicit TestAt(NodeConfig& c)
      : SyncSkill(c),
        where_(c.input<Pose2>("where")),
        goal_(c.input<Vec2>("goal")),
        tol_(c.input<double>("tolerance")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    return (where_.get(ctx).position() - goal_.get(ctx)).norm() <= tol_.get(ctx) ? Status::Success
                                                                                 : Status::Failure;
  }
  Input<Pose2> where_;
  Input<Vec2> goal_;
  Input<double> tol_;
};

void registerCounterSkills(Registry& r) {
  NodeManifest counter;
  counter.id = "TestCounter";
  counter.category = NodeCategory::Action;
  counter.description = "Counts its ticks; succeeds at the target";
  counter.ports = {inputPort("target", ValueType::Int, "ticks until success", std::string("3")),
                   outputPort("count", ValueType::Int, "ticks so far", std::string("{count}"))};
  counter.params = {param("test.step", 1.0, 0.0, 10.0, "", "added to the count each tick")};
  r.addSkill<TestCounter>(counter);

  NodeManifest at;
  at.id = "TestAt";
  at.category = NodeCategory::Condition;
  at.description = "Whether a pose is near a point";
  at.ports = {inputPort("where", ValueType::Pose2, "the pose"),
              inputPort("goal", ValueType::Vec2, "the point"),
              inputPort("tolerance", ValueType::Double, "metres", std::string("0.1"))};
  r.addSkill<TestAt>(at);
}

}  // namespace

LIBERO_PLUGIN("counter", registerCounterSkills)
