#include <libero/agent.hpp>

#include "reload/adopt.hpp"
#include "reload/edit.hpp"

#include <optional>
#include <utility>

namespace libero {

const std::shared_ptr<const ProgramLineage>& freshLineage() {
  static const std::shared_ptr<const ProgramLineage> fresh =
      std::make_shared<const ProgramLineage>();
  return fresh;
}

Agent::Agent(BlackboardSchema& schema, ParamTable& params, std::uint64_t seed)
    : schema_(schema),
      params_(params),
      world_(declareWorldKeys(schema)),
      blackboard_(schema),
      values_(params),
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
  lineage_ = freshLineage();  // edits prepared for a fresh instance of `program` fit this one
  root_ = program_ ? program_->instantiate() : nullptr;
}

namespace {

// The lineage of an instance matched at the swap (no prepared edit): each node's program is
// found by its NodeInfo, among the current program and the ones the old instance was made by.
// A linear pass over the instance; only for the fallback.
std::shared_ptr<const ProgramLineage> lineageOf(
    const Behavior& root, const Program& current,
    std::vector<std::shared_ptr<const Program>> candidates) {
  auto owns = [](const Program& p, const NodeInfo& n) {
    return n.index < p.nodes().size() && p.nodes()[n.index] == &n;
  };
  auto lineage = std::make_shared<ProgramLineage>();
  std::vector<std::uint32_t> remap(candidates.size(), 0);
  bool older = false;
  forEachNode(root, [&](const Behavior& b, int) {
    std::uint32_t o = 0;
    if (!owns(current, b.info())) {
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        if (!owns(*candidates[k], b.info())) continue;
        if (remap[k] == 0) {
          lineage->older.push_back(candidates[k]);
          remap[k] = static_cast<std::uint32_t>(lineage->older.size());
        }
        o = remap[k];
        break;
      }
    }
    older = older || o != 0;
    lineage->origin.push_back(o);
  });
  if (!older) lineage->origin.clear();
  return lineage;
}

}  // namespace

std::size_t Agent::reloadProgram(const std::shared_ptr<const Program>& program,
                                 const std::vector<std::string>& restartKinds,
                                 PreparedInstance* prepared) {
  blackboard_.sync();
  values_.resize(params_);
  TickContext ctx = context(lastTime_, nullptr, nullptr);
  const bool fits = root_ && prepared && prepared->from == program_.get() && prepared->edit &&
                    prepared->edit->plan->to == program.get() && prepared->lineage &&
                    prepared->fromLineage == lineage_;
  if (fits) {
    if (std::optional<std::size_t> kept = applyEdit(root_, *prepared->edit, *program_, ctx)) {
      // The old program and lineage may be the last references to programs: released with the
      // prepared instance, off the loop thread.
      prepared->oldProgram = std::move(program_);
      prepared->oldLineage = std::exchange(lineage_, std::move(prepared->lineage));
      program_ = prepared->program == program ? std::move(prepared->program) : program;
      return *kept;
    }
  }
  std::unique_ptr<Behavior> fresh = program->instantiate();
  const std::size_t kept = root_ ? adoptUnchanged(*root_, *fresh, ctx, restartKinds).kept : 0;
  std::vector<std::shared_ptr<const Program>> candidates = lineage_->older;
  if (program_) candidates.push_back(std::move(program_));
  program_ = program;
  root_ = std::move(fresh);
  lineage_ = lineageOf(*root_, *program_, std::move(candidates));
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
