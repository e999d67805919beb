// NodeInfo: the id, name and path of every node, as the builder keeps them in the program's
// arena (the path as a parent, a segment and an ordinal).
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
    CHECK(nodes[i]->id() == expected[i].id);
    CHECK(nodes[i]->name() == expected[i].name);
    CHECK(nodes[i]->path() == expected[i].path);
  }
}

TEST_CASE("A path is kept as the parent's, a segment and an ordinal", "[load][builder]") {
  Fixture f;
  REQUIRE(
      f.load("<root><BehaviorTree ID=\"Main\">\n"
             "  <Sequence name=\"top\"><Act/><Act/><Act name=\"x#2\"/></Sequence>\n"
             "</BehaviorTree></root>"));
  const auto& nodes = f.program->nodes();
  REQUIRE(nodes.size() == 5);
  CHECK(nodes[0]->parent == nullptr);
  CHECK(nodes[1]->parent == nodes[0]);
  CHECK(nodes[1]->segment() == "top");
  CHECK(nodes[1]->ordinal == 0);
  for (std::size_t i : {2, 3}) {
    INFO("node " << i);
    CHECK(nodes[i]->parent == nodes[1]);
    CHECK(nodes[i]->segment() == "Act");
    CHECK(nodes[i]->ordinal == i - 1);
    // The segment is the name's view, and the name the kind's: no text of their own.
    CHECK(nodes[i]->segmentText == nodes[i]->nameText);
    CHECK(nodes[i]->nameText == nodes[i]->idText);
  }
  CHECK(nodes[2]->idText == nodes[3]->idText);  // each distinct text is kept once
  // A name that looks like an ordinal is a name.
  CHECK(nodes[4]->segment() == "x#2");
  CHECK(nodes[4]->ordinal == 0);
  CHECK(nodes[4]->path() == "Main/top/x#2");
}

TEST_CASE("A port binding holds a slot or a literal in one word", "[load][builder]") {
  PortBinding b;
  CHECK(b.slot() == kNoSlot);
  CHECK(b.literalValue() == nullptr);
  b.bindSlot(0);
  CHECK(b.slot() == 0);
  CHECK(b.literalValue() == nullptr);
  b.bindSlot(kNoSlot - 1);  // the largest slot
  CHECK(b.slot() == kNoSlot - 1);
  const Value literal = 2.5;
  b.bindLiteral(&literal);
  CHECK(b.slot() == kNoSlot);
  CHECK(b.literalValue() == &literal);
  CHECK(std::get<double>(b.literal()) == 2.5);
  b.bindSlot(kNoSlot);  // an error left it unbound
  CHECK(b.slot() == kNoSlot);
  CHECK(std::holds_alternative<std::monostate>(b.literal()));
  static_assert(sizeof(void*) != 8 || sizeof(PortBinding) == 16);
}
