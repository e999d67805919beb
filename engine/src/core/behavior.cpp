#include <libero/behavior.hpp>
#include <libero/expression.hpp>

#include <algorithm>
#include <cstdio>

namespace libero {

namespace {

void store(Status& stored, Status result, const NodeInfo& info, TickContext& ctx) {
  Status old = stored;
  if (result != Status::Skipped) stored = result;
  if (ctx.trace && result != old) ctx.trace->status(info, old, result);
}

}  // namespace

void reportError(TickContext& ctx, const NodeInfo* node, const std::string& message) {
  if (ctx.trace) {
    ctx.trace->error(node, message);
  } else {
    // Where the node is written and where it is in the program, as a trace line has it.
    const std::string at = node ? node->where.str() + ": " + node->path() + ": " : std::string();
    std::fprintf(stderr, "libero: %s%s\n", at.c_str(), message.c_str());
  }
}

void Behavior::setChildren(std::vector<std::unique_ptr<Behavior>> children) {
  childCount_ = static_cast<std::uint32_t>(children.size());
  children_.reset();
  if (children.empty()) return;
  children_ = std::make_unique<std::unique_ptr<Behavior>[]>(children.size());
  std::move(children.begin(), children.end(), children_.get());
}

Status Behavior::tick(TickContext& ctx) {
  if (hooks_) return tickHooked(ctx);
  Status result = onTick(ctx);
  store(status_, result, *info_, ctx);
  return result;
}

// The BehaviorTree.CPP v4 tick wrapper with pre- and post-conditions (docs/trees.md, "Pre- and
// post-conditions"). Pre-conditions run only from IDLE (and _while also from RUNNING); a node
// holding a stale SUCCESS/FAILURE evaluates none. A script error fails the node.
Status Behavior::tickHooked(TickContext& ctx) {
  const NodeHooks& h = *hooks_;
  const Status old = status_;
  Status result = Status::Idle;
  bool fired = false;
  try {
    if (old == Status::Idle) {
      if (h.failureIf && h.failureIf->test(ctx))
        result = Status::Failure, fired = true;
      else if (h.successIf && h.successIf->test(ctx))
        result = Status::Success, fired = true;
      else if (h.skipIf && h.skipIf->test(ctx))
        result = Status::Skipped, fired = true;
    }
    if (!fired && h.whileTrue && (old == Status::Idle || old == Status::Running) &&
        !h.whileTrue->test(ctx)) {
      if (old == Status::Running) halt(ctx);
      result = Status::Skipped;
      fired = true;
    }
    if (!fired) result = onTick(ctx);
    if (isCompleted(result)) {
      if (result == Status::Success && h.onSuccess) h.onSuccess->run(ctx);
      if (result == Status::Failure && h.onFailure) h.onFailure->run(ctx);
      if (h.post) h.post->run(ctx);
    }
  } catch (const ScriptError& e) {
    reportError(ctx, info_, e.what());
    if (status_ == Status::Running) halt(ctx);
    result = Status::Failure;
  }
  store(status_, result, *info_, ctx);
  return result;
}

void Behavior::halt(TickContext& ctx) {
  onHalt(ctx);
  const Status old = status_;
  status_ = Status::Idle;
  if (ctx.trace && old != Status::Idle) ctx.trace->status(*info_, old, Status::Idle);
  if (hooks_ && hooks_->onHalted) {
    try {
      hooks_->onHalted->run(ctx);
    } catch (const ScriptError& e) {
      reportError(ctx, info_, e.what());
    }
  }
}

Status Skill::onTick(TickContext& ctx) {
  Status result;
  try {
    switch (status()) {
      case Status::Idle: result = onStart(ctx); break;
      case Status::Running: result = onRunning(ctx); break;
      default: return status();  // stale SUCCESS/FAILURE: the stateful-leaf rule of BT.CPP
    }
  } catch (const std::exception& e) {
    reportError(ctx, &info(),
                std::string("skill ") + std::string(info().id()) + " failed: " + e.what());
    return Status::Failure;
  }
  if (result == Status::Idle) {
    reportError(ctx, &info(),
                "skill " + std::string(info().id()) +
                    " returned IDLE, which is not a result; treated as FAILURE");
    return Status::Failure;
  }
  return result;
}

void Skill::onHalt(TickContext& ctx) {
  if (status() != Status::Running) return;
  try {
    onHalted(ctx);
  } catch (const std::exception& e) {
    reportError(
        ctx, &info(),
        std::string("skill ") + std::string(info().id()) + " failed while halting: " + e.what());
  }
}

Status SyncSkill::onTick(TickContext& ctx) {
  Status result;
  try {
    result = evaluate(ctx);
  } catch (const std::exception& e) {
    reportError(ctx, &info(),
                std::string("skill ") + std::string(info().id()) + " failed: " + e.what());
    return Status::Failure;
  }
  if (result == Status::Running || result == Status::Idle) {
    reportError(ctx, &info(),
                "synchronous skill " + std::string(info().id()) + " returned " +
                    std::string(toString(result)) + "; treated as FAILURE");
    return Status::Failure;
  }
  return result;
}

}  // namespace libero
