// adoptState: a node of a new instance takes over the runtime state of the node it replaces
// (hot reload), so a running tree continues where it was.
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

namespace {

// Adopts node by node, in pre-order (both trees come from the same definition).
void adoptAll(Behavior& fresh, Behavior& old) {
  REQUIRE(fresh.adoptState(old));
  REQUIRE(fresh.children().size() == old.children().size());
  for (std::size_t i = 0; i < fresh.children().size(); ++i)
    adoptAll(*fresh.children()[i], *old.children()[i]);
}

// Replaces the fixture's running root by a fresh instance that adopted its state.
std::unique_ptr<Behavior> reload(Fixture& f) {
  auto fresh = f.program->instantiate();
  adoptAll(*fresh, f.root());
  return fresh;
}

Status tick(Fixture& f, Behavior& root) {
  f.ctx.wakeUpRequested = false;
  Status s = root.tick(f.ctx);
  if (isCompleted(s)) root.reset();
  return s;
}

}  // namespace

TEST_CASE("adoptState carries a Sequence's index", "[tree][reload]") {
  Fixture f;
  load(f, "<Sequence><Act name=\"A\"/><Act name=\"B\"/></Sequence>");
  f.script("B", {Status::Running, Status::Success});
  f.tick();
  auto fresh = reload(f);
  CHECK(tick(f, *fresh) == Status::Success);
  CHECK(f.journal.str() == "start:A start:B run:B");
}

TEST_CASE("adoptState carries Repeat's count and SequenceWithMemory's index", "[tree][reload]") {
  Fixture f;
  load(f,
       "<Repeat num_cycles=\"2\"><SequenceWithMemory><Act name=\"A\"/><Act "
       "name=\"B\"/></SequenceWithMemory></Repeat>");
  f.tick();  // A, yield
  f.tick();  // B: cycle 1 done (the sequence had been running: no yield), A of cycle 2, yield
  auto fresh = reload(f);
  CHECK(tick(f, *fresh) == Status::Success);  // B, cycle 2 done
  CHECK(f.journal.str() == "start:A start:B start:A start:B");
}

TEST_CASE("adoptState carries timers, RunOnce memory and Parallel's completed set",
          "[tree][reload]") {
  Fixture f;
  load(f,
       "<Parallel><Timeout msec=\"100\"><Act name=\"T\"/></Timeout><RunOnce><Act "
       "name=\"O\"/></RunOnce>"
       "<Act name=\"P\"/></Parallel>");
  f.script("T", {Status::Running});
  f.script("P", {Status::Running, Status::Running, Status::Success});
  f.ctx.time = 0;
  f.tick();  // T running, O done (remembered), P running
  auto fresh = reload(f);
  f.ctx.time = 0.05;
  CHECK(tick(f, *fresh) == Status::Running);
  f.ctx.time = 0.1;  // the adopted deadline
  CHECK(tick(f, *fresh) == Status::Failure);
  CHECK(f.journal.str() == "start:T start:O start:P run:T run:P halt:T halt:P");
}

TEST_CASE("adoptState refuses a node of another kind", "[tree][reload]") {
  Fixture f;
  load(f, "<Sequence><Act/></Sequence>");
  Fixture g;
  load(g, "<Fallback><Act/></Fallback>");
  CHECK_FALSE(f.root().children()[0]->adoptState(*g.root().children()[0]));
}
