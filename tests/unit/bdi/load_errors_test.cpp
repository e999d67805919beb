// Every load error of <Arbitrator>/<Option>: the message and its file:line:col.
#include <catch2/catch.hpp>

#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;
using Catch::Matchers::Contains;

namespace {

// The diagnostics of loading these definitions; line 2 of test.xml is their first line.
std::string errors(const std::string& definitions) {
  Fixture f;
  const bool loaded = f.load(doc("\n" + definitions + "\n"));
  CHECK_FALSE(loaded);
  return f.diag.str();
}

}  // namespace

TEST_CASE("load error: an option without an invocation condition", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="A"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(
      e,
      Contains(
          "test.xml:3:1: error: option 'A' needs an invocation condition (write invoke=\"...\""));
  CHECK_THAT(e, Contains("only an option whose body is an arbitrator may omit it"));
}

TEST_CASE("load error: weights under random must be numbers > 0", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="random">
<Option name="A" invoke="true" weight="0"><Act/></Option>
<Option name="B" invoke="true" weight="-2"><Act/></Option>
<Option name="C" invoke="true" weight="often"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:3:32: error: weight must be a number > 0, found '0'"));
  CHECK_THAT(e, Contains("test.xml:4:32: error: weight must be a number > 0, found '-2'"));
  CHECK_THAT(e, Contains("test.xml:5:32: error: weight must be a number > 0, found 'often'"));
}

TEST_CASE("load error: an arbitrator without options", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:2:1: error: <Arbitrator ID=\"M\"> has no options"));
}

TEST_CASE("load error: an unknown policy, with a suggestion", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priorty">
<Option invoke="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e,
             Contains("test.xml:2:20: error: unknown policy 'priorty' (did you mean 'priority'?)"));
}

TEST_CASE("load error: a missing policy", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M">
<Option invoke="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(
      e,
      Contains(
          "test.xml:2:1: error: <Arbitrator ID=\"M\"> needs a policy attribute (one of priority, "
          "finish_plan, random, sequence, utility)"));
}

TEST_CASE("load error: an option without a body, and one with two", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="Empty" invoke="true"></Option>
<Option name="Two" invoke="true"><Act name="X"/> <Act name="Y"/></Option>
</Arbitrator>)");
  CHECK_THAT(
      e, Contains("test.xml:3:1: error: option 'Empty' has no body (add one behaviour element"));
  CHECK_THAT(
      e,
      Contains(
          "test.xml:4:50: error: option 'Two' has 2 bodies; an option runs exactly one behaviour "
          "(the first is at test.xml:4:34;"));
}

TEST_CASE("load error: margin outside the utility policy, and a bad margin", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority" margin="0.1">
<Option invoke="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:2:38: error: margin is only used by policy=\"utility\" (this "
                         "arbitrator's policy is 'priority')"));
  e = errors(R"(<Arbitrator ID="N" policy="utility" margin="-1">
<Option invoke="true" utility="1"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:2:37: error: margin must be a number >= 0, found '-1'"));
}

TEST_CASE("load error: an option without utility under the utility policy", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="utility">
<Option name="A" invoke="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e,
             Contains("test.xml:3:1: error: option 'A' needs a utility under policy=\"utility\""));
}

TEST_CASE("load error: unknown attributes, with suggestions", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority" polcy="x">
<Option name="A" invoek="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:2:38: error: unknown attribute 'polcy' on <Arbitrator ID=\"M\"> "
                         "(did you mean 'policy'?)"));
  CHECK_THAT(
      e,
      Contains(
          "test.xml:3:18: error: unknown attribute 'invoek' on <Option> (did you mean 'invoke'?)"));
}

TEST_CASE("load error: an attribute of another policy", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="A" invoke="true" weight="2" skippable="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:3:32: error: weight is only used by policy=\"random\" (this "
                         "arbitrator's policy is 'priority')"));
  CHECK_THAT(e, Contains("test.xml:3:43: error: skippable is only used by policy=\"sequence\""));
}

TEST_CASE("load error: interruptible and skippable take true or false", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="sequence">
<Option name="A" invoke="true" interruptible="yes"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:3:32: error: interruptible must be true or false, found 'yes'"));
}

TEST_CASE("load error: a child that is not an option", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Optoin invoke="true"><Act/></Optoin>
<Option invoke="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(
      e,
      Contains(
          "test.xml:3:1: error: <Arbitrator ID=\"M\"> holds <Option> elements only, found <Optoin> "
          "(did you mean 'Option'?)"));
}

TEST_CASE("load error: invoke written twice, duplicate option names", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="A" invoke="true"><Invoke><Check/></Invoke><Act/></Option>
<Option name="A" invoke="true"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:3:32: error: option 'A' has both invoke=\"...\" and <Invoke> "
                         "(keep one of them)"));
  CHECK_THAT(e, Contains("test.xml:4:1: error: duplicate option name 'A' (first at test.xml:3:1;"));
}

TEST_CASE("load error: a condition element must hold exactly one behaviour", "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="A"><Invoke><Check/><Check/></Invoke><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:3:18: error: <Invoke> must hold exactly one behaviour, found 2 "
                         "(its SUCCESS means true)"));
}

TEST_CASE("load error: errors inside bodies and inline arbitrators are reported too",
          "[bdi][load]") {
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="A" invoke="true"><Arbitrator policy="sequense"><Option invoke="true"><Actt/></Option></Arbitrator></Option>
</Arbitrator>)");
  CHECK_THAT(
      e, Contains("test.xml:3:44: error: unknown policy 'sequense' (did you mean 'sequence'?)"));
  CHECK_THAT(e, Contains("test.xml:3:84: error: unknown node 'Actt' (did you mean 'Act'?)"));
}

TEST_CASE("load error: a script condition where scripts are not available names its place",
          "[bdi][load]") {
  if (scriptsAvailable()) return;  // the Lua build compiles it; nothing to report then
  auto e = errors(R"(<Arbitrator ID="M" policy="priority">
<Option name="A" invoke="ball_seen and not has_ball"><Act/></Option>
</Arbitrator>)");
  CHECK_THAT(e, Contains("test.xml:3:18: error: scripts are not available in this build"));
}
