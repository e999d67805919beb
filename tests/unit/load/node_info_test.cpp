// NodeInfo: the id, name and path of every node, as the builder keeps them in the program's
// arena (the name and id as views into the path where they are its last segment).
#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace libero;
using libero::test::Fixture;

TEST_CASE("Every node keeps its id, name and path, whether or not the path ends with them",
          "[load][builder]") {
  Fixture f;
  REQUIRE(
      f.load("<root><BehaviorTree ID=\"Main\">\n"
             "  <Sequence>\n"
             "    <Act/>\n"
             "    <Act/>\n"
             "    <Act name=\"kick\"/>\n"
             "    <Action ID=\"Act\" name=\"a#1\"/>\n"
             "    <Action ID=\"Act\" name=\"Ac\"/>\n"
             "    <Act name=\"ct\"/>\n"
             "  </Sequence>\n"
             "</BehaviorTree></root>"));
  struct Expected {
    std::string_view id, name, path;
  };
  const Expected expected[] = {
      {"Main", "Main", "Main"},
      {"Sequence", "Sequence", "Main/Sequence"},
      {"Act", "Act", "Main/Sequence/Act#1"},
      {"Act", "Act", "Main/Sequence/Act#2"},
      {"Act", "kick", "Main/Sequence/kick"},
      {"Act", "a#1", "Main/Sequence/a#1"},
      {"Act", "Ac", "Main/Sequence/Ac"},
      {"Act", "ct", "Main/Sequence/ct"},
  };
  const auto& nodes = f.program->nodes();
  REQUIRE(nodes.size() == std::size(expected));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    INFO("node " << i);
    CHECK(nodes[i]->id == expected[i].id);
    CHECK(nodes[i]->name == expected[i].name);
    CHECK(nodes[i]->path == expected[i].path);
  }
}
