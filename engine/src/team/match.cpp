#include <libero/loader.hpp>
#include <libero/match.hpp>
#include <libero/world_keys.hpp>

#include <cstdlib>

namespace libero {

TeamRuntime::TeamRuntime(int side, TeamDef def, const Registry& registry)
    : side_(side), def_(std::move(def)), registry_(registry) {
  declareWorldKeys(schema_);
}

bool TeamRuntime::build(Diagnostics& diag, std::uint64_t matchSeed) {
  const std::size_t before = diag.size();
  // Tactics first: their flags are blackboard keys and their params parameters the trees read.
  if (!def_.tactics.empty()) {
    tactics_ = Tactics::load(def_.tactics, schema_, params_, diag);
    if (!tactics_) return false;
  }
  std::map<std::string, std::shared_ptr<const Program>> built;
  for (const auto& [key, role] : def_.roles) {
    auto docs = readDocuments({role.behavior}, diag);
    if (diag.size() != before) continue;
    if (auto p = buildProgram(registry_, schema_, params_, docs, role.main, role.mainWhere, diag))
      built[key] = p;
  }
  if (diag.size() != before) return false;
  // Every role's params, also of roles no robot starts with, are checked now: a swap later
  // cannot fail.
  for (const auto& [key, role] : def_.roles) {
    std::map<std::string, ParamText> values;
    for (const auto& [name, setting] : role.params) values[name] = {setting.value, setting.where};
    ParameterComposer check(params_, tactics_.get());
    check.setRoleLayer(values, diag);
  }
  if (diag.size() != before) return false;
  programs_ = std::move(built);
  robots_.clear();
  roleNames_ = roleNames(def_);
  double silentTimeout = 2.0;
  if (auto it = def_.assignmentOptions.find("silent_timeout"); it != def_.assignmentOptions.end()) {
    char* end = nullptr;
    silentTimeout = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end || silentTimeout <= 0)
      diag.error(
          def_.assignmentWhere,
          "assignment option 'silent_timeout' expects seconds > 0, got '" + it->second + "'");
  }
  const std::uint64_t seed = matchSeed * 1000003u + 7919u * static_cast<std::uint64_t>(side_ + 1);
  Diagnostics ruleErrors;  // the rule's options are the team's: each mistake is reported once
  for (const auto& r : def_.robots) {
    TeamRobot robot;
    robot.number = r.number;
    robot.role = r.role;
    robot.initialRole = r.role;
    robot.inbox.silentTimeout = silentTimeout;
    robot.rule = makeAssignmentRule(def_, r.number, ruleErrors);
    robot.agent =
        std::make_unique<Agent>(schema_, params_, seed + static_cast<std::uint64_t>(r.number));
    robot.agent->setProgram(programs_.at(r.role));
    robot.composer = std::make_unique<ParameterComposer>(params_, tactics_.get());
    robot.composer->attach(*robot.agent);
    if (!applyRoleParams(robot, diag)) return false;
    robots_.push_back(std::move(robot));
  }
  diag.appendOnce(ruleErrors);
  if (diag.size() != before || !ruleErrors.empty()) {  // diag may hold the same error already
    robots_.clear();
    return false;
  }
  return true;
}

bool TeamRuntime::applyRoleParams(TeamRobot& robot, Diagnostics& diag) {
  std::map<std::string, ParamText> values;
  for (const auto& [name, setting] : def_.roles.at(robot.role).params)
    values[name] = {setting.value, setting.where};
  return robot.composer->setRoleLayer(values, diag);
}

TeamRobot* TeamRuntime::robot(int number) {
  for (auto& r : robots_)
    if (r.number == number) return &r;
  return nullptr;
}

std::shared_ptr<const Program> TeamRuntime::program(const std::string& role) const {
  auto it = programs_.find(role);
  return it == programs_.end() ? nullptr : it->second;
}

bool TeamRuntime::requestRole(int number, const std::string& role) {
  TeamRobot* r = robot(number);
  if (!r || !programs_.count(role)) return false;
  r->pendingRole = role;
  return true;
}

void TeamRuntime::applyPendingRoles() {
  for (auto& r : robots_) {
    if (r.pendingRole.empty()) continue;
    if (r.pendingRole != r.role) {
      r.role = r.pendingRole;
      r.agent->setProgram(programs_.at(r.role));
      Diagnostics ignored;  // role params were validated when the team was built
      applyRoleParams(r, ignored);
    }
    r.pendingRole.clear();
  }
}

std::size_t TeamRuntime::replaceProgram(const std::string& role,
                                        std::shared_ptr<const Program>& program,
                                        const std::vector<std::string>& restartKinds,
                                        std::vector<PreparedInstance>* prepared) {
  // A robot takes the prepared edit of its own instance: the one made from the program and
  // lineage it runs. The robots playing the role may not be the ones of the snapshot the worker
  // prepared from (a role swap in between), so they are not paired by order: a robot that got
  // another's edit rebuilt its whole instance on the loop thread (tens of microseconds).
  std::size_t kept = 0;
  for (auto& r : robots_) {
    if (r.role != role) continue;
    PreparedInstance* p = nullptr;
    if (prepared)
      for (PreparedInstance& c : *prepared)
        if (c.from && c.from == r.agent->program().get() && c.fromLineage == r.agent->lineage()) {
          p = &c;
          break;
        }
    kept += r.agent->reloadProgram(program, restartKinds, p);
    if (p) p->from = nullptr;  // taken: its fresh nodes are this robot's now
  }
  std::swap(programs_[role], program);
  return kept;
}

void TeamRuntime::replaceTactics(std::shared_ptr<const Tactics> tactics) {
  std::shared_ptr<const Tactics> old = std::move(tactics_);  // outlives the old composers
  tactics_ = std::move(tactics);
  for (auto& r : robots_) {
    r.agent->parameters().resize(params_);
    r.composer = std::make_unique<ParameterComposer>(params_, tactics_.get());
    r.composer->attach(*r.agent);
    Diagnostics ignored;  // validated by the reloader against the new tactics
    applyRoleParams(r, ignored);
  }
}

void TeamRuntime::replaceRoleParams(const std::string& role,
                                    const std::map<std::string, RoleDef::Setting>& params) {
  auto it = def_.roles.find(role);
  if (it == def_.roles.end()) return;
  it->second.params = params;
  for (auto& r : robots_) {
    if (r.role != role) continue;
    Diagnostics ignored;  // validated by the reloader
    applyRoleParams(r, ignored);
  }
}

Match::Match(Platform& platform, std::vector<TeamRuntime*> teams)
    : platform_(platform), teams_(std::move(teams)) {}

void Match::cycle(TraceSink* trace) {
  for (TeamRuntime* team : teams_) team->applyPendingRoles();
  for (TeamRuntime* team : teams_) {
    for (auto& robot : team->robots()) {
      Platform::RobotId id{team->side(), robot.number};
      platform_.sense(id, robot.world);
      team->receive(robot);
      robot.agent->tick(robot.world.time, &robot.world, trace);
      platform_.act(id, robot.agent->command());
      team->share(platform_, robot);
      if (afterTick) afterTick(*team, robot);
    }
  }
  platform_.step();
}

}  // namespace libero
