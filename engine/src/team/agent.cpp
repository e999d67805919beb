#include <libero/agent.hpp>

#include "reload/adopt.hpp"

#include <optional>

namespace libero {

Agent::Agent(BlackboardSchema& schema, ParamTable& params, std::uint64_t seed)
    : schema_(schema), params_(params), world_(declareWorldKeys(schema)), blackboard_(schema), values_(params),
      rng_(seed) {}

TickContext Agent::context(double time, const WorldModel* world, TraceSink* trace) {
  TickContext ctx;
  ctx.time = time;
  ctx.dt = started_ ? time - lastTime_ : 0.0;
  ctx.cycle = cycle_;
  ctx.rng = &rng_;
  ctx.blackboard = &blackboard_;
  ctx.params = &values_;
  ctx.motion = &motion_;
  ctx.trace = trace;
  ctx.world = world;
  return ctx;
}

void Agent::setProgram(std::shared_ptr<const Program> program) {
  if (root_) {
    TickContext ctx = context(lastTime_, nullptr, nullptr);
    if (root_->status() == Status::Running) root_->halt(ctx);
    motion_.clear();
    motion_.stop();
  }
  blackboard_.sync();
  blackboard_.resetScope(Scope::Role);
  blackboard_.resetScope(Scope::Subtree);
  values_.resize(params_);
  program_ = std::move(program);
  retained_.clear();
  root_ = program_ ? program_->instantiate() : nullptr;
}

std::size_t Agent::reloadProgram(std::shared_ptr<const Program> program,
                                  const std::vector<std::string>& restartKinds, PreparedInstance* prepared) {
  blackboard_.sync();
  values_.resize(params_);
  const bool ahead = prepared && prepared->root && prepared->from == program_.get();
  std::unique_ptr<Behavior> fresh = ahead ? std::move(prepared->root) : program->instantiate();
  std::size_t kept = 0;
  if (root_) {
    TickContext ctx = context(lastTime_, nullptr, nullptr);
    std::optional<AdoptResult> r;
    if (ahead) r = adoptPlanned(*root_, *fresh, *prepared->predecessor, ctx);
    kept = (r ? *r : adoptUnchanged(*root_, *fresh, ctx, restartKinds)).kept;
  }
  if (program_) retained_.push_back(std::move(program_));
  program_ = std::move(program);
  root_ = std::move(fresh);
  // Moved leaves point into the Program they were built from (their NodeInfo, hooks, scripts):
  // keep every older Program that still owns a node of the running instance, drop the rest. A
  // node belongs to a program when that program's node table holds it at its index.
  std::vector<char> owns(retained_.size(), 0);
  forEachNode(*root_, [&](const Behavior& b, int) {
    const NodeInfo& n = b.info();
    for (std::size_t k = 0; k < retained_.size(); ++k) {
      const auto& nodes = retained_[k]->nodes();
      if (n.index < nodes.size() && nodes[n.index] == &n) owns[k] = 1;
    }
  });
  std::size_t k = 0;
  std::erase_if(retained_, [&](const std::shared_ptr<const Program>&) { return !owns[k++]; });
  return kept;
}

void Agent::setOverride(ParamId id, const Value& value) {
  values_.resize(params_);
  for (auto& o : overrides_)
    if (o.first == id) {
      o.second = value;
      return;
    }
  overrides_.emplace_back(id, value);
}

Status Agent::tick(double time, const WorldModel* world, TraceSink* trace) {
  blackboard_.sync();
  TickContext ctx = context(time, world, trace);
  if (world) writeWorld(blackboard_, world_, *world);
  if (beforeTick) beforeTick(*this, ctx);
  for (const auto& [id, v] : overrides_) values_.set(id, v);
  motion_.clear();
  Status s = Status::Idle;
  if (root_) {
    s = root_->tick(ctx);
    if (isCompleted(s)) root_->reset();  // the next tick starts a fresh activation
  }
  lastTime_ = time;
  started_ = true;
  ++cycle_;
  return s;
}

}  // namespace libero
