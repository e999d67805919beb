// Reader errors: every malformed input gives a diagnostic with file:line:col, never a throw.
#include <catch2/catch.hpp>

#include "unit/load/load_helpers.hpp"

using namespace libero;

namespace {
// The only diagnostic of reading `text` as YAML: "file:line:col: error: message (hint)".
std::string yamlError(const std::string& text) {
  Diagnostics diag;
  readYaml(text, "f.yaml", diag);
  REQUIRE(diag.size() == 1);
  return diag.items()[0].str();
}
std::string xmlError(const std::string& text) {
  Diagnostics diag;
  readXml(text, "f.xml", diag);
  REQUIRE(diag.size() == 1);
  return diag.items()[0].str();
}
}  // namespace

TEST_CASE("malformed XML is reported with pugixml's message at its position",
          "[load][errors][xml]") {
  CHECK(xmlError("<root>\n  <BehaviorTree ID=\"M\">\n    <Act x=1/>\n  </BehaviorTree>\n</root>") ==
        "f.xml:3:12: error: malformed XML: Error parsing element attribute");
}

TEST_CASE("an end tag that closes the wrong element is named", "[load][errors][xml]") {
  CHECK(xmlError("<root>\n<BehaviorTree ID=\"M\">\n<Act/>\n</BehaviorTree>\n") ==
        "f.xml:4:16: error: malformed XML: the file ends before every element is closed");
  CHECK(xmlError("<root>\n  <BehaviorTree ID=\"M\">\n    <Act>\n  </BehaviorTree>\n</root>") ==
        "f.xml:4:5: error: malformed XML: the end tag </BehaviorTree> does not close the element "
        "open here (an element opened before it is not closed, or this end tag is misspelt)");
}

TEST_CASE("the XML document element must be <root>", "[load][errors][xml]") {
  CHECK(xmlError("<?xml version=\"1.0\"?>\n<tree/>") ==
        "f.xml:2:1: error: the document element must be <root>, found <tree>");
}

TEST_CASE("an XML BTCPP_format other than 4 is refused", "[load][errors][xml]") {
  CHECK(xmlError("<root BTCPP_format=\"3\"/>") ==
        "f.xml:1:7: error: BTCPP_format \"3\" is not supported (Libero reads the BehaviorTree.CPP "
        "version 4 "
        "format)");
}

TEST_CASE("an XML include needs a path", "[load][errors][xml]") {
  CHECK(xmlError("<root>\n <include file=\"a.xml\"/></root>") ==
        "f.xml:2:2: error: <include> needs a path attribute");
}

TEST_CASE("malformed YAML is reported with yaml-cpp's message at its position",
          "[load][errors][yaml]") {
  CHECK(yamlError("definitions:\n  - A: [1, 2\n  - B\n") ==
        "f.yaml:4:1: error: malformed YAML: end of sequence flow not found");
  CHECK(yamlError("definitions:\n  - A: {x: @y}\n") ==
        "f.yaml:2:12: error: malformed YAML: unknown token");
}

TEST_CASE("an empty YAML file or a top level that is not a map is an error",
          "[load][errors][yaml]") {
  CHECK(yamlError("# nothing\n") ==
        "f.yaml:1:1: error: the file is empty (expected a map with the keys libero, main, include, "
        "attributes, "
        "definitions)");
  CHECK(yamlError("- A\n- B\n") ==
        "f.yaml:1:1: error: the top level must be a map, found a list (expected the keys libero, "
        "main, include, "
        "attributes, definitions)");
}

TEST_CASE("an unknown top-level YAML key is reported with a suggestion", "[load][errors][yaml]") {
  CHECK(yamlError("libero: 1\ndefinitons:\n  - A\n") ==
        "f.yaml:2:1: error: unknown top-level key 'definitons' (did you mean 'definitions'?)");
  CHECK(yamlError("libero: 2\n") ==
        "f.yaml:1:9: error: unsupported format version (write libero: 1)");
}

TEST_CASE("a role, team or scenario file read as definitions says which command reads it",
          "[load][errors][yaml]") {
  CHECK(yamlError("role: Striker\nbehavior: striker.xml\nparams: {a: 1}\n") ==
        "f.yaml:1:1: error: this is a role file (it has 'role:'), not a definition file (check "
        "it with libero params f.yaml)");
  CHECK(yamlError("# the team\nteam: Libero\nroles: {}\n") ==
        "f.yaml:2:1: error: this is a team file (it has 'team:'), not a definition file (check it "
        "with libero match --home f.yaml)");
  CHECK(yamlError("scenario: kick\nrun: {behavior: s.xml}\n") ==
        "f.yaml:1:1: error: this is a scenario (it has 'scenario:'), not a definition file (check "
        "it with libero test f.yaml)");
}

TEST_CASE("a YAML node must be a name or a map", "[load][errors][yaml]") {
  CHECK(yamlError("definitions:\n  - [A, B]\n") ==
        "f.yaml:2:5: error: a node must be a name or a map whose first key is its tag, found a "
        "list (write - Tag "
        "or - Tag: {attribute: value, children: [...]})");
  CHECK(yamlError("definitions:\n  - A:\n      children:\n        - {}\n") ==
        "f.yaml:4:11: error: a node must be a name or a map whose first key is its tag, found an "
        "empty map (write "
        "- Tag or - Tag: {attribute: value, children: [...]})");
  CHECK(yamlError("definitions:\n  - A: [B, C]\n") ==
        "f.yaml:2:8: error: the value of 'A' must be its ID, or a map of attributes and children, "
        "found a list "
        "(put child nodes under children:)");
}

TEST_CASE("YAML children must be a list, root a single node, and only one of them",
          "[load][errors][yaml]") {
  CHECK(yamlError("definitions:\n  - A:\n      children: B\n") ==
        "f.yaml:3:17: error: children of 'A' must be a list of nodes, found a scalar (write "
        "children: [A, B] or "
        "one '- Node' per line)");
  CHECK(yamlError("definitions:\n  - BehaviorTree: T\n    root: [A, B]\n") ==
        "f.yaml:3:11: error: root: is a single node, found a list (use children: for a list of "
        "nodes)");
  CHECK(
      yamlError("definitions:\n  - BehaviorTree: T\n    root: A\n    children: [B]\n") ==
      "f.yaml:4:5: error: 'BehaviorTree' has children twice (use either root: or children:, once)");
}

TEST_CASE("YAML keys both under a tag and beside it, and a misspelt children:, say what to write",
          "[load][errors][yaml]") {
  CHECK(yamlError("definitions:\n  - Sequence:\n      name: s\n    children: [A]\n") ==
        "f.yaml:3:7: error: 'Sequence' has keys both under it and beside it (write its attributes "
        "and children: either all indented under 'Sequence:' or all at the level of 'Sequence')");
  CHECK(yamlError("definitions:\n  - Sequence:\n    childs: [A, {B: {x: 1}}]\n") ==
        "f.yaml:3:5: error: 'childs' of 'Sequence' holds a list of nodes, and an attribute is a "
        "single value (child nodes go under children:)");
  CHECK(yamlError("definitions:\n  - Sequence:\n    childen: [A]\n") ==
        "f.yaml:3:5: error: 'childen' of 'Sequence' holds a list of nodes, and an attribute is a "
        "single value (did you mean 'children'?)");
}

TEST_CASE("a YAML attribute value must be a scalar", "[load][errors][yaml]") {
  CHECK(yamlError("definitions:\n  - A: {speed: [1, 2]}\n") ==
        "f.yaml:2:16: error: the value of attribute 'speed' must be a scalar, found a list (quote "
        "text that "
        "contains YAML syntax: \"...\")");
  CHECK(yamlError("definitions:\n  - A: {speed: {a: 1}}\n") ==
        "f.yaml:2:16: error: the value of attribute 'speed' must be a scalar, found a map (quote "
        "text that "
        "contains YAML syntax: \"...\")");
}

TEST_CASE("a YAML attribute given twice is an error", "[load][errors][yaml]") {
  CHECK(yamlError("definitions:\n  - A: {x: 1, x: 2}\n") ==
        "f.yaml:2:15: error: duplicate attribute 'x' (first given at f.yaml:2:9)");
}

TEST_CASE("a YAML definition file holds one document", "[load][errors][yaml]") {
  CHECK(yamlError("definitions: [A]\n---\ndefinitions: [B]\n") ==
        "f.yaml:2:1: error: a definition file holds one YAML document; another starts here");
  CHECK(yamlError("---\ndefinitions: [A]\n...\n# done\ndefinitions: [B]\n") ==
        "f.yaml:5:1: error: a definition file holds one YAML document; another starts here");
}

// Inputs a fuzzer found: yaml-cpp 0.7 reads documents without end from a lone ",", and aliases
// of an anchor inside itself expand without end.
TEST_CASE("a YAML file that never ends or expands without end is an error",
          "[load][errors][yaml]") {
  Diagnostics diag;
  readYaml(",", "f.yaml", diag);
  CHECK_FALSE(diag.empty());
  CHECK(yamlError("libero: 1\ndefinitions: [&a {Sequence: {children: [*a, *a]}}]\n")
            .find("error: the file expands to more elements than it has characters") !=
        std::string::npos);
}

TEST_CASE("nesting deeper than 256 levels is an error in both syntaxes", "[load][errors]") {
  std::string xml = "<root>\n<BehaviorTree ID=\"Deep\">\n";
  for (int i = 0; i < 300; ++i) xml += "<Sequence>\n";
  for (int i = 0; i < 300; ++i) xml += "</Sequence>\n";
  xml += "</BehaviorTree></root>";
  // BehaviorTree is level 1, so the 256th Sequence (line 258) is the first too deep.
  CHECK(xmlError(xml) == "f.xml:258:1: error: nesting deeper than 256 levels");

  // One flow map per level (`{Sequence: , root: ...}`): yaml-cpp itself gives up ("bad file")
  // at about 400 nested collections.
  std::string yaml = "definitions:\n  - BehaviorTree: Deep\n    root:\n";
  for (int i = 0; i < 300; ++i) yaml += "      {Sequence: , root:\n";
  yaml += "      A" + std::string(300, '}') + "\n";
  CHECK(yamlError(yaml) == "f.yaml:259:7: error: nesting deeper than 256 levels");
}

// Inputs a fuzzer found: a device read without end, a name too long for the file system thrown
// as an exception.
TEST_CASE("a file that cannot be read is an error, never an exception or a hang",
          "[load][errors]") {
  Diagnostics diag;
  CHECK(readDocuments({"/dev/zero"}, diag).size() == 1);
  CHECK(diag.str().find("unknown file type") != std::string::npos);
  Diagnostics tooLong;
  CHECK_NOTHROW(readDocuments({std::string(300, 'A') + ".xml"}, tooLong));
  CHECK(tooLong.str().find("file does not exist") != std::string::npos);
  // A device under a file name of the right type: refused before anything is read.
  libero::test::TempDir dir;
  const std::string zero = dir.path("z.xml");
  std::filesystem::create_symlink("/dev/zero", zero);
  Diagnostics device;
  readDocumentFile(zero, device);
  CHECK(device.str().find("not a regular file") != std::string::npos);
}
