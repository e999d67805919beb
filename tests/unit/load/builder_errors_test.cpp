// Builder errors: every class of problem in a readable file is reported with its message,
// hint and the file:line:col of the element or attribute at fault.
#include <catch2/catch.hpp>

#include <algorithm>

#include "support/fixtures.hpp"
#include "unit/load/load_helpers.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::TempDir;

namespace {
// Builds `xml` (as test.xml) and returns every diagnostic, one per line.
std::string buildErrors(Fixture& f, const std::string& xml) {
  CHECK_FALSE(f.load(xml));
  return f.diag.str();
}
}  // namespace

TEST_CASE("an unknown node is reported with a suggestion", "[load][builder]") {
  Fixture f;
  CHECK(
      buildErrors(
          f,
          "<root>\n<BehaviorTree ID=\"M\">\n  <Sequnce><Act/></Sequnce>\n</BehaviorTree></root>") ==
      "test.xml:3:3: error: unknown node 'Sequnce' (did you mean 'Sequence'?)\n");
}

TEST_CASE("the children of an unknown node are still checked, and only they", "[load][builder]") {
  // Issue #2: every error at once. An unknown kind has no child count or ports to check, but
  // what is below it, and its own pre/post-condition scripts, are checked as anywhere else.
  Fixture f;
  CHECK(buildErrors(f,
                    "<root><BehaviorTree ID=\"M\">\n"
                    "  <Sequnce _skipIf=\"ball_knwn\">\n"
                    "    <Move sped=\"1\"/>\n"
                    "    <Falback><Actt/></Falback>\n"
                    "    <Control><Move speed=\"x\"/></Control>\n"
                    "  </Sequnce>\n"
                    "</BehaviorTree></root>") ==
        "test.xml:2:3: error: unknown node 'Sequnce' (did you mean 'Sequence'?)\n"
        "test.xml:3:11: error: 'Move' has no port named 'sped' (did you mean 'speed'?)\n"
        "test.xml:3:5: error: 'Move' is missing the required port 'speed' (double) (m/s)\n"
        "test.xml:4:5: error: unknown node 'Falback' (did you mean 'Fallback'?)\n"
        "test.xml:4:14: error: unknown node 'Actt' (did you mean 'Act'?)\n"
        "test.xml:5:5: error: <Control> needs an ID attribute naming the node\n"
        "test.xml:5:20: error: 'x' is not a valid double for port 'speed' of 'Move'\n"
        "test.xml:2:12: error: unknown name 'ball_knwn' in 'ball_knwn' (did you mean "
        "'ball_known'?)\n");
}

TEST_CASE("a definition called from several places reports each of its problems once",
          "[load][builder]") {
  // S is compiled for each call, and k is an entry of each call's scope: the clash is still one
  // mistake, at one place.
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"T\">\n"
                    "<BehaviorTree ID=\"T\"><Sequence><SubTree ID=\"S\"/><SubTree ID=\"S\"/>"
                    "</Sequence></BehaviorTree>\n"
                    "<BehaviorTree ID=\"S\"><Sequence>\n"
                    "  <Move speed=\"1\" taget=\"1;2\"/>\n"
                    "  <Move speed=\"1\" target=\"{k}\"/><Copy in=\"{k}\"/>\n"
                    "</Sequence></BehaviorTree>\n"
                    "</root>") ==
        "test.xml:4:19: error: 'Move' has no port named 'taget' (did you mean 'target'?)\n"
        "test.xml:5:39: error: blackboard entry 'T/Sequence/S#1/k' is used here as double but it "
        "is a vec2 entry (first declared at test.xml:5:19)\n");
}

// A fuzzer's file: each tree calls the next twice, so the program doubles at every level.
TEST_CASE("a program that expands past the node limit is refused before it takes the memory",
          "[load][builder]") {
  Fixture f;
  std::string xml = "<root main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < 24; ++i)
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><Sequence><SubTree ID=\"T" +
           std::to_string(i + 1) + "\"/><SubTree ID=\"T" + std::to_string(i + 1) +
           "\"/></Sequence></BehaviorTree>\n";
  xml += "<BehaviorTree ID=\"T24\"><AlwaysSuccess/></BehaviorTree>\n</root>";
  const std::string errors = buildErrors(f, xml);
  CHECK(errors.find("error: the program expands to more than 200000 nodes") != std::string::npos);
  CHECK(std::count(errors.begin(), errors.end(), '\n') == 1);  // reported once
}

TEST_CASE("an unknown port is reported at the attribute with a suggestion", "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(f,
                    "<root><BehaviorTree ID=\"M\">\n  <Move speed=\"1\" "
                    "taget=\"1;2\"/>\n</BehaviorTree></root>") ==
        "test.xml:2:19: error: 'Move' has no port named 'taget' (did you mean 'target'?)\n");
}

TEST_CASE("a missing required port is reported at the element", "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(f, "<root><BehaviorTree ID=\"M\">\n  <Move/>\n</BehaviorTree></root>") ==
        "test.xml:2:3: error: 'Move' is missing the required port 'speed' (double) (m/s)\n");
}

TEST_CASE("a literal that does not parse as the port's type is reported at the attribute",
          "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(
            f,
            "<root><BehaviorTree ID=\"M\">\n  <Move speed=\"abc\" target=\"1;x\" pose=\"1;2\" "
            "fast=\"yes\" count=\"1.5\"/>\n</BehaviorTree></root>") ==
        "test.xml:2:9: error: 'abc' is not a valid double for port 'speed' of 'Move'\n"
        "test.xml:2:21: error: '1;x' is not a valid vec2 for port 'target' of 'Move' (write x;y)\n"
        "test.xml:2:34: error: '1;2' is not a valid pose2 for port 'pose' of 'Move' (write "
        "x;y;theta)\n"
        "test.xml:2:45: error: 'yes' is not a valid bool for port 'fast' of 'Move'\n"
        "test.xml:2:56: error: '1.5' is not a valid int for port 'count' of 'Move'\n");
}

TEST_CASE("a literal outside a port's choices is reported with the choices and a suggestion",
          "[load][builder]") {
  Fixture f;
  NodeKind kind = *f.registry.find("Check");
  kind.manifest.id = "IsState";
  kind.manifest.ports = {choicePort("state", {"ready", "set", "playing"})};
  REQUIRE(f.registry.add(kind));
  CHECK(buildErrors(f,
                    "<root><BehaviorTree ID=\"M\"><Sequence>\n"
                    "  <IsState state=\"redy\"/><IsState state=\"set\"/>\n"
                    "  <IsState state=\"{wanted}\"/><IsState state=\"halftime\"/>\n"
                    "</Sequence></BehaviorTree></root>") ==
        "test.xml:2:12: error: 'redy' is not a value of port 'state' of 'IsState': expected "
        "ready, set or playing (did you mean 'ready'?)\n"
        "test.xml:3:39: error: 'halftime' is not a value of port 'state' of 'IsState': expected "
        "ready, set or playing\n");
}

TEST_CASE("valid literals of every type load", "[load][builder]") {
  Fixture f;
  CHECK(f.load(
      "<root><BehaviorTree ID=\"M\"><Move speed=\"-0.5\" target=\"1;-2.5\" pose=\"1;2;3.14\" "
      "fast=\"True\" count=\"-7\" label=\"any text\"/></BehaviorTree></root>"));
  CHECK(f.diag.str() == "");
}

TEST_CASE("an output port given a literal is an error", "[load][builder]") {
  Fixture f;
  CHECK(
      buildErrors(
          f, "<root><BehaviorTree ID=\"M\">\n  <Locate where=\"1;2\"/>\n</BehaviorTree></root>") ==
      "test.xml:2:11: error: output port 'where' of 'Locate' needs a blackboard reference (write "
      "where=\"{where}\")\n");
}

TEST_CASE("a blackboard key used with two types is a clash, in both orders", "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(f,
                    "<root><BehaviorTree ID=\"M\"><Sequence>\n  <Copy out=\"{k}\"/>\n"
                    "  <Move speed=\"1\" target=\"{k}\"/>\n</Sequence></BehaviorTree></root>") ==
        "test.xml:3:19: error: blackboard entry 'k' is used here as vec2 but it is a double entry "
        "(first declared at "
        "test.xml:2:9)\n");
  Fixture g;
  CHECK(
      buildErrors(g,
                  "<root><BehaviorTree ID=\"M\"><Sequence>\n  <Move speed=\"1\" target=\"{k}\"/>\n"
                  "  <Copy out=\"{k}\"/>\n</Sequence></BehaviorTree></root>") ==
      "test.xml:3:9: error: blackboard entry 'k' is used here as double but it is a vec2 entry "
      "(first declared at "
      "test.xml:2:19)\n");
}

TEST_CASE("a cyclic subtree reference is an error that lists the cycle", "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(
            f,
            "<root main_tree_to_execute=\"A\">\n"
            "<BehaviorTree ID=\"A\"><SubTree ID=\"B\"/></BehaviorTree>\n"
            "<BehaviorTree ID=\"B\"><Sequence><Act/><SubTree ID=\"A\"/></Sequence></BehaviorTree>\n"
            "</root>") == "test.xml:3:38: error: cyclic reference: A -> B -> A\n");
}

TEST_CASE("a definition ID given twice is an error at the second", "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(
            f,
            "<root main_tree_to_execute=\"A\">\n<BehaviorTree ID=\"A\"><Act/></BehaviorTree>\n"
            "<BehaviorTree ID=\"A\"><Act/></BehaviorTree>\n</root>") ==
        "test.xml:3:15: error: duplicate definition ID 'A' (first defined at test.xml:2:1)\n");
}

TEST_CASE("a TreeNodesModel port without default is mandatory on every SubTree",
          "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\"><SubTree ID=\"S\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"S\"><Copy in=\"{speed}\"/></BehaviorTree>\n"
                    "<TreeNodesModel><SubTree ID=\"S\">\n  <input_port "
                    "name=\"speed\"/>\n</SubTree></TreeNodesModel>\n"
                    "</root>") ==
        "test.xml:2:22: error: <SubTree ID=\"S\"> is missing the mandatory port 'speed' (declared "
        "in the "
        "TreeNodesModel at test.xml:5:3)\n");
}

TEST_CASE("a TreeNodesModel port default applies when the SubTree omits the port",
          "[load][builder]") {
  Fixture f;
  REQUIRE(f.load(
      "<root main_tree_to_execute=\"M\">\n"
      "<BehaviorTree ID=\"M\"><Sequence><SubTree ID=\"S\"/><SubTree ID=\"S\" name=\"fast\" "
      "speed=\"5\"/>"
      "</Sequence></BehaviorTree>\n"
      "<BehaviorTree ID=\"S\"><Copy in=\"{speed}\" out=\"{@result}\"/></BehaviorTree>\n"
      "<TreeNodesModel><SubTree ID=\"S\"><input_port name=\"speed\" default=\"0.7\"/></SubTree>"
      "</TreeNodesModel></root>"));
  SlotId result = f.schema.find("result");
  REQUIRE(result != kNoSlot);
  f.tick();
  // The second SubTree ran last and gave its own literal; the first used the default.
  CHECK(*f.blackboard->get<double>(result) == Approx(6.0));
  CHECK(f.blackboard->writeCount(result) == 2);
  SlotId firstSpeed = f.schema.find("M/Sequence/S/speed");  // the first SubTree's own entry
  REQUIRE(firstSpeed != kNoSlot);
  CHECK(std::get<double>(f.schema.initial(firstSpeed)) == Approx(0.7));
}

TEST_CASE("several definitions without main_tree_to_execute is an error", "[load][builder]") {
  Fixture f;
  CHECK(
      buildErrors(f,
                  "<root>\n<BehaviorTree ID=\"A\"><Act/></BehaviorTree>\n"
                  "<BehaviorTree ID=\"B\"><Act/></BehaviorTree>\n</root>") ==
      "test.xml:1:1: error: several definitions and no main_tree_to_execute: say which one runs\n");
}

TEST_CASE("an unknown main tree is reported at main_tree_to_execute with a suggestion",
          "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(f,
                    "<root\n  main_tree_to_execute=\"Mian\">\n<BehaviorTree "
                    "ID=\"Main\"><Act/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Other\"><Act/></BehaviorTree>\n</root>") ==
        "test.xml:2:3: error: main behaviour 'Mian' is not defined (did you mean 'Main'?)\n");
}

TEST_CASE("a tree with two root nodes is an error", "[load][builder]") {
  Fixture f;
  CHECK(buildErrors(f, "<root>\n  <BehaviorTree ID=\"M\"><Act/><Act/></BehaviorTree>\n</root>") ==
        "test.xml:2:3: error: <BehaviorTree ID=\"M\"> must have exactly one root node, found 2\n");
}

TEST_CASE("builder errors in a YAML file carry YAML locations", "[load][builder][yaml]") {
  Fixture f;
  Diagnostics diag;
  Document d = readYaml(
      "definitions:\n  - BehaviorTree: M\n    root:\n      Sequence:\n        children:\n"
      "          - Sequnce\n          - Move: {sped: 1}\n",
      "t.yaml", diag);
  REQUIRE(diag.str() == "");
  CHECK(buildProgram(f.registry, f.schema, f.params, {d}, {}, diag) == nullptr);
  CHECK(diag.str() ==
        "t.yaml:6:13: error: unknown node 'Sequnce' (did you mean 'Sequence'?)\n"
        "t.yaml:7:20: error: 'Move' has no port named 'sped' (did you mean 'speed'?)\n"
        "t.yaml:7:13: error: 'Move' is missing the required port 'speed' (double) (m/s)\n");
}

TEST_CASE("a missing include is reported at the include", "[load][include]") {
  TempDir dir;
  std::string main = dir.write("main.xml", "<root>\n  <include path=\"sub/none.xml\"/>\n</root>");
  Diagnostics diag;
  readDocuments({main}, diag);
  CHECK(diag.str() ==
        main + ":2:12: error: included file '" + dir.path("sub/none.xml") + "' does not exist\n");
  Diagnostics yamlDiag;
  std::string y = dir.write("main.yaml", "include:\n  - gone.yaml\n");
  readDocuments({y}, yamlDiag);
  CHECK(yamlDiag.str() ==
        y + ":2:5: error: included file '" + dir.path("gone.yaml") + "' does not exist\n");
}

TEST_CASE("an include is resolved relative to the including file, in either syntax",
          "[load][include]") {
  TempDir dir;
  std::string main = dir.write("main.xml",
                               "<root main_tree_to_execute=\"M\"><include path=\"lib/a.yaml\"/>"
                               "<BehaviorTree ID=\"M\"><SubTree ID=\"A\"/></BehaviorTree></root>");
  dir.write("lib/a.yaml",
            "include: [b.xml]\ndefinitions:\n  - BehaviorTree: A\n    root: {SubTree: B}\n");
  dir.write("lib/b.xml", "<root><BehaviorTree ID=\"B\"><Act name=\"leaf\"/></BehaviorTree></root>");
  Diagnostics diag;
  auto docs = readDocuments({main}, diag);
  REQUIRE(diag.str() == "");
  REQUIRE(docs.size() == 3);
  Fixture f;
  auto program = buildProgram(f.registry, f.schema, f.params, docs, {}, diag);
  CHECK(diag.str() == "");
  REQUIRE(program);
  CHECK(program->mainId() == "M");
  CHECK(program->nodes().size() == 4);  // M, A, B, leaf
}
