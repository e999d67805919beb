// Configuration loading: values, unknown keys and bad values with line and column.
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>
#include <sim2d/config.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace libero::sim2d;
using Catch::Matchers::Contains;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    loadSimConfig(YAML::Load(yaml));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("config: defaults and overrides", "[sim2d][config]") {
  const SimConfig d = loadSimConfig(YAML::Load("{}"));
  CHECK(d.field.length == 9.0);
  CHECK(d.robots == std::array<int, 2>{5, 5});
  const SimConfig c = loadSimConfig(YAML::Load(R"(
rate: 60
robots: [3, 7]
field:
  length: 10.4
  goal_width: 1.6
ball: {deceleration: 0.55}
perception:
  occlusion: false
  fov_half_angle: 0.6
game:
  half_duration: 300
  kickoff_striker: [-0.4, 0.1, 0.2]
team_channel: {delay: 0.3, loss: 0.5, max_bytes: 64}
)"));
  CHECK(c.rate == 60);
  CHECK(c.robots == std::array<int, 2>{3, 7});
  CHECK(c.field.length == 10.4);
  CHECK(c.field.width == 6.0);  // untouched keys keep their defaults
  CHECK(c.field.goalWidth == 1.6);
  CHECK(c.ball.deceleration == 0.55);
  CHECK_FALSE(c.perception.occlusion);
  CHECK(c.perception.fovHalfAngle == 0.6);
  CHECK(c.game.halfDuration == 300);
  CHECK(c.game.kickoffStriker == libero::Pose2{-0.4, 0.1, 0.2});
  CHECK(c.teamChannel.delay == 0.3);
  CHECK(c.teamChannel.maxBytes == 64);
}

TEST_CASE("config: unknown keys name the key and its line", "[sim2d][config]") {
  const std::string e = errorOf("field:\n  length: 9\n  lenght: 9\n");
  CHECK_THAT(e,
             Contains("field.lenght") && Contains("unknown key") && Contains("line 3, column 3"));
  CHECK_THAT(errorOf("rate: 30\nspeed: 2\n"), Contains("speed") && Contains("line 2, column 1"));
}

TEST_CASE("config: bad values name the key and its line", "[sim2d][config]") {
  CHECK_THAT(errorOf("ball:\n  deceleration: fast\n"),
             Contains("ball.deceleration") && Contains("fast") && Contains("line 2, column 17"));
  CHECK_THAT(errorOf("ball:\n  deceleration: -1\n"),
             Contains("ball.deceleration") && Contains("out of range") && Contains("line 2"));
  CHECK_THAT(errorOf("robots: 9\n"), Contains("robots") && Contains("line 1, column 9"));
  CHECK_THAT(errorOf("game:\n  first_kickoff_team: 2\n"),
             Contains("game.first_kickoff_team") && Contains("line 2"));
  CHECK_THAT(errorOf("perception:\n  occlusion: maybe\n"),
             Contains("perception.occlusion") && Contains("line 2"));
  CHECK_THAT(errorOf("game:\n  kickoff_poses: [[0, 0]]\n"),
             Contains("game.kickoff_poses[0]") && Contains("line 2"));
  CHECK_THAT(errorOf("field: 3\n"), Contains("field") && Contains("expected a map"));
  CHECK_THAT(errorOf("team_channel:\n  loss: 1.5\n"), Contains("team_channel.loss"));
}

TEST_CASE("config: from a file", "[sim2d][config]") {
  const std::string path = "sim2d_test_config.yaml";
  {
    std::ofstream f(path);
    f << "field:\n  width: 7\nkick:\n  max_speed: [1]\n";
  }
  try {
    loadSimConfigFile(path);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Contains(path) && Contains("kick.max_speed") && Contains("line 4"));
  }
  {
    std::ofstream f(path);
    f << "field:\n  width: 7\n";
  }
  CHECK(loadSimConfigFile(path).field.width == 7.0);
  std::remove(path.c_str());
  CHECK_THROWS_AS(loadSimConfigFile("/nonexistent/sim2d.yaml"), std::runtime_error);
}
