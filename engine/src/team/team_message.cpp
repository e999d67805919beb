#include <libero/team_message.hpp>

#include <bit>
#include <cmath>
#include <cstring>

namespace libero {

namespace {

// Little-endian writers and readers on a byte cursor; floats travel as IEEE-754 binary32 bits.
struct Writer {
  std::uint8_t* p;
  void u8(std::uint8_t v) { *p++ = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFF));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v & 0xFFFF));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void f32(double v) { u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
};

struct Reader {
  const std::uint8_t* p;
  std::uint8_t u8() { return *p++; }
  std::uint16_t u16() {
    std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
  std::uint32_t u32() {
    std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  double f32() { return std::bit_cast<float>(u32()); }
};

enum Flag : std::uint8_t { Alive = 1, Fallen = 2, Penalized = 4, BallValid = 8, PassSignal = 16 };

}  // namespace

void TeamMessageDrops::count(TeamMessageError e) {
  switch (e) {
    case TeamMessageError::None: break;
    case TeamMessageError::TooShort: ++tooShort; break;
    case TeamMessageError::BadMagic: ++badMagic; break;
    case TeamMessageError::BadVersion: ++badVersion; break;
    case TeamMessageError::BadSize: ++badSize; break;
    case TeamMessageError::BadValue: ++badValue; break;
  }
}

void encodeTeamMessage(const TeamMessage& m, std::vector<std::uint8_t>& out) {
  out.resize(kTeamMessageSize);
  Writer w{out.data()};
  for (std::uint8_t b : kTeamMessageMagic) w.u8(b);
  w.u8(kTeamMessageVersion);
  w.u8(static_cast<std::uint8_t>(kTeamMessageSize));
  w.u8(m.number);
  w.u8(m.team);
  w.u8(static_cast<std::uint8_t>((m.alive ? Alive : 0) | (m.fallen ? Fallen : 0) |
                                 (m.penalized ? Penalized : 0) | (m.ballValid ? BallValid : 0) |
                                 (m.passSignal ? PassSignal : 0)));
  w.u8(m.role);
  w.u16(m.sequence);
  w.f32(m.pose.x);
  w.f32(m.pose.y);
  w.f32(m.pose.theta);
  w.f32(m.ball.x());
  w.f32(m.ball.y());
  w.f32(m.ballAge);
  w.f32(m.ballDistance);
  w.f32(m.timeToBall);
  w.u8(m.passReceiver);
  w.u8(0);
  w.u8(0);
  w.u8(0);
  w.f32(m.passTarget.x());
  w.f32(m.passTarget.y());
  for (std::uint8_t r : m.assigned) w.u8(r);
  w.u8(0);  // reserved, pads to 64 bytes
}

TeamMessageError decodeTeamMessage(const std::uint8_t* data, std::size_t size, TeamMessage& m) {
  if (size < 6) return TeamMessageError::TooShort;
  if (std::memcmp(data, kTeamMessageMagic, 4) != 0) return TeamMessageError::BadMagic;
  if (data[4] != kTeamMessageVersion) return TeamMessageError::BadVersion;
  if (data[5] != kTeamMessageSize || size != kTeamMessageSize) return TeamMessageError::BadSize;
  Reader r{data + 6};
  m.number = r.u8();
  m.team = r.u8();
  const std::uint8_t flags = r.u8();
  m.alive = flags & Alive;
  m.fallen = flags & Fallen;
  m.penalized = flags & Penalized;
  m.ballValid = flags & BallValid;
  m.passSignal = flags & PassSignal;
  m.role = r.u8();
  m.sequence = r.u16();
  m.pose.x = r.f32();
  m.pose.y = r.f32();
  m.pose.theta = r.f32();
  const double bx = r.f32(), by = r.f32();
  m.ball = {bx, by};
  m.ballAge = r.f32();
  m.ballDistance = r.f32();
  m.timeToBall = r.f32();
  m.passReceiver = r.u8();
  r.p += 3;
  const double tx = r.f32(), ty = r.f32();
  m.passTarget = {tx, ty};
  for (auto& a : m.assigned) a = r.u8();
  if (m.number == 0 || m.number > kMaxAssignedPlayers) return TeamMessageError::BadValue;
  for (double v : {m.pose.x, m.pose.y, m.pose.theta, bx, by, m.ballAge, m.ballDistance, tx, ty})
    if (!std::isfinite(v)) return TeamMessageError::BadValue;
  if (std::isnan(m.timeToBall)) return TeamMessageError::BadValue;
  return TeamMessageError::None;
}

}  // namespace libero
