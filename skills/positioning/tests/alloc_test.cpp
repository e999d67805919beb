// The hot-path rule: a steady-state tick of a positioning skill allocates nothing.
#include <catch2/catch.hpp>

#include "rig.hpp"
#include "support/heap_count.hpp"

using namespace positioning_test;

TEST_CASE("Positioning skills do not allocate in a steady-state tick", "[positioning][alloc]") {
  for (const char* node : {"<GoalkeeperPosition/>", "<DefenderPosition/>", "<UtilityPosition/>",
                           "<SelectPassTarget/>", "<TeamBall/>", "<TimeToBall/>"}) {
    Rig rig(node);
    rig.world.number = 1;
    rig.world.opponents = {robotAt(1, 2.0, 1.0, false), robotAt(2, 1.0, -1.0, false)};
    rig.world.teammates = {robotAt(2, 2.0, -1.5, true), robotAt(3, -1.0, 1.0, true)};
    TeamBallObservation o;
    o.number = 2;
    o.ball = {0.1, 0.0};
    o.distance = 1.0;
    rig.world.teamBalls = {o};
    seeBall(rig.world, Vec2(0.0, 0.0));
    for (int i = 0; i < 3; ++i) rig.tick();  // first writes of every slot
    const libero::test::HeapCount heap;
    for (int i = 0; i < 20; ++i) {
      rig.world.time += 1.0 / 30;
      seeBall(rig.world, Vec2(0.01 * i, 0.0));
      rig.tick();
    }
    const auto allocations = heap.allocations();
    INFO(node);
    CHECK(allocations == 0);
  }
}
