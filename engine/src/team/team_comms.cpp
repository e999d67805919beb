#include <libero/team_comms.hpp>

#include <cmath>

namespace libero {

void TeamInbox::receive(WorldModel& world, const std::vector<std::string>& roleNames) {
  const double now = world.time;
  for (const auto& bytes : world.messages) {
    TeamMessageError e = decodeTeamMessage(bytes.data(), bytes.size(), scratch_);
    if (e != TeamMessageError::None) {
      drops_.count(e);
      continue;
    }
    // Our own broadcast echoed back (UDP) or another team's message on a shared port.
    if (scratch_.number == world.number || scratch_.team != world.team) continue;
    Entry& entry = table_[scratch_.number];
    // A late duplicate or reordered packet must not overwrite a newer message: sequence
    // numbers compare modulo 2^16.
    if (entry.valid && now - entry.received < silentTimeout &&
        static_cast<std::int16_t>(scratch_.sequence - entry.message.sequence) <= 0)
      continue;
    entry.message = scratch_;
    entry.received = now;
    entry.valid = true;
    ++accepted_;
  }
  world.teamBalls.clear();
  for (int n = 1; n <= static_cast<int>(kMaxAssignedPlayers); ++n) {
    Entry& entry = table_[static_cast<std::size_t>(n)];
    if (!entry.valid) continue;
    const double age = now - entry.received;
    if (age > silentTimeout) {
      entry.valid = false;  // silent too long: forgotten
      continue;
    }
    const TeamMessage& m = entry.message;
    PerceivedRobot* robot = nullptr;
    for (auto& r : world.teammates)
      if (r.number == n) robot = &r;
    if (!robot) {
      world.teammates.emplace_back();
      robot = &world.teammates.back();
      robot->number = n;
      robot->teammate = true;
      robot->pose = m.pose;
      robot->age = age;
    }
    robot->fallen = m.fallen;
    robot->role = m.role < roleNames.size() ? roleNames[m.role] : std::string();
    robot->timeToBall = m.timeToBall;  // as estimated when sent; `age` says how old
    robot->passSignal = m.passSignal;
    robot->passReceiver = m.passReceiver;
    robot->passTarget = m.passTarget;
    if (m.ballValid) world.teamBalls.push_back({n, m.ball, m.ballDistance, m.ballAge + age});
  }
}

const TeamInbox::Entry* TeamInbox::fresh(int number, double now) const {
  if (number < 1 || number > static_cast<int>(kMaxAssignedPlayers)) return nullptr;
  const Entry& e = table_[static_cast<std::size_t>(number)];
  return e.valid && now - e.received <= silentTimeout ? &e : nullptr;
}

bool TeamInbox::hearsAnyone(double now) const {
  for (int n = 1; n <= static_cast<int>(kMaxAssignedPlayers); ++n)
    if (fresh(n, now)) return true;
  return false;
}

const std::vector<std::uint8_t>& TeamOutbox::compose(const WorldModel& w, std::uint8_t role,
                                                     double timeToBall,
                                                     const TeamIntention& intention) {
  TeamMessage& m = message_;
  m.number = static_cast<std::uint8_t>(w.number);
  m.team = static_cast<std::uint8_t>(w.team);
  m.sequence = ++sequence_;
  m.alive = true;
  m.fallen = w.fallen;
  m.penalized = w.penalized;
  m.pose = w.self;
  m.ballValid = w.ballAge < 1e8;
  m.ball = w.ballField;
  m.ballAge = m.ballValid ? w.ballAge : 1e9;
  m.ballDistance = (w.ballField - w.self.position()).norm();
  m.role = role;
  m.timeToBall = timeToBall;
  m.passSignal = intention.passSignal;
  m.passReceiver = static_cast<std::uint8_t>(intention.passReceiver);
  m.passTarget = intention.passTarget;
  m.assigned = intention.assigned;
  encodeTeamMessage(m, bytes_);
  return bytes_;
}

}  // namespace libero
