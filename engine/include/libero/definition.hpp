#pragma once
#include <libero/error.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace libero {

// The one definition model every reader produces and every writer consumes. Readers know
// syntax only: a definition says which elements and attributes a file holds, with their
// locations; what they mean is the builder's business. XML and YAML map onto it one to one, so
// `libero convert` preserves meaning.

struct AttributeDef {
  std::string name;
  std::string value;  // as written: "0.5", "{ball}", "ball_distance < 0.5"
  SourceLocation where;
};

// One element: a node (`<Sequence>`, `<ApproachBall target="{b}"/>`) or a structural element of
// a formalism (`<State>`, `<Option>`, `<Transition>`...).
struct NodeDef {
  std::string tag;  // element name: node ID in compact form, or "Action"/"SubTree"/"State"/...
  SourceLocation where;
  std::vector<AttributeDef> attributes;
  std::vector<NodeDef> children;

  // Inline: called with a literal ("name", "ID") for every element of a build, the comparison
  // becomes a length check and a load (a call to memcmp each was 5% of a big tree's build).
  // Forced: GCC stopped inlining it into the builder's compileNode when that grew.
  [[gnu::always_inline]] const AttributeDef* attribute(std::string_view name) const {
    for (const auto& a : attributes)
      if (a.name == name) return &a;
    return nullptr;
  }
  std::string attributeOr(std::string_view name, std::string fallback = {}) const;
};

// One file: its top-level definitions (`<BehaviorTree ID>`, `<StateMachine ID>`,
// `<Arbitrator ID>`, a `<TreeNodesModel>`), includes and main tree.
struct Document {
  std::string path;
  std::string format;    // "xml" or "yaml"
  std::string mainTree;  // main_tree_to_execute, may be empty
  SourceLocation mainTreeWhere;
  std::vector<AttributeDef>
      rootAttributes;  // other attributes of <root> (not BTCPP_format), kept for round trips
  std::vector<AttributeDef> includes;  // value = the path as written, where = the include element
  std::vector<NodeDef> definitions;
  // Attribute values that are blackboard references (`{key}`), counted by the reader: about the
  // number of slots a build of the document may add, which the builder reserves up front.
  std::size_t references = 0;
};

}  // namespace libero
