#pragma once
// Role assignment (docs/team.md): every robot decides its own role after each tick from what it
// knows (its WorldModel, teammates included as filled by the TeamInbox). A swap it decides goes
// through TeamRuntime::requestRole and happens at the next tick boundary. Rules are selected
// by name in the team file (`assignment: {rule: dynamic_striker, ...}`).
#include <libero/error.hpp>
#include <libero/roles.hpp>
#include <libero/team_comms.hpp>
#include <libero/world.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace libero {

// What a rule sees when one robot decides.
struct AssignmentInput {
  const WorldModel& world;
  const TeamInbox& inbox;
  const std::string& role;         // the role it plays now
  const std::string& initialRole;  // its role in the team file
  double timeToBall = 1e9;         // its own estimate (estimateTimeToBall)
};

class AssignmentRule {
 public:
  virtual ~AssignmentRule() = default;
  // The role this robot should play from the next tick on (its current role: no change).
  virtual std::string decide(const AssignmentInput& in) = 0;
  // What this robot adds to its team message (a captain's orders); default nothing.
  virtual void intention(TeamIntention& out) { (void)out; }
};

// Seconds a robot needs to reach the ball as it perceives it: distance / walk speed plus the
// turn toward it; 1e9 when the ball is unknown or the robot is penalized; +5 s when fallen.
double estimateTimeToBall(const WorldModel& world, double walkSpeed = 0.3, double turnSpeed = 1.5);
double estimateTimeToBall(const Pose2& pose, const Vec2& ball, double walkSpeed = 0.3,
                          double turnSpeed = 1.5);

// Builds one robot's rule instance for `team` (each robot has its own: rules keep state such as
// hysteresis counters). Unknown rule names, unknown options, bad option values and roles the
// rule needs but the team file lacks are reported at the team file's `assignment` location.
using AssignmentFactory = std::function<std::unique_ptr<AssignmentRule>(
    const TeamDef& team, int number, Diagnostics& diag)>;
std::unique_ptr<AssignmentRule> makeAssignmentRule(const TeamDef& team, int number,
                                                   Diagnostics& diag);
// The rule names known (fixed, dynamic_striker, captain, zones and any registered later).
std::vector<std::string> assignmentRuleNames();
struct AssignmentRegistration {
  AssignmentRegistration(const std::string& name, AssignmentFactory factory);
};

// Role keys in id order (the order of TeamDef::roles: sorted), as team messages number them.
std::vector<std::string> roleNames(const TeamDef& team);
std::uint8_t roleId(const TeamDef& team, const std::string& role);

}  // namespace libero
