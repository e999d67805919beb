#include <libero/team_comms.hpp>
#include <libero/udp_channel.hpp>

#include <catch2/catch.hpp>

#include <thread>

using namespace libero;

TEST_CASE("udp channel: team messages travel over loopback and decode into the world",
          "[team][udp]") {
  UdpChannel a, b;
  std::string error;
  REQUIRE(b.open("127.0.0.1", 0, "127.0.0.1", 9, error));
  REQUIRE(a.open("127.0.0.1", 0, "127.0.0.1", b.port(), error));
  TeamOutbox out;
  WorldModel sender;
  sender.number = 2;
  sender.self = {1, 2, 0};
  sender.ballAge = 0.2;
  REQUIRE(a.send(out.compose(sender, 0, 3.5, {})));
  REQUIRE(a.send({1, 2, 3}));  // garbage on the same port
  WorldModel w;
  w.number = 1;
  for (int i = 0; i < 200 && w.messages.size() < 2; ++i) {
    b.receive(w.messages);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  REQUIRE(w.messages.size() == 2);
  TeamInbox inbox;
  inbox.receive(w, {"striker"});
  REQUIRE(w.teammates.size() == 1);
  CHECK(w.teammates[0].number == 2);
  CHECK(w.teammates[0].pose.y == Approx(2));
  CHECK(w.teammates[0].timeToBall == Approx(3.5));
  CHECK(inbox.drops().tooShort == 1);
}

TEST_CASE("udp channel: receive never blocks and bad addresses are errors", "[team][udp]") {
  UdpChannel c;
  std::string error;
  CHECK_FALSE(c.open("127.0.0.x", 0, "127.0.0.1", 1, error));
  CHECK(error == "not an IPv4 address: '127.0.0.x'");
  REQUIRE(c.open("127.0.0.1", 0, "127.0.0.1", 1, error));
  std::vector<std::vector<std::uint8_t>> got;
  CHECK(c.receive(got) == 0);
}
