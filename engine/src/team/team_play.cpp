// Team play around a robot's tick: team messages in, role assignment and team message out.
#include <libero/match.hpp>

namespace libero {

void TeamRuntime::receive(TeamRobot& robot) { robot.inbox.receive(robot.world, roleNames_); }

void TeamRuntime::share(Platform& platform, TeamRobot& robot) {
  robot.timeToBall = estimateTimeToBall(robot.world);
  if (robot.rule) {
    const std::string& current = robot.pendingRole.empty() ? robot.role : robot.pendingRole;
    AssignmentInput in{robot.world, robot.inbox, current, robot.initialRole, robot.timeToBall};
    std::string next = robot.rule->decide(in);
    if (next != current) requestRole(robot.number, next);
    robot.rule->intention(robot.intention);
  }
  // The role it will play from the next tick on, so teammates see a swap one cycle earlier.
  const std::string& announced = robot.pendingRole.empty() ? robot.role : robot.pendingRole;
  std::uint8_t id = kNoRole;
  for (std::size_t i = 0; i < roleNames_.size(); ++i)
    if (roleNames_[i] == announced) id = static_cast<std::uint8_t>(i);
  platform.send({side_, robot.number},
                robot.outbox.compose(robot.world, id, robot.timeToBall, robot.intention));
}

}  // namespace libero
