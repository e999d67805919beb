// SelectPassTarget: the free forward teammate, or no pass at all.
#include <catch2/catch.hpp>

#include "rig.hpp"

using namespace positioning_test;

namespace {
void passScene(WorldModel& w) {
  w.number = 1;
  w.self = Pose2{-0.3, 0.0, 0.0};
  seeBall(w, Vec2(0.0, 0.0));
  w.teammates = {robotAt(1, -0.3, 0.0, true),  // itself, as a team message may list it
                 robotAt(2, 2.0, -1.5, true),  // forward and free
                 robotAt(3, -1.5, 1.0, true),  // free but behind
                 robotAt(4, 2.0, 1.5, true)};  // forward but marked
  w.opponents = {robotAt(1, 2.3, 1.6, false), robotAt(2, 1.8, 1.9, false),
                 robotAt(3, 1.0, 0.75, false)};  // the last one also stands in the lane to #4
}
}  // namespace

TEST_CASE("SelectPassTarget: picks the free forward teammate", "[positioning][pass]") {
  Rig rig("<SelectPassTarget/>");
  passScene(rig.world);
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<std::int64_t>("pass_receiver") == 2);
  CHECK((rig.out<Vec2>("pass_target") - Vec2(2.0, -1.5)).norm() <= 0.75);
}

TEST_CASE("SelectPassTarget: never passes to itself, a fallen or a long-unseen teammate",
          "[positioning][pass]") {
  Rig rig("<SelectPassTarget/>");
  passScene(rig.world);
  rig.world.teammates[1].fallen = true;
  rig.world.teammates[3].age = 5.0;         // #4 not heard of for 5 s
  rig.setParam("pass.min_utility", -10.0);  // any feasible pass is accepted
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<std::int64_t>("pass_receiver") == 3);  // the only one left
  // #1 (itself) is never chosen, even with everyone else gone.
  rig.world.teammates = {robotAt(1, 2.0, -1.5, true)};
  CHECK(rig.tick() == Status::Failure);
}

TEST_CASE("SelectPassTarget: refuses when the best utility is below pass.min_utility",
          "[positioning][pass]") {
  Rig rig("<SelectPassTarget/>");
  passScene(rig.world);
  rig.setParam("pass.min_utility", 3.0);
  CHECK(rig.tick() == Status::Failure);
  // Only marked receivers: no feasible pass with the default threshold.
  Rig marked("<SelectPassTarget/>");
  passScene(marked.world);
  marked.world.teammates = {robotAt(4, 2.0, 1.5, true)};
  CHECK(marked.tick() == Status::Failure);
}

TEST_CASE("SelectPassTarget: a receiver out of pass range is not a target", "[positioning][pass]") {
  Rig rig("<SelectPassTarget/>");
  passScene(rig.world);
  rig.world.teammates = {robotAt(2, 4.3, -2.5, true)};  // about 5 m away
  CHECK(rig.tick() == Status::Failure);
  rig.setParam("pass.max_distance", 6.0);
  CHECK(rig.tick() == Status::Success);
}
