#include "team_support.hpp"

#include <unistd.h>

#include <atomic>

namespace libero::test {

MoveLog& moveLog() {
  static MoveLog log;
  return log;
}

namespace {

class GoToBall final : public Skill {
 public:
  explicit GoToBall(NodeConfig& c) : Skill(c) {}

 private:
  Status onStart(TickContext& ctx) override {
    moveLog().events.push_back("start:" + std::string(info().name()));
    return onRunning(ctx);
  }
  Status onRunning(TickContext& ctx) override {
    if (ctx.world) ctx.motion->walkTo({ctx.world->ballField.x(), ctx.world->ballField.y(), 0});
    return Status::Running;
  }
  void onHalted(TickContext&) override {
    moveLog().events.push_back("halt:" + std::string(info().name()));
  }
};

class GoHome final : public Skill {
 public:
  explicit GoHome(NodeConfig& c) : Skill(c) {}

 private:
  Status onStart(TickContext& ctx) override {
    moveLog().events.push_back("start:" + std::string(info().name()));
    return onRunning(ctx);
  }
  Status onRunning(TickContext& ctx) override {
    if (ctx.world) {
      // Stand between the ball and the own goal: it moves when the ball does.
      Vec2 at = 0.5 * (ctx.world->ballField + ctx.world->ownGoal());
      ctx.motion->walkTo({at.x(), at.y() + 0.8 * (ctx.world->number % 3 - 1), 0});
    }
    return Status::Running;
  }
  void onHalted(TickContext&) override {
    moveLog().events.push_back("halt:" + std::string(info().name()));
  }
};

}  // namespace

void addMoveSkills(Registry& registry) {
  NodeManifest go{"GoToBall", NodeCategory::Action, "walks to the ball", {}, {}, "test", 0, 0};
  registry.addSkill<GoToBall>(go);
  NodeManifest home{
      "GoHome", NodeCategory::Action, "walks between ball and own goal", {}, {}, "test", 0, 0};
  registry.addSkill<GoHome>(home);
}

TempDir::TempDir() {
  static std::atomic<int> n{0};
  path = std::filesystem::temp_directory_path() /
         ("libero-team-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  auto p = path / name;
  std::ofstream(p) << text;
  return p.string();
}

TeamDef makeTeam(const TempDir& dir, const std::map<std::string, std::string>& roles,
                 const std::vector<std::string>& robotRoles, const std::string& rule,
                 std::map<std::string, std::string> options) {
  TeamDef t;
  t.name = "Test";
  t.path = (dir.path / "team.yaml").string();
  for (const auto& [key, xml] : roles) {
    RoleDef r;
    r.name = key;
    r.behavior = dir.write(key + ".xml", xml);
    t.roles[key] = r;
  }
  t.assignment = rule;
  t.assignmentOptions = std::move(options);
  int n = 1;
  for (const auto& role : robotRoles) t.robots.push_back({n++, role, {}});
  return t;
}

TeamDef chaserAndKeeperTeam(const TempDir& dir) {
  return makeTeam(
      dir,
      {{"striker",
        R"(<root main_tree_to_execute="S"><BehaviorTree ID="S"><GoToBall name="chase"/></BehaviorTree></root>)"},
       {"keeper",
        R"(<root main_tree_to_execute="K"><BehaviorTree ID="K"><Act name="keep"/></BehaviorTree></root>)"}},
      {"striker"}, "fixed");
}

}  // namespace libero::test
