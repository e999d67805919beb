// XML <-> YAML round trips: the writers produce text the readers turn back into the same
// Document (modulo locations), in both directions, for every kind of element tree.
#include <catch2/catch.hpp>

#include "unit/load/load_helpers.hpp"

using namespace libero;
using libero::test::dump;
using libero::test::toXml;
using libero::test::toYaml;

namespace {

// Written in the writer's own layout, so that writeXml(readXml(x)) == x is checkable.
const char* kStriker = R"(<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Striker">
    <include path="common.xml"/>
    <include path="../shared/kicks.yaml"/>
    <BehaviorTree ID="Striker">
        <Sequence name="attack" _skipIf="!ball_visible" _while="ball_distance &lt; 3 &amp;&amp; mode == 'play'">
            <ApproachBall speed="0.50" target="{ball}" _onHalted="stopped := true"/>
            <SubTree ID="Shoot" target="{goal}" power="{=}" _autoremap="true"/>
            <Action ID="Kick" strength="0.80" _post="kicks := kicks + 1&#10;last := 'kick'"/>
            <AlwaysSuccess/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Shoot" description="aim, then kick">
        <Fallback>
            <Condition ID="InRange" max="2.5"/>
            <Move target="1;2" pose="1;2;0.5" fast="true" label=""/>
        </Fallback>
    </BehaviorTree>
    <TreeNodesModel>
        <SubTree ID="Shoot">
            <input_port name="target" default="{goal}"/>
            <output_port name="power" description="kick power"/>
        </SubTree>
    </TreeNodesModel>
</root>
)";

const char* kStateMachine =
    R"(<root BTCPP_format="4" main_tree_to_execute="PlaySoccer" project="striker">
  <StateMachine ID="PlaySoccer" initial="search">
    <State name="search">
      <Action><SubTree ID="FindBall"/></Action>
      <Transition to="approach" if="ball_visible"/>
    </State>
    <State name="approach" target="true"/>
    <CommonTransition to="search" if="not ball_visible"/>
  </StateMachine>
  <Arbitrator ID="Root" mode="priority">
    <Option behaviour="Striker" invocation="x &gt; 1" commitment="true"/>
  </Arbitrator>
</root>)";

// Values and names that YAML would read as something else unless written carefully.
const char* kAwkward = R"(<root BTCPP_format="4">
  <BehaviorTree ID="Odd" children="3" root="r" attributes="a">
    <Sequence>
      <Leaf a="null" b="~" c="" d="true" e="0.50" f="  spaced  " g="a, b}" h="x: y" i="#hash"/>
      <Leaf j="'single'" k="&quot;double&quot;" l="- dash" m="[list]" n="{a, b}" o="&amp;anchor"/>
      <Leaf p="*alias" q="!tag" r="%pct" s="@root" t="|pipe" u="&gt;gt" v="é ünïcode" w="line1&#10;line2"/>
      <SubTree target="{g}" ID="NotFirst"/>
      <Leaf children="x"/>
      <Leaf ID="Only"/>
      <null/>
    </Sequence>
    <Extra/>
  </BehaviorTree>
  <BehaviorTree ID="Empty"/>
  <BehaviorTree name="no id first" ID="Late"><A/></BehaviorTree>
</root>)";

void xmlRoundTrip(const std::string& xml) {
  Diagnostics diag;
  Document d1 = readXml(xml, "a.xml", diag);
  REQUIRE(diag.str() == "");
  std::string yaml = toYaml(d1);
  INFO(yaml);
  Document d2 = readYaml(yaml, "a.yaml", diag);
  REQUIRE(diag.str() == "");
  CHECK(dump(d2) == dump(d1));
  CHECK(d2.references == d1.references);  // both readers count {key} values alike
  Document d3 = readXml(toXml(d2), "b.xml", diag);
  REQUIRE(diag.str() == "");
  CHECK(dump(d3) == dump(d1));
}

}  // namespace

TEST_CASE("XML to YAML to XML keeps a tree file with subtrees, remaps, hooks and a model",
          "[load][roundtrip]") {
  xmlRoundTrip(kStriker);
}

TEST_CASE("The readers count the blackboard references a build may declare", "[load][roundtrip]") {
  Diagnostics diag;
  // {ball}, {goal}, {=} and the model's default {goal}; not the literals or the scripts.
  CHECK(readXml(kStriker, "a.xml", diag).references == 4);
  CHECK(readYaml(toYaml(readXml(kStriker, "a.xml", diag)), "a.yaml", diag).references == 4);
  CHECK(diag.str() == "");
}

TEST_CASE("XML to YAML to XML keeps generic element trees (state machines, arbitrators)",
          "[load][roundtrip]") {
  xmlRoundTrip(kStateMachine);
}

TEST_CASE("XML to YAML to XML keeps values and names that look like YAML syntax",
          "[load][roundtrip]") {
  xmlRoundTrip(kAwkward);
}

TEST_CASE("writeXml lays a file out as Groot2 does: declaration, 4-space indent, self-closing tags",
          "[load][writer]") {
  Diagnostics diag;
  Document d = readXml(kStriker, "a.xml", diag);
  REQUIRE(diag.empty());
  CHECK(toXml(d) == kStriker);
}

TEST_CASE("writeYaml writes the canonical YAML spelling", "[load][writer]") {
  Diagnostics diag;
  Document d = readXml(kStriker, "a.xml", diag);
  REQUIRE(diag.empty());
  const std::string yaml = toYaml(d);
  CHECK(yaml.rfind("libero: 1\nmain: Striker\ninclude:\n  - common.xml\n  - ../shared/kicks.yaml\n",
                   0) == 0);
  CHECK(yaml.find("  - BehaviorTree: Striker\n    root:\n      Sequence:\n") != std::string::npos);
  CHECK(yaml.find("          - SubTree: {ID: Shoot, target: \"{goal}\", power: \"{=}\", "
                  "_autoremap: true}\n") != std::string::npos);
  CHECK(yaml.find("          - AlwaysSuccess\n") != std::string::npos);
  CHECK(yaml.find("ApproachBall: {speed: 0.50,") != std::string::npos);  // the text as written
}

TEST_CASE("YAML to XML to YAML keeps the meaning and the canonical text is stable",
          "[load][roundtrip]") {
  const std::string yaml = R"(libero: 1                 # format version
main: Striker
include: [common.yaml]
attributes: {project: striker}
definitions:
  - BehaviorTree: Striker
    root:
      Sequence:
        name: attack
        children:
          - ApproachBall: {speed: 0.5}
          - SubTree: {ID: Shoot, target: {goal}}
          - AlwaysSuccess
  - StateMachine: PlaySoccer
    initial: a
    children:
      - State:
          name: a
          children:
            - Transition: {to: b, if: "ball_distance < 0.5"}
      - State: {name: b, _post: "x := 1\ny := 2"}
      - Sequence:
        children: [A, B]
)";
  Diagnostics diag;
  Document d1 = readYaml(yaml, "a.yaml", diag);
  REQUIRE(diag.str() == "");
  Document d2 = readXml(toXml(d1), "a.xml", diag);
  REQUIRE(diag.str() == "");
  CHECK(dump(d2) == dump(d1));
  const std::string canonical = toYaml(d2);
  Document d3 = readYaml(canonical, "b.yaml", diag);
  REQUIRE(diag.str() == "");
  CHECK(dump(d3) == dump(d1));
  CHECK(toYaml(d3) == canonical);
}

TEST_CASE("YAML node forms: a name, Tag: ID, Tag: {map}, and the tag as first of several keys",
          "[load][yaml]") {
  Diagnostics diag;
  Document d = readYaml(R"(definitions:
  - BehaviorTree: T
    description: several keys
    root:
      Sequence:
        children:
          - A
          - SubTree: Shoot
          - B: {x: 1, children: [C]}
          - D:
          - E: ~
          - F:
            name: f
            root: G
)",
                        "a.yaml", diag);
  REQUIRE(diag.str() == "");
  CHECK(dump(d) == R"(main=[]
<BehaviorTree> [ID]=[T] [description]=[several keys]
  <Sequence>
    <A>
    <SubTree> [ID]=[Shoot]
    <B> [x]=[1]
      <C>
    <D>
    <E>
    <F> [name]=[f]
      <G>
)");
}

TEST_CASE("YAML unquoted {key} is read as the text \"{key}\"", "[load][yaml]") {
  Diagnostics diag;
  Document d =
      readYaml("definitions:\n  - A: {x: {goal}, y: \"{goal}\", z: {=}}\n", "a.yaml", diag);
  REQUIRE(diag.str() == "");
  REQUIRE(d.definitions.size() == 1);
  CHECK(d.definitions[0].attributeOr("x") == "{goal}");
  CHECK(d.definitions[0].attributeOr("y") == "{goal}");
  CHECK(d.definitions[0].attributeOr("z") == "{=}");
}

TEST_CASE("YAML attribute values are kept as text exactly as written", "[load][yaml]") {
  Diagnostics diag;
  Document d = readYaml("definitions:\n  - A: {a: 0.50, b: 1e3, c: true, d: , e: '007', f: 1;2}\n",
                        "a.yaml", diag);
  REQUIRE(diag.str() == "");
  const NodeDef& n = d.definitions.at(0);
  CHECK(n.attributeOr("a") == "0.50");
  CHECK(n.attributeOr("b") == "1e3");
  CHECK(n.attributeOr("c") == "true");
  CHECK(n.attributeOr("d", "absent") == "");
  CHECK(n.attributeOr("e") == "007");
  CHECK(n.attributeOr("f") == "1;2");
}
