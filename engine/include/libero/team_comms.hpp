#pragma once
// One robot's side of the team channel (docs/team.md): the inbox decodes the messages that
// arrived this cycle, keeps the last message of every teammate, and fills the WorldModel's
// teammates (role, time to ball, pass fields, age) and team balls; the outbox encodes what the
// robot tells the others after its tick.
#include <libero/team_message.hpp>
#include <libero/world.hpp>

#include <array>
#include <string>
#include <vector>

namespace libero {

class TeamInbox {
 public:
  struct Entry {
    TeamMessage message;
    double received = -1e9;  // receiver's clock when it arrived
    bool valid = false;
  };

  // Teammates not heard from for this long (seconds) are forgotten (team.silent_timeout).
  double silentTimeout = 2.0;

  // Decodes `world.messages`, updates the table, then merges the fresh entries into
  // `world.teammates` (by number; a teammate heard but not seen is added from its message)
  // and replaces `world.teamBalls`. `roleNames[i]` names role id i.
  void receive(WorldModel& world, const std::vector<std::string>& roleNames);

  // Entry of player `number` (1..7), or null when it is not fresh at time `now`.
  const Entry* fresh(int number, double now) const;
  // Whether any teammate was heard within the silent timeout.
  bool hearsAnyone(double now) const;
  const TeamMessageDrops& drops() const { return drops_; }
  std::uint64_t accepted() const { return accepted_; }

 private:
  std::array<Entry, kMaxAssignedPlayers + 1> table_{};  // by player number
  TeamMessageDrops drops_;
  std::uint64_t accepted_ = 0;
  TeamMessage scratch_;
};

// What a robot says of itself; TeamOutbox::compose fills the rest from its WorldModel.
struct TeamIntention {
  bool passSignal = false;
  int passReceiver = 0;
  Vec2 passTarget{0, 0};
  std::array<std::uint8_t, kMaxAssignedPlayers> assigned{kNoRole, kNoRole, kNoRole, kNoRole,
                                                         kNoRole, kNoRole, kNoRole};
};

class TeamOutbox {
 public:
  // Encodes this cycle's message (the sequence number advances); the bytes stay valid until the
  // next call.
  const std::vector<std::uint8_t>& compose(const WorldModel& world, std::uint8_t role,
                                           double timeToBall, const TeamIntention& intention);
  std::uint16_t sequence() const { return sequence_; }

 private:
  std::uint16_t sequence_ = 0;
  TeamMessage message_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace libero
