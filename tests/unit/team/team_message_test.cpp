#include <libero/team_comms.hpp>
#include <libero/team_message.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace libero;

namespace {

TeamMessage sample() {
  TeamMessage m;
  m.number = 3;
  m.team = 1;
  m.sequence = 0x1234;
  m.fallen = true;
  m.pose = {1.5, -2.25, 0.5};
  m.ballValid = true;
  m.ball = {3.0, 1.0};
  m.ballAge = 0.25;
  m.ballDistance = 1.75;
  m.role = 2;
  m.timeToBall = 4.5;
  m.passSignal = true;
  m.passReceiver = 4;
  m.passTarget = {2.0, -1.0};
  m.assigned[0] = 1;
  m.assigned[6] = 0;
  return m;
}

}  // namespace

TEST_CASE("team message: every field survives encode and decode", "[team][message]") {
  std::vector<std::uint8_t> bytes;
  encodeTeamMessage(sample(), bytes);
  REQUIRE(bytes.size() == kTeamMessageSize);
  TeamMessage m;
  REQUIRE(decodeTeamMessage(bytes.data(), bytes.size(), m) == TeamMessageError::None);
  CHECK(m.number == 3);
  CHECK(m.team == 1);
  CHECK(m.sequence == 0x1234);
  CHECK(m.fallen);
  CHECK_FALSE(m.penalized);
  CHECK(m.alive);
  CHECK(m.pose.x == Approx(1.5));
  CHECK(m.pose.y == Approx(-2.25));
  CHECK(m.pose.theta == Approx(0.5));
  CHECK(m.ballValid);
  CHECK(m.ball.x() == Approx(3.0));
  CHECK(m.ballAge == Approx(0.25));
  CHECK(m.ballDistance == Approx(1.75));
  CHECK(m.role == 2);
  CHECK(m.timeToBall == Approx(4.5));
  CHECK(m.passSignal);
  CHECK(m.passReceiver == 4);
  CHECK(m.passTarget.y() == Approx(-1.0));
  CHECK(m.assigned[0] == 1);
  CHECK(m.assigned[1] == kNoRole);
  CHECK(m.assigned[6] == 0);
}

TEST_CASE("team message: the layout is little-endian at the documented offsets",
          "[team][message]") {
  std::vector<std::uint8_t> b;
  encodeTeamMessage(sample(), b);
  CHECK(b[0] == 'L');
  CHECK(b[3] == 'M');
  CHECK(b[4] == kTeamMessageVersion);
  CHECK(b[5] == kTeamMessageSize);
  CHECK(b[6] == 3);                 // number
  CHECK(b[7] == 1);                 // team
  CHECK(b[8] == (1 | 2 | 8 | 16));  // alive, fallen, ball valid, pass signal
  CHECK(b[9] == 2);                 // role
  CHECK(b[10] == 0x34);             // sequence, low byte first
  CHECK(b[11] == 0x12);
  // pose.x = 1.5f = 0x3FC00000, little-endian
  CHECK(b[12] == 0x00);
  CHECK(b[14] == 0xC0);
  CHECK(b[15] == 0x3F);
  CHECK(b[44] == 4);  // pass receiver
  CHECK(b[56] == 1);  // assigned role of player 1
}

TEST_CASE("team message: malformed messages are dropped and counted per reason",
          "[team][message]") {
  std::vector<std::uint8_t> good;
  encodeTeamMessage(sample(), good);
  TeamMessage m;
  TeamMessageDrops drops;
  auto expect = [&](std::vector<std::uint8_t> b, TeamMessageError e) {
    TeamMessageError got = decodeTeamMessage(b.data(), b.size(), m);
    CHECK(got == e);
    drops.count(got);
  };
  expect({}, TeamMessageError::TooShort);
  expect({'L', 'B'}, TeamMessageError::TooShort);
  auto magic = good;
  magic[1] = 'X';
  expect(magic, TeamMessageError::BadMagic);
  auto version = good;
  version[4] = 2;
  expect(version, TeamMessageError::BadVersion);
  auto shorter = good;
  shorter.pop_back();
  expect(shorter, TeamMessageError::BadSize);
  auto longer = good;
  longer.push_back(0);
  expect(longer, TeamMessageError::BadSize);
  auto number = good;
  number[6] = 0;
  expect(number, TeamMessageError::BadValue);
  auto nan = good;
  nan[12] = 0x00, nan[13] = 0x00, nan[14] = 0xC0, nan[15] = 0x7F;  // quiet NaN
  expect(nan, TeamMessageError::BadValue);
  CHECK(drops.tooShort == 2);
  CHECK(drops.badMagic == 1);
  CHECK(drops.badVersion == 1);
  CHECK(drops.badSize == 2);
  CHECK(drops.badValue == 2);
  CHECK(drops.total() == 8);
}

TEST_CASE("team message: random bytes never crash the decoder", "[team][message]") {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> good;
  encodeTeamMessage(sample(), good);
  TeamMessage m;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> b = (i % 2) ? good : std::vector<std::uint8_t>(rng() % 100);
    for (auto& x : b)
      if (rng() % 8 == 0) x = static_cast<std::uint8_t>(rng());
    (void)decodeTeamMessage(b.data(), b.size(), m);
  }
  SUCCEED();
}

namespace {

std::vector<std::uint8_t> from(int number, std::uint16_t seq, double timeToBall,
                               std::uint8_t role = 0) {
  TeamMessage m;
  m.number = static_cast<std::uint8_t>(number);
  m.sequence = seq;
  m.pose = {static_cast<double>(number), 0, 0};
  m.ballValid = true;
  m.ball = {1, 2};
  m.ballAge = 0.5;
  m.ballDistance = 2;
  m.timeToBall = timeToBall;
  m.role = role;
  m.passReceiver = 5;
  std::vector<std::uint8_t> b;
  encodeTeamMessage(m, b);
  return b;
}

}  // namespace

TEST_CASE("team inbox: fills teammates and team balls from the cycle's messages", "[team][inbox]") {
  TeamInbox inbox;
  WorldModel w;
  w.number = 1;
  w.time = 10;
  PerceivedRobot seen;
  seen.number = 2;
  seen.teammate = true;
  seen.pose = {2.1, 0, 0};
  w.teammates = {seen};
  w.messages = {from(2, 1, 3.0, 1), from(3, 1, 5.0, 0), {1, 2, 3}};
  inbox.receive(w, {"defender", "striker"});
  REQUIRE(w.teammates.size() == 2);
  CHECK(w.teammates[0].number == 2);
  CHECK(w.teammates[0].pose.x == Approx(2.1));  // perception keeps its pose
  CHECK(w.teammates[0].role == "striker");
  CHECK(w.teammates[0].timeToBall == Approx(3.0));
  CHECK(w.teammates[0].passReceiver == 5);
  CHECK(w.teammates[1].number == 3);  // heard, not seen: added from its message
  CHECK(w.teammates[1].pose.x == Approx(3.0));
  CHECK(w.teammates[1].role == "defender");
  REQUIRE(w.teamBalls.size() == 2);
  CHECK(w.teamBalls[0].distance == Approx(2));
  CHECK(w.teamBalls[0].age == Approx(0.5));
  CHECK(inbox.drops().tooShort == 1);
  CHECK(inbox.accepted() == 2);
}

TEST_CASE("team inbox: the last message of a teammate counts until it is silent too long",
          "[team][inbox]") {
  TeamInbox inbox;
  inbox.silentTimeout = 2.0;
  WorldModel w;
  w.number = 1;
  w.time = 0;
  w.messages = {from(2, 1, 3.0)};
  inbox.receive(w, {"a"});
  w.messages.clear();
  w.teammates.clear();
  w.time = 1.5;
  inbox.receive(w, {"a"});
  REQUIRE(w.teammates.size() == 1);
  CHECK(w.teammates[0].age == Approx(1.5));
  REQUIRE(w.teamBalls.size() == 1);
  CHECK(w.teamBalls[0].age == Approx(2.0));  // its sighting's age plus the message's
  CHECK(inbox.hearsAnyone(1.5));
  w.teammates.clear();
  w.time = 2.5;
  inbox.receive(w, {"a"});
  CHECK(w.teammates.empty());
  CHECK(w.teamBalls.empty());
  CHECK_FALSE(inbox.hearsAnyone(2.5));
}

TEST_CASE("team inbox: an older sequence number does not overwrite a newer message",
          "[team][inbox]") {
  TeamInbox inbox;
  WorldModel w;
  w.number = 1;
  w.messages = {from(2, 10, 3.0), from(2, 9, 7.0)};
  inbox.receive(w, {"a"});
  CHECK(w.teammates.at(0).timeToBall == Approx(3.0));
  w.teammates.clear();
  w.messages = {from(2, 11, 4.0), from(1, 12, 0.0)};  // the second is our own echo
  inbox.receive(w, {"a"});
  REQUIRE(w.teammates.size() == 1);
  CHECK(w.teammates.at(0).timeToBall == Approx(4.0));
}

TEST_CASE("team outbox: sequence numbers advance by one per message", "[team][outbox]") {
  TeamOutbox out;
  WorldModel w;
  w.number = 2;
  w.ballAge = 0.1;
  TeamMessage m;
  auto& b1 = out.compose(w, 1, 2.0, {});
  REQUIRE(decodeTeamMessage(b1.data(), b1.size(), m) == TeamMessageError::None);
  CHECK(m.sequence == 1);
  auto& b2 = out.compose(w, 1, 2.0, {});
  REQUIRE(decodeTeamMessage(b2.data(), b2.size(), m) == TeamMessageError::None);
  CHECK(m.sequence == 2);
  CHECK(m.number == 2);
  CHECK(m.role == 1);
}
