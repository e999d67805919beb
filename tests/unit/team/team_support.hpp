#pragma once
// Team tests: a sim2d Platform (the plugin's, without loading plugins), a scripted platform
// for exact tick tests, test skills that move, and team files written to a temp folder.
#include <libero/match.hpp>
#include <sim2d/adapter.hpp>
#include <sim2d/config.hpp>

#include "support/fixtures.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

namespace libero::test {

class SimPlatform final : public Platform {
 public:
  SimPlatform(sim2d::SimConfig config, std::uint64_t seed) : sim(std::move(config), seed) {
    for (int team = 0; team < 2; ++team)
      for (int n = 1; n <= sim.teamSize(team); ++n) robots_.push_back({team, n});
  }
  std::vector<RobotId> robots() const override { return robots_; }
  double period() const override { return sim.dt(); }
  double time() const override { return sim.time(); }
  void sense(const RobotId& r, WorldModel& out) override {
    sim2d::toWorldModel(sim, r.team, r.number, out);
  }
  void act(const RobotId& r, const MotionCommand& c) override {
    MotionCommand m = c;
    if (r.team == 1) {
      m.walkTarget = {-c.walkTarget.x, -c.walkTarget.y,
                      std::remainder(c.walkTarget.theta + M_PI, 2 * M_PI)};
      m.kickDirection = std::remainder(c.kickDirection + M_PI, 2 * M_PI);
    }
    sim.setCommand(r.team, r.number - 1, m);
  }
  void send(const RobotId& r, const std::vector<std::uint8_t>& message) override {
    sim.send(r.team, r.number - 1, message);
    ++sent;
  }
  void step() override { sim.step(); }
  bool finished() const override { return sim.gameState() == sim2d::GameState::Finished; }

  sim2d::Sim sim;
  int sent = 0;

 private:
  std::vector<RobotId> robots_;
};

// A platform that only counts: time advances by 1/30 s a step; the world is empty but for the
// clock; commands and messages are recorded.
class CountingPlatform final : public Platform {
 public:
  std::vector<RobotId> robots() const override { return {{0, 1}}; }
  double period() const override { return 1.0 / 30; }
  double time() const override { return time_; }
  void sense(const RobotId& r, WorldModel& out) override {
    out.time = time_;
    out.team = r.team;
    out.number = r.number;
    out.messages = inbox;
  }
  void act(const RobotId&, const MotionCommand& c) override { last = c; }
  void send(const RobotId&, const std::vector<std::uint8_t>& m) override { outbox.push_back(m); }
  void step() override { time_ += period(); }
  bool finished() const override { return false; }
  MotionCommand last;
  std::vector<std::vector<std::uint8_t>> inbox, outbox;

 private:
  double time_ = 0;
};

// A skill that walks to the ball (RUNNING forever) and one that walks to a fixed spot; both
// log start/halt in the fixture's journal through a shared list.
struct MoveLog {
  std::vector<std::string> events;
};
MoveLog& moveLog();
void addMoveSkills(Registry& registry);

// A temp folder with files; removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  TempDir();
  ~TempDir();
  std::string write(const std::string& name, const std::string& text) const;
};

// A team definition over behaviour files (role key -> XML text), robots numbered 1..n.
TeamDef makeTeam(const TempDir& dir, const std::map<std::string, std::string>& roles,
                 const std::vector<std::string>& robotRoles, const std::string& rule,
                 std::map<std::string, std::string> options = {});
// One robot playing "striker" (GoToBall "chase") of a team that also has a "keeper" role (Act
// "keep"): the set-up of the hot-swap and control tests.
TeamDef chaserAndKeeperTeam(const TempDir& dir);

}  // namespace libero::test
