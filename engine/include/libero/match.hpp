#pragma once
// A team of agents on a platform, and a match: the engine loop of DESIGN.md for every robot.
#include <libero/agent.hpp>
#include <libero/assignment.hpp>
#include <libero/platform.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>
#include <libero/roles.hpp>
#include <libero/tactics.hpp>
#include <libero/team_comms.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace libero {

// One robot of a team at run time.
struct TeamRobot {
  int number = 1;
  std::string role;  // key into TeamDef::roles
  std::unique_ptr<Agent> agent;
  std::unique_ptr<ParameterComposer> composer;  // director, tuners and the role's params
  WorldModel world;                             // what it perceived this cycle
  std::string pendingRole;                      // a swap requested for the next tick boundary
  std::string initialRole;                      // its role in the team file
  // Team play (docs/team.md): its view of the teammates' messages, what it sends, the role
  // assignment rule it runs after each tick, and what it says of its intention.
  TeamInbox inbox;
  TeamOutbox outbox;
  std::unique_ptr<AssignmentRule> rule;
  TeamIntention intention;
  double timeToBall = 1e9;  // its estimate this cycle
};

// A team's programs (one per role, shared by every robot that plays it), its blackboard schema
// and parameter table, and its robots.
class TeamRuntime {
 public:
  TeamRuntime(int side, TeamDef def, const Registry& registry);
  // Builds every role's program and the robots' agents (their random sources derive from
  // `seed`); false with diagnostics when any fails (nothing is half-built).
  bool build(Diagnostics& diag, std::uint64_t seed = 1);

  int side() const { return side_; }
  const TeamDef& def() const { return def_; }
  std::vector<TeamRobot>& robots() { return robots_; }
  TeamRobot* robot(int number);
  std::shared_ptr<const Program> program(const std::string& role) const;

  // Requests a role swap; it happens at the next tick boundary (the old root is halted, the
  // new one starts; world, team and robot entries stay). False for an unknown role.
  bool requestRole(int number, const std::string& role);
  // Applies pending swaps. Called by the match between ticks.
  void applyPendingRoles();

  // Team play around one robot's tick: `receive` decodes the cycle's team messages into its
  // world (before the tick); `share` runs the assignment rule (a swap goes through
  // requestRole) and sends its team message (after the tick).
  void receive(TeamRobot& robot);
  void share(Platform& platform, TeamRobot& robot);

  const Registry& registry() const { return registry_; }
  BlackboardSchema& schema() { return schema_; }
  ParamTable& params() { return params_; }
  const Tactics* tactics() const { return tactics_.get(); }
  // Replaces a role's program (hot reload); robots playing it keep unchanged nodes' state,
  // except nodes of `restartKinds` (skills whose code changed). Returns the nodes kept.
  // `prepared` (optional) holds instances made ahead, used by the robots playing the role in turn.
  // On return `program` holds the role's previous program: swapped, not copied, so that the
  // caller chooses where the last reference goes (the reloader: off the loop thread).
  std::size_t replaceProgram(const std::string& role, std::shared_ptr<const Program>& program,
                             const std::vector<std::string>& restartKinds = {},
                             std::vector<PreparedInstance>* prepared = nullptr);
  // Replaces the tactics (hot reload): every robot gets a new composer (director state starts
  // over) with its role's params, which the caller has validated against `tactics`.
  void replaceTactics(std::shared_ptr<const Tactics> tactics);
  // Replaces a role's `params:` (hot reload of its role file): every robot playing it takes
  // them as its role layer from its next tick. The caller has validated them.
  void replaceRoleParams(const std::string& role,
                         const std::map<std::string, RoleDef::Setting>& params);

 private:
  int side_;
  TeamDef def_;
  const Registry& registry_;
  bool applyRoleParams(TeamRobot& robot, Diagnostics& diag);

  BlackboardSchema schema_;
  ParamTable params_;
  std::shared_ptr<const Tactics> tactics_;
  std::map<std::string, std::shared_ptr<const Program>> programs_;
  std::vector<TeamRobot> robots_;
  std::vector<std::string> roleNames_;
};

// Runs teams on a platform, one cycle at a time: for each robot sense -> tick -> act, then one
// platform step. Role swaps requested during a cycle apply before the next one.
class Match {
 public:
  Match(Platform& platform, std::vector<TeamRuntime*> teams);
  void cycle(TraceSink* trace = nullptr);
  bool finished() const { return platform_.finished(); }
  Platform& platform() { return platform_; }
  std::vector<TeamRuntime*>& teams() { return teams_; }

  // Called after every robot's tick (statistics, team messages, role assignment).
  std::function<void(TeamRuntime&, TeamRobot&)> afterTick;

 private:
  Platform& platform_;
  std::vector<TeamRuntime*> teams_;
};

}  // namespace libero
