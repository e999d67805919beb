// Every NodeDef and AttributeDef carries the 1-based line and column where it is written.
#include <catch2/catch.hpp>

#include "unit/load/load_helpers.hpp"

using namespace libero;

namespace {
std::string loc(const SourceLocation& w) {
  return std::to_string(w.line) + ":" + std::to_string(w.column);
}
}  // namespace

TEST_CASE("XML locations: elements at their '<', attributes at their name", "[load][location]") {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n"                                   // 1
      "<!-- a <comment> with name=\"x\" -->\n"                      // 2
      "<root BTCPP_format=\"4\"  main_tree_to_execute=\"Main\">\n"  // 3
      "  <include path=\"a.xml\"/>\n"                               // 4
      "  <BehaviorTree ID=\"Main\">\n"                              // 5
      "    <Sequence\n"                                             // 6
      "        name=\"s\">\n"                                       // 7
      "      <Act   value=\"1\"  name='A'/>\n"                      // 8
      "      <Act _skipIf=\"a > b\" value=\"2\"/>\n"                // 9
      "      <Act name=\"value=3\" value=\"4\"/>\n"                 // 10
      "\t<Act val=\"1\" value2=\"2\" value = \"3\"/>\n"             // 11
      "    </Sequence>\n"
      "  </BehaviorTree>\n"
      "</root>\n";
  Diagnostics diag;
  Document d = readXml(xml, "f.xml", diag);
  REQUIRE(diag.str() == "");
  CHECK(d.mainTreeWhere.str() == "f.xml:3:25");
  CHECK(loc(d.includes.at(0).where) == "4:12");
  const NodeDef& tree = d.definitions.at(0);
  CHECK(loc(tree.where) == "5:3");
  CHECK(loc(tree.attribute("ID")->where) == "5:17");
  const NodeDef& seq = tree.children.at(0);
  CHECK(loc(seq.where) == "6:5");
  CHECK(loc(seq.attribute("name")->where) == "7:9");
  const auto& acts = seq.children;
  REQUIRE(acts.size() == 4);
  CHECK(loc(acts[0].where) == "8:7");
  CHECK(loc(acts[0].attribute("value")->where) == "8:14");
  CHECK(loc(acts[0].attribute("name")->where) == "8:25");
  CHECK(loc(acts[1].attribute("value")->where) == "9:28");
  CHECK(loc(acts[2].attribute("value")->where) == "10:27");
  CHECK(loc(acts[3].where) == "11:2");
  CHECK(loc(acts[3].attribute("val")->where) == "11:7");
  CHECK(loc(acts[3].attribute("value2")->where) == "11:15");
  CHECK(loc(acts[3].attribute("value")->where) == "11:26");
}

TEST_CASE("XML locations count characters, not bytes, and skip a byte-order mark",
          "[load][location]") {
  const std::string xml =
      "\xEF\xBB\xBF<root>\n  <BehaviorTree ID=\"M\"><Act name=\"\xC3\xA9t\xC3\xA9\" value=\"1\"/>"
      "</BehaviorTree>\n</root>";
  Diagnostics diag;
  Document d = readXml(xml, "f.xml", diag);
  REQUIRE(diag.str() == "");
  const NodeDef& act = d.definitions.at(0).children.at(0);
  CHECK(loc(d.definitions[0].where) == "2:3");
  CHECK(loc(act.where) == "2:24");
  CHECK(loc(act.attribute("value")->where) == "2:40");
}

// The reader parses in place, so each name's offset in the text is its position: values that
// pugixml rewrites (entities decoded, CRLF and tabs normalised) must not shift what follows.
TEST_CASE("XML locations stay exact after entities and CRLF line ends in values",
          "[load][location]") {
  const std::string xml =
      "<root main_tree_to_execute=\"M\">\r\n"             // 1
      "<BehaviorTree ID=\"M\">\r\n"                       // 2
      "  <Act a=\"x &amp;&lt; y\r\n z\" b=\"&#65;\"\r\n"  // 3, 4
      "       c=\"1\"/>\r\n"                              // 5
      "</BehaviorTree>\r\n</root>\r\n";
  Diagnostics diag;
  Document d = readXml(xml, "crlf.xml", diag);
  REQUIRE(diag.str() == "");
  const NodeDef& act = d.definitions.at(0).children.at(0);
  CHECK(act.attribute("a")->value == "x &< y  z");
  CHECK(act.attribute("b")->value == "A");
  CHECK(loc(act.where) == "3:3");
  CHECK(loc(act.attribute("a")->where) == "3:8");
  CHECK(loc(act.attribute("b")->where) == "4:5");
  CHECK(loc(act.attribute("c")->where) == "5:8");
}

// Every location of a file shares one interned name: copying a location copies a pointer.
TEST_CASE("File names of locations are interned and compare with strings", "[load][location]") {
  const SourceLocation a{std::string("/a/rather/long/path/to/trees/striker.xml"), 1, 2};
  const SourceLocation b{"/a/rather/long/path/to/trees/striker.xml", 3, 4};
  CHECK(&a.file.str() == &b.file.str());
  CHECK(a.file == "/a/rather/long/path/to/trees/striker.xml");
  CHECK_FALSE(a.file == "/a/rather/long/path/to/trees/keeper.xml");
  CHECK(a.str() == "/a/rather/long/path/to/trees/striker.xml:1:2");
  CHECK(SourceLocation{}.file.empty());
  CHECK(SourceLocation{}.str() == "<input>");
}

TEST_CASE(
    "YAML locations: nodes at their tag, attributes at their key, the ID shorthand at its value",
    "[load][location]") {
  const std::string yaml =
      "libero: 1\n"                                       // 1
      "main: Striker\n"                                   // 2
      "include: [common.yaml, more.yaml]\n"               // 3
      "definitions:\n"                                    // 4
      "  - BehaviorTree: Striker\n"                       // 5
      "    root:\n"                                       // 6
      "      Sequence:\n"                                 // 7
      "        name: attack\n"                            // 8
      "        children:\n"                               // 9
      "          - ApproachBall: {speed: 0.5, x: {k}}\n"  // 10
      "          - AlwaysSuccess\n"                       // 11
      "          - SubTree: Shoot\n";                     // 12
  Diagnostics diag;
  Document d = readYaml(yaml, "f.yaml", diag);
  REQUIRE(diag.str() == "");
  CHECK(d.mainTreeWhere.str() == "f.yaml:2:1");
  CHECK(loc(d.includes.at(0).where) == "3:11");
  CHECK(loc(d.includes.at(1).where) == "3:24");
  const NodeDef& tree = d.definitions.at(0);
  CHECK(loc(tree.where) == "5:5");
  CHECK(loc(tree.attribute("ID")->where) == "5:19");
  const NodeDef& seq = tree.children.at(0);
  CHECK(loc(seq.where) == "7:7");
  CHECK(loc(seq.attribute("name")->where) == "8:9");
  CHECK(loc(seq.children.at(0).where) == "10:13");
  CHECK(loc(seq.children[0].attribute("speed")->where) == "10:28");
  CHECK(loc(seq.children[0].attribute("x")->where) == "10:40");
  CHECK(loc(seq.children.at(1).where) == "11:13");
  CHECK(loc(seq.children.at(2).attribute("ID")->where) == "12:22");
}

TEST_CASE("YAML locations count characters, not bytes", "[load][location]") {
  Diagnostics diag;
  Document d =
      readYaml("definitions:\n  - A: {name: \xC3\xA9t\xC3\xA9, value: 1}\n", "f.yaml", diag);
  REQUIRE(diag.str() == "");
  CHECK(loc(d.definitions.at(0).attribute("value")->where) == "2:20");
}
