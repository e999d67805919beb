// A test platform plugin: robots from the config, a clock, and a factory that refuses on request.
#include <libero/plugin.hpp>

#include <stdexcept>

namespace {

using namespace libero;

class ToyPlatform final : public Platform {
 public:
  explicit ToyPlatform(const PlatformConfig& c) {
    for (int t = 0; t < c.teams; ++t)
      for (int n = 1; n <= c.robotsPerTeam; ++n) robots_.push_back({t, n});
  }
  std::vector<RobotId> robots() const override { return robots_; }
  double period() const override { return 0.5; }
  double time() const override { return time_; }
  void sense(const RobotId& robot, WorldModel& out) override {
    out.time = time_;
    out.team = robot.team;
    out.number = robot.number;
  }
  void act(const RobotId&, const MotionCommand&) override {}
  void send(const RobotId&, const std::vector<std::uint8_t>&) override {}
  void step() override { time_ += period(); }
  bool finished() const override { return time_ >= 2.0; }

 private:
  std::vector<RobotId> robots_;
  double time_ = 0;
};

std::unique_ptr<Platform> makeToyPlatform(const PlatformConfig& config) {
  auto it = config.options.find("fail");
  if (it != config.options.end() && it->second == "yes") throw std::runtime_error("asked to fail");
  return std::make_unique<ToyPlatform>(config);
}

}  // namespace

LIBERO_PLATFORM_PLUGIN("toyplatform", makeToyPlatform)
