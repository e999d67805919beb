#pragma once
// The team message: what one robot tells its teammates every cycle (docs/team.md has the
// layout byte by byte). One binary layout for sim2d's team channel and for UDP on a robot,
// encoded field by field in little-endian order (never a struct memcpy), so that robots of
// different builds and architectures understand each other.
#include <libero/types.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace libero {

inline constexpr std::uint8_t kTeamMessageMagic[4] = {'L', 'B', 'T', 'M'};
inline constexpr std::uint8_t kTeamMessageVersion = 1;
inline constexpr std::size_t kTeamMessageSize = 64;
inline constexpr std::size_t kMaxAssignedPlayers = 7;
inline constexpr std::uint8_t kNoRole = 0xFF;

struct TeamMessage {
  std::uint8_t number = 0;  // player number, 1-based
  std::uint8_t team = 0;
  std::uint16_t sequence = 0;  // wraps around
  bool alive = true, fallen = false, penalized = false;
  Pose2 pose;
  bool ballValid = false;
  Vec2 ball{0, 0};          // field frame (the sender's own side convention: +x to the opponent)
  double ballAge = 1e9;     // seconds since the sender saw it
  double ballDistance = 0;  // the sender's distance to the ball: the sighting's confidence
  std::uint8_t role = kNoRole;  // index of the role key in the team file (sorted keys)
  double timeToBall = 1e9;      // seconds, the sender's own estimate
  // Intention.
  bool passSignal = false;
  std::uint8_t passReceiver = 0;
  Vec2 passTarget{0, 0};
  // Roles a captain assigns: entry i for player i+1 (kNoRole: none).
  std::array<std::uint8_t, kMaxAssignedPlayers> assigned{kNoRole, kNoRole, kNoRole, kNoRole,
                                                         kNoRole, kNoRole, kNoRole};
};

// Why a received message was dropped.
enum class TeamMessageError : std::uint8_t {
  None,
  TooShort,
  BadMagic,
  BadVersion,
  BadSize,
  BadValue
};

struct TeamMessageDrops {
  std::uint64_t tooShort = 0, badMagic = 0, badVersion = 0, badSize = 0, badValue = 0;
  std::uint64_t total() const { return tooShort + badMagic + badVersion + badSize + badValue; }
  void count(TeamMessageError e);
};

// Writes exactly kTeamMessageSize bytes into `out` (resized; no allocation once it has the size).
void encodeTeamMessage(const TeamMessage& m, std::vector<std::uint8_t>& out);
// Reads a message; on any problem returns the reason and leaves `out` unspecified.
TeamMessageError decodeTeamMessage(const std::uint8_t* data, std::size_t size, TeamMessage& out);

}  // namespace libero
