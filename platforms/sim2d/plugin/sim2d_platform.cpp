// The sim2d platform plugin: Libero's Platform interface over the simulator.
// Every robot sees the field from its own side (+x toward the opponent goal, see adapter.cpp),
// so commands in the field frame are turned back for team 1 here.
#include <libero/plugin.hpp>
#include <sim2d/adapter.hpp>
#include <sim2d/config.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>

namespace libero::sim2d {
namespace {

class Sim2dPlatform final : public Platform {
 public:
  Sim2dPlatform(SimConfig config, std::uint64_t seed) : sim_(std::move(config), seed) {
    for (int team = 0; team < 2; ++team)
      for (int n = 1; n <= sim_.teamSize(team); ++n) robots_.push_back({team, n});
    filters_.resize(robots_.size());
  }

  std::vector<RobotId> robots() const override { return robots_; }
  double period() const override { return sim_.dt(); }
  double time() const override { return sim_.time(); }

  void sense(const RobotId& r, WorldModel& out) override {
    toWorldModel(sim_, r.team, r.number, out, &filters_[index(r)]);
  }

  void act(const RobotId& r, const MotionCommand& command) override {
    if (r.team == 0) {
      sim_.setCommand(0, r.number - 1, command);
      return;
    }
    MotionCommand c = command;
    c.walkTarget.x = -c.walkTarget.x;
    c.walkTarget.y = -c.walkTarget.y;
    c.walkTarget.theta = std::remainder(c.walkTarget.theta + M_PI, 2 * M_PI);
    c.kickDirection = std::remainder(c.kickDirection + M_PI, 2 * M_PI);
    sim_.setCommand(1, r.number - 1, c);
  }

  void send(const RobotId& r, const std::vector<std::uint8_t>& message) override {
    sim_.send(r.team, r.number - 1, message);
  }
  void step() override { sim_.step(); }
  bool finished() const override { return sim_.gameState() == GameState::Finished; }
  bool view(FieldView& out) const override {
    toFieldView(sim_, out);
    return true;
  }

 private:
  std::size_t index(const RobotId& r) const {
    return static_cast<std::size_t>(r.team == 0 ? r.number - 1 : sim_.teamSize(0) + r.number - 1);
  }
  Sim sim_;
  std::vector<RobotId> robots_;
  std::vector<BallVelocityFilter> filters_;
};

std::unique_ptr<Platform> makeSim2d(const PlatformConfig& config) {
  SimConfig sc;
  if (!config.configPath.empty())
    sc = loadSimConfigFile(config.configPath);
  else if (!config.configText.empty())
    sc = loadSimConfig(YAML::Load(config.configText));
  if (config.robotsPerTeam > 0) sc.robots = {config.robotsPerTeam, config.robotsPerTeam};
  for (const auto& [key, value] : config.options) {
    if (key == "half_duration")
      sc.game.halfDuration = std::stod(value);
    else if (key == "robots_team0")
      sc.robots[0] = std::stoi(value);
    else if (key == "robots_team1")
      sc.robots[1] = std::stoi(value);
    else
      throw std::runtime_error("sim2d: unknown option '" + key +
                               "' (known: half_duration, robots_team0, robots_team1)");
  }
  validate(sc);
  return std::make_unique<Sim2dPlatform>(std::move(sc), config.seed);
}

}  // namespace
}  // namespace libero::sim2d

LIBERO_PLATFORM_PLUGIN("sim2d", libero::sim2d::makeSim2d)
