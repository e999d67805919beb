#pragma once
#include <libero/behavior.hpp>
#include <libero/blackboard.hpp>
#include <libero/params.hpp>
#include <libero/program.hpp>
#include <libero/world_keys.hpp>

#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace libero {

// Which programs the objects of a running instance were made by. A hot reload keeps old
// objects, and an object points into the program that made it (its NodeInfo, hooks, scripts),
// so every such program is kept alive, and only those (docs/reload.md, "Memory").
struct ProgramLineage {
  std::vector<std::shared_ptr<const Program>> older;  // programs before the current one
  // Per node of the current program, pre-order: 0 = made by the current program, k = by
  // older[k - 1]. Empty: every node was made by the current program.
  std::vector<std::uint32_t> origin;
};

// The lineage of every instance made whole from its program (Agent::setProgram): one object,
// so that an edit prepared for one fresh instance of a program fits any other. A robot that
// takes a role after the reloader's snapshot then finds an edit made for it (docs/reload.md).
const std::shared_ptr<const ProgramLineage>& freshLineage();

struct InstanceEdit;

// A hot reload prepared off the loop thread (docs/reload.md, "The swap"): an edit of the
// running instance, made for an instance of `from` whose lineage is `fromLineage`. Computed
// from the two programs alone.
struct PreparedInstance {
  const Program* from = nullptr;
  std::shared_ptr<InstanceEdit> edit;
  std::shared_ptr<const ProgramLineage> fromLineage, lineage;  // before and after the edit
  // The new program, a reference the worker took: the swap moves it in, and never writes the
  // program's reference count (a line in the worker's cache; the lineage is moved likewise).
  std::shared_ptr<const Program> program;
  // What the swap let go of, which may hold the last reference to a program: released off the
  // loop thread, with the reload's result (as the fresh nodes the edit did not use).
  std::shared_ptr<const Program> oldProgram;
  std::shared_ptr<const ProgramLineage> oldLineage;
};

// One robot's runtime: its blackboard, composed parameters, motion command, random source and
// the instance of the program its role runs. The tick of DESIGN.md: sense (world -> world
// scope) -> parameters -> tick the root -> the command is ready for the platform.
class Agent {
 public:
  Agent(BlackboardSchema& schema, ParamTable& params, std::uint64_t seed);

  // Runs `program` from the next tick on. Only between ticks: the old root is halted (every
  // running node halted, the motion command stopped), role and subtree entries are reset, world,
  // team and robot entries stay.
  void setProgram(std::shared_ptr<const Program> program);
  // Replaces the program keeping the runtime state of unchanged nodes (hot reload; see
  // docs/reload.md). Nodes of `restartKinds` (skills whose code changed) are never carried over.
  // Returns the number of nodes whose state was carried over.
  // With `prepared` made for the running instance, its edit is applied in place (the cost of
  // what changed); otherwise (or when it does not fit) the new instance is made and matched here.
  std::size_t reloadProgram(const std::shared_ptr<const Program>& program,
                            const std::vector<std::string>& restartKinds = {},
                            PreparedInstance* prepared = nullptr);

  // Called before the root is ticked, after the world was written: the director and tuners
  // compose parameters here.
  std::function<void(Agent&, TickContext&)> beforeTick;

  // Parameter overrides (the control channel's `param`): applied after beforeTick on every
  // tick, over whatever the director and tuners composed. Setting the same id again replaces it.
  void setOverride(ParamId id, const Value& value);
  void clearOverrides() { overrides_.clear(); }

  // One tick at platform time `time` (seconds). `world` may be null (pure blackboard tests).
  Status tick(double time, const WorldModel* world, TraceSink* trace = nullptr);

  const MotionCommand& command() const { return motion_; }
  Blackboard& blackboard() { return blackboard_; }
  Parameters& parameters() { return values_; }
  Behavior* root() { return root_.get(); }
  const std::shared_ptr<const Program>& program() const { return program_; }
  // Older programs kept alive because nodes kept by a reload still point into them.
  std::size_t retainedPrograms() const { return lineage_->older.size(); }
  const std::shared_ptr<const ProgramLineage>& lineage() const { return lineage_; }
  std::uint64_t cycle() const { return cycle_; }
  std::mt19937_64& rng() { return rng_; }

 private:
  TickContext context(double time, const WorldModel* world, TraceSink* trace);

  BlackboardSchema& schema_;
  ParamTable& params_;
  WorldSlots world_;
  Blackboard blackboard_;
  Parameters values_;
  MotionCommand motion_;
  std::mt19937_64 rng_;
  std::shared_ptr<const Program> program_;
  std::shared_ptr<const ProgramLineage> lineage_ = freshLineage();
  std::unique_ptr<Behavior> root_;
  std::vector<std::pair<ParamId, Value>> overrides_;
  std::uint64_t cycle_ = 0;
  double lastTime_ = 0;
  bool started_ = false;
};

}  // namespace libero
