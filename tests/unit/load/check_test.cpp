// The check of `libero check` (issue #2): every top-level definition of the files given is
// compiled, whether the main behaviour reaches it or not, a library without a main is checked
// whole, and every problem is reported once. A run still builds only what the main reaches.
#include <catch2/catch.hpp>

#include <libero/check.hpp>

#include "support/fixtures.hpp"
#include "unit/load/load_helpers.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::TempDir;

namespace {

struct Checked {
  CheckSummary summary;
  std::string errors;  // every diagnostic, one per line
};

// Checks `xml` (as test.xml) as `libero check test.xml [--main main]` does.
Checked check(Fixture& f, const std::string& xml, const std::string& main = {}) {
  Diagnostics diag;
  Document doc = readXml(xml, "test.xml", diag);
  REQUIRE(diag.str() == "");
  Checked c;
  c.summary = checkDefinitions(f.registry, f.schema, f.params, {doc}, {"test.xml"}, main, diag);
  c.errors = diag.str();
  return c;
}

}  // namespace

TEST_CASE("a check reports the errors of a definition the main tree does not reach",
          "[load][check]") {
  const std::string xml =
      "<root main_tree_to_execute=\"T\">\n"
      "<BehaviorTree ID=\"T\"><Sequence><Move speed=\"1\"/><Act/></Sequence></BehaviorTree>\n"
      "<BehaviorTree ID=\"Unused\">\n"
      "  <Move sped=\"1\"/>\n"
      "</BehaviorTree>\n"
      "</root>";
  Fixture f;
  const Checked c = check(f, xml);
  CHECK(c.errors ==
        "test.xml:4:9: error: 'Move' has no port named 'sped' (did you mean 'speed'?)\n"
        "test.xml:4:3: error: 'Move' is missing the required port 'speed' (double) (m/s)\n");
  // A run builds what the main tree reaches, as before: the unused tree does not stop it.
  Fixture run;
  CHECK(run.load(xml));
  CHECK(run.diag.str() == "");
  CHECK(run.program->nodes().size() == 4);  // T, Sequence, Move, Act
}

TEST_CASE("a check of a clean file summarises the main and every definition compiled",
          "[load][check]") {
  Fixture f;
  const Checked c =
      check(f,
            "<root main_tree_to_execute=\"T\">\n"
            "<BehaviorTree ID=\"T\"><Sequence><SubTree ID=\"S\"/><Act/></Sequence></BehaviorTree>\n"
            "<BehaviorTree ID=\"S\"><Act/></BehaviorTree>\n"
            "<BehaviorTree ID=\"Unused\"><Move speed=\"1\"/></BehaviorTree>\n"
            "</root>");
  CHECK(c.errors == "");
  CHECK(c.summary.main == "T");
  CHECK(c.summary.mainNodes == 5);  // T, Sequence, S, its Act, Act
  CHECK(c.summary.definitions == 3);
}

TEST_CASE("a check with --main checks the file's main tree too", "[load][check]") {
  Fixture f;
  const Checked c = check(f,
                          "<root main_tree_to_execute=\"T\">\n"
                          "<BehaviorTree ID=\"T\">\n"
                          "  <Move speed=\"fast\"/>\n"
                          "</BehaviorTree>\n"
                          "<BehaviorTree ID=\"Other\"><Act/></BehaviorTree>\n"
                          "</root>",
                          "Other");
  CHECK(c.errors ==
        "test.xml:3:9: error: 'fast' is not a valid double for port 'speed' of 'Move'\n");
  CHECK(c.summary.main == "Other");
}

TEST_CASE("a library file without a main is checked whole", "[load][check]") {
  const std::string clean =
      "<root>\n"
      "<BehaviorTree ID=\"A\"><Move speed=\"1\"/></BehaviorTree>\n"
      "<BehaviorTree ID=\"C\"><SubTree ID=\"A\"/></BehaviorTree>\n";
  Fixture f;
  const Checked ok = check(f, clean + "</root>");
  CHECK(ok.errors == "");
  CHECK(ok.summary.main == "");
  CHECK(ok.summary.mainNodes == 0);
  CHECK(ok.summary.definitions == 2);

  Fixture g;
  const Checked bad = check(g, clean +
                                   "<BehaviorTree ID=\"B\">\n"
                                   "  <Sequnce><Act/></Sequnce>\n"
                                   "</BehaviorTree>\n"
                                   "<BehaviorTree ID=\"D\">\n"
                                   "  <SubTree ID=\"Aa\"/>\n"
                                   "</BehaviorTree>\n"
                                   "</root>");
  CHECK(bad.errors ==
        "test.xml:5:3: error: unknown node 'Sequnce' (did you mean 'Sequence'?)\n"
        "test.xml:8:3: error: unknown tree 'Aa' (did you mean 'A'?)\n");

  // A run still needs to know which definition runs.
  Fixture run;
  CHECK_FALSE(run.load(clean + "</root>"));
  CHECK(run.diag.str() ==
        "test.xml:1:1: error: several definitions and no main_tree_to_execute: say which one "
        "runs\n");
}

TEST_CASE("unreached state machines and arbitrators are checked, without call-site errors",
          "[load][check]") {
  // Chase's argument has no default: as the main it would need one, as a reference its caller
  // gives it; a check without a caller reports neither.
  Fixture f;
  const Checked c = check(f,
                          "<root main_tree_to_execute=\"T\">\n"
                          "<BehaviorTree ID=\"T\"><Act/></BehaviorTree>\n"
                          "<StateMachine ID=\"Chase\">\n"
                          "  <Argument name=\"speed\" type=\"double\"/>\n"
                          "  <InitialState name=\"approach\">\n"
                          "    <Transition><Goto state=\"kik\" if=\"action_done\"/></Transition>\n"
                          "    <Action><Move speed=\"{speed}\" taget=\"1;2\"/></Action>\n"
                          "  </InitialState>\n"
                          "  <TargetState name=\"kick\"><Action><Act/></Action></TargetState>\n"
                          "</StateMachine>\n"
                          "<Arbitrator ID=\"Pick\" policy=\"priorty\">\n"
                          "  <Option name=\"Go\" invoke=\"true\"><Act/></Option>\n"
                          "</Arbitrator>\n"
                          "</root>");
  CHECK(c.errors ==
        "test.xml:6:23: error: unknown state 'kik' in state machine 'Chase' (did you mean "
        "'kick'?)\n"
        "test.xml:7:35: error: 'Move' has no port named 'taget' (did you mean 'target'?)\n"
        "test.xml:11:23: error: unknown policy 'priorty' (did you mean 'priority'?)\n");
}

TEST_CASE("an unreached definition gets a scope of its own and needs no call site",
          "[load][check]") {
  // U's {k} is its own entry, not T's (a vec2 there, a double here); V's TreeNodesModel port
  // without default is mandatory for a caller, and a check has none.
  Fixture f;
  const Checked c =
      check(f,
            "<root main_tree_to_execute=\"T\">\n"
            "<BehaviorTree ID=\"T\"><Move speed=\"{k}\"/></BehaviorTree>\n"
            "<BehaviorTree ID=\"U\"><Move speed=\"1\" target=\"{k}\"/></BehaviorTree>\n"
            "<BehaviorTree ID=\"V\"><Copy in=\"{need}\"/></BehaviorTree>\n"
            "<TreeNodesModel><SubTree ID=\"V\"><input_port name=\"need\"/>"
            "</SubTree></TreeNodesModel>\n"
            "</root>");
  CHECK(c.errors == "");
  CHECK(c.summary.definitions == 3);
}

TEST_CASE("a check reports each problem once, however often its definition is reached",
          "[load][check]") {
  // S is called twice by the main tree; L twice by U, which nothing calls: L is checked where U
  // calls it, not once more on its own.
  Fixture f;
  const Checked c =
      check(f,
            "<root main_tree_to_execute=\"T\">\n"
            "<BehaviorTree ID=\"T\"><Sequence><SubTree ID=\"S\"/><SubTree ID=\"S\"/></Sequence>"
            "</BehaviorTree>\n"
            "<BehaviorTree ID=\"S\">\n"
            "  <Move speed=\"1\" taget=\"1;2\"/>\n"
            "</BehaviorTree>\n"
            "<BehaviorTree ID=\"L\">\n"
            "  <Move sped=\"1\"/>\n"
            "</BehaviorTree>\n"
            "<BehaviorTree ID=\"U\"><Sequence><SubTree ID=\"L\"/><SubTree ID=\"L\"/></Sequence>"
            "</BehaviorTree>\n"
            "</root>");
  CHECK(c.errors ==
        "test.xml:4:19: error: 'Move' has no port named 'taget' (did you mean 'target'?)\n"
        "test.xml:7:9: error: 'Move' has no port named 'sped' (did you mean 'speed'?)\n"
        "test.xml:7:3: error: 'Move' is missing the required port 'speed' (double) (m/s)\n");
  CHECK(c.summary.definitions == 4);
}

TEST_CASE("a check compiles the named files whole and their includes as far as they are used",
          "[load][check][include]") {
  TempDir dir;
  const std::string main =
      dir.write("main.xml",
                "<root main_tree_to_execute=\"M\"><include path=\"lib.xml\"/>\n"
                "<BehaviorTree ID=\"M\"><SubTree ID=\"A\"/></BehaviorTree></root>");
  const std::string lib = dir.write("lib.xml",
                                    "<root>\n<BehaviorTree ID=\"A\"><Act/></BehaviorTree>\n"
                                    "<BehaviorTree ID=\"B\">\n  <Actt/>\n</BehaviorTree>\n</root>");
  auto checkFile = [](const std::string& file) {
    Fixture f;
    Diagnostics diag;
    auto docs = readDocuments({file}, diag);
    REQUIRE(diag.str() == "");
    checkDefinitions(f.registry, f.schema, f.params, docs, {file}, {}, diag);
    return diag.str();
  };
  // lib.xml's B is its own file's business: reported when lib.xml is checked, not with every
  // file that includes it.
  CHECK(checkFile(main) == "");
  CHECK(checkFile(lib) == lib + ":4:3: error: unknown node 'Actt' (did you mean 'Act'?)\n");
}
