// Unused SubTree remaps (issue #2): an attribute of a <SubTree> call that remaps nothing the
// called definition uses, and that its TreeNodesModel or its arguments do not declare, is a load
// error at the attribute, with a did-you-mean over what the definition does use (docs/trees.md,
// "SubTree, remapping and _autoremap"). BehaviorTree.CPP accepts such an attribute silently.
#include <catch2/catch.hpp>

#include <libero/check.hpp>

#include "support/fixtures.hpp"

using namespace libero;
using libero::test::Fixture;

namespace {

// Builds `xml` (as test.xml) and returns every diagnostic, one per line.
std::string buildErrors(Fixture& f, const std::string& xml) {
  CHECK_FALSE(f.load(xml));
  return f.diag.str();
}

// The Shoot of the reviewer's file: it reads `aim` and `power`, and its model gives `power` a
// default.
const std::string kShoot =
    "<BehaviorTree ID=\"Shoot\"><Move speed=\"{power}\" target=\"{aim}\"/></BehaviorTree>\n"
    "<TreeNodesModel><SubTree ID=\"Shoot\"><input_port name=\"aim\"/>"
    "<input_port name=\"power\" default=\"0.8\"/></SubTree></TreeNodesModel>\n";

}  // namespace

TEST_CASE("a misspelt literal remap on a SubTree is an error with a suggestion",
          "[load][subtree][difference]") {
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\">\n"
                    "  <SubTree ID=\"Shoot\" aim=\"1;2\" powr=\"1.0\"/>\n"
                    "</BehaviorTree>\n" +
                        kShoot + "</root>") ==
        "test.xml:3:33: error: <SubTree ID=\"Shoot\"> remaps 'powr', which Shoot does not use "
        "(did you mean 'power'?)\n");
}

TEST_CASE("a misspelt key remap on a SubTree is an error with a suggestion",
          "[load][subtree][difference]") {
  Fixture f;
  CHECK(
      buildErrors(f,
                  "<root main_tree_to_execute=\"M\">\n"
                  "<BehaviorTree ID=\"M\">\n"
                  "  <SubTree ID=\"Go\" taget=\"{goal}\"/>\n"
                  "</BehaviorTree>\n"
                  "<BehaviorTree ID=\"Go\"><Move speed=\"1\" target=\"{target}\"/></BehaviorTree>\n"
                  "</root>") ==
      "test.xml:3:20: error: <SubTree ID=\"Go\"> remaps 'taget', which Go does not use (did you "
      "mean 'target'?)\n");
}

TEST_CASE("an unused remap far from every key lists what the definition uses",
          "[load][subtree][difference]") {
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\"><Sequence>\n"
                    "  <SubTree ID=\"Shoot\" aim=\"1;2\" velocity=\"2\"/>\n"
                    "  <SubTree ID=\"Idle\" mode=\"x\"/>\n"
                    "</Sequence></BehaviorTree>\n"
                    "<BehaviorTree ID=\"Idle\"><Act/></BehaviorTree>\n" +
                        kShoot + "</root>") ==
        "test.xml:3:33: error: <SubTree ID=\"Shoot\"> remaps 'velocity', which Shoot does not use "
        "(Shoot uses: aim, power)\n"
        "test.xml:4:22: error: <SubTree ID=\"Idle\"> remaps 'mode', which Idle does not use (Idle "
        "uses no keys)\n");
}

TEST_CASE("literal and key remaps read by the subtree, in any way, are used", "[load][subtree]") {
  // A port, a script, a pre-condition and a nested call's remap each use a remap; scripts are
  // compiled after the rest of the program, and count all the same.
  Fixture f;
  CHECK(
      f.load("<root main_tree_to_execute=\"M\">\n"
             "<BehaviorTree ID=\"M\"><SubTree ID=\"S\" power=\"1.0\" target=\"{goal}\" "
             "limit=\"2\" most=\"3\" pass=\"{p}\"/></BehaviorTree>\n"
             "<BehaviorTree ID=\"S\"><Sequence>\n"
             "  <Move speed=\"{power}\" target=\"{target}\" _skipIf=\"most &lt; 1\"/>\n"
             "  <Condition if=\"limit &gt; 1\"/>\n"
             "  <SubTree ID=\"T\" in=\"{pass}\"/>\n"
             "</Sequence></BehaviorTree>\n"
             "<BehaviorTree ID=\"T\"><Copy in=\"{in}\"/></BehaviorTree>\n"
             "</root>"));
  CHECK(f.diag.str() == "");
}

TEST_CASE("a remap used only by a nested _autoremap subtree is used", "[load][subtree]") {
  Fixture f;
  CHECK(
      f.load("<root main_tree_to_execute=\"M\">\n"
             "<BehaviorTree ID=\"M\"><SubTree ID=\"Outer\" target=\"{goal}\" speed=\"0.5\"/>"
             "</BehaviorTree>\n"
             "<BehaviorTree ID=\"Outer\"><Sequence><Act/><SubTree ID=\"Inner\" "
             "_autoremap=\"true\"/></Sequence></BehaviorTree>\n"
             "<BehaviorTree ID=\"Inner\"><Move speed=\"{speed}\" target=\"{target}\"/>"
             "</BehaviorTree>\n"
             "</root>"));
  CHECK(f.diag.str() == "");
}

TEST_CASE("a key passed on to a nested call is used by the definition that passes it",
          "[load][subtree]") {
  // Outer passes `target` to Inner as `where`, which Inner does not read: the mistake is the
  // inner call's, reported once, and not again as Outer's `target`.
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\"><SubTree ID=\"Outer\" target=\"{goal}\"/>"
                    "</BehaviorTree>\n"
                    "<BehaviorTree ID=\"Outer\"><SubTree ID=\"Inner\" where=\"{target}\"/>"
                    "</BehaviorTree>\n"
                    "<BehaviorTree ID=\"Inner\"><Move speed=\"1\" target=\"{aim}\"/>"
                    "</BehaviorTree>\n"
                    "</root>") ==
        "test.xml:3:46: error: <SubTree ID=\"Inner\"> remaps 'where', which Inner does not use "
        "(Inner uses: aim)\n");
}

TEST_CASE("a port declared in the TreeNodesModel may be given though the tree does not read it",
          "[load][subtree]") {
  // The model is the definition's interface, as Groot2 shows it: a caller that follows it is
  // right, even while the tree ignores a port.
  Fixture f;
  CHECK(
      f.load("<root main_tree_to_execute=\"M\">\n"
             "<BehaviorTree ID=\"M\"><SubTree ID=\"S\" spare=\"1\" other=\"{k}\"/>"
             "</BehaviorTree>\n"
             "<BehaviorTree ID=\"S\"><Act/></BehaviorTree>\n"
             "<TreeNodesModel><SubTree ID=\"S\"><input_port name=\"spare\"/>"
             "<output_port name=\"other\" default=\"{x}\"/></SubTree></TreeNodesModel>\n"
             "</root>"));
  CHECK(f.diag.str() == "");
}

TEST_CASE("the reserved attributes of a SubTree are never remaps", "[load][subtree]") {
  Fixture f;
  CHECK(
      f.load("<root main_tree_to_execute=\"M\">\n"
             "<BehaviorTree ID=\"M\"><SubTree ID=\"S\" name=\"s\" _autoremap=\"false\" "
             "_failureIf=\"false\" _successIf=\"false\" _skipIf=\"false\" _while=\"true\" "
             "_onSuccess=\"done = true\" _onFailure=\"done = false\" _onHalted=\"done = false\" "
             "_post=\"done = true\" _uid=\"7\" _description=\"text\"/></BehaviorTree>\n"
             "<BehaviorTree ID=\"S\"><Act/></BehaviorTree>\n"
             "</root>"));
  CHECK(f.diag.str() == "");
}

TEST_CASE("an unused remap is not reported when the called definition has errors of its own",
          "[load][subtree]") {
  // The misspelt port may be where the remap was meant to be read: one mistake, one error.
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\"><SubTree ID=\"S\" target=\"{goal}\"/></BehaviorTree>\n"
                    "<BehaviorTree ID=\"S\"><Move speed=\"1\" taget=\"{target}\"/></BehaviorTree>\n"
                    "</root>") ==
        "test.xml:3:38: error: 'Move' has no port named 'taget' (did you mean 'target'?)\n");
}

TEST_CASE("a misspelt state machine argument is an unused remap", "[load][subtree][fsm]") {
  // `speed` is not given, so nothing looks it up in the call's scope: the suggestion comes from
  // the machine's declared arguments. `target` is no argument but a key the action reads.
  const std::string chase =
      "<StateMachine ID=\"Chase\">\n"
      "  <Argument name=\"speed\" type=\"double\" default=\"0.5\"/>\n"
      "  <InitialState name=\"go\"><Action><Move speed=\"{speed}\" target=\"{target}\"/>"
      "</Action></InitialState>\n"
      "</StateMachine>\n";
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\">\n"
                    "  <SubTree ID=\"Chase\" sped=\"0.3\" target=\"1;2\"/>\n"
                    "</BehaviorTree>\n" +
                        chase + "</root>") ==
        "test.xml:3:23: error: <SubTree ID=\"Chase\"> remaps 'sped', which Chase does not use "
        "(did you mean 'speed'?)\n");
  Fixture ok;
  CHECK(
      ok.load("<root main_tree_to_execute=\"M\">\n"
              "<BehaviorTree ID=\"M\"><SubTree ID=\"Chase\" speed=\"0.3\" target=\"1;2\"/>"
              "</BehaviorTree>\n" +
              chase + "</root>"));
  CHECK(ok.diag.str() == "");
}

TEST_CASE("an arbitrator called through a SubTree uses the keys its options read",
          "[load][subtree][bdi]") {
  const std::string pick =
      "<Arbitrator ID=\"Pick\" policy=\"priority\">\n"
      "  <Option name=\"Go\" invoke=\"{go}\"><Act/></Option>\n"
      "</Arbitrator>\n";
  Fixture f;
  CHECK(buildErrors(f,
                    "<root main_tree_to_execute=\"M\">\n"
                    "<BehaviorTree ID=\"M\"><SubTree ID=\"Pick\" og=\"{want}\"/></BehaviorTree>\n" +
                        pick + "</root>") ==
        "test.xml:2:41: error: <SubTree ID=\"Pick\"> remaps 'og', which Pick does not use (did "
        "you mean 'go'?)\n");
  Fixture ok;
  CHECK(
      ok.load("<root main_tree_to_execute=\"M\">\n"
              "<BehaviorTree ID=\"M\"><SubTree ID=\"Pick\" go=\"{want}\"/></BehaviorTree>\n" +
              pick + "</root>"));
  CHECK(ok.diag.str() == "");
}

TEST_CASE("a check reports an unused remap in a definition nothing calls",
          "[load][subtree][check]") {
  Fixture f;
  Diagnostics diag;
  Document doc = readXml(
      "<root main_tree_to_execute=\"M\">\n"
      "<BehaviorTree ID=\"M\"><Act/></BehaviorTree>\n"
      "<BehaviorTree ID=\"Striker\">\n"
      "  <SubTree ID=\"Shoot\" aim=\"1;2\" powr=\"1.0\"/>\n"
      "</BehaviorTree>\n" +
          kShoot + "</root>",
      "test.xml", diag);
  REQUIRE(diag.str() == "");
  checkDefinitions(f.registry, f.schema, f.params, {doc}, {"test.xml"}, {}, diag);
  CHECK(diag.str() ==
        "test.xml:4:33: error: <SubTree ID=\"Shoot\"> remaps 'powr', which Shoot does not use "
        "(did you mean 'power'?)\n");
}
