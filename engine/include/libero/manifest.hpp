#pragma once
#include <libero/params.hpp>
#include <libero/types.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libero {

enum class PortDirection : std::uint8_t { Input, Output, InOut };
std::string_view toString(PortDirection d);

struct PortSpec {
  std::string name;
  PortDirection direction = PortDirection::Input;
  ValueType type = ValueType::Any;
  // Text used when the attribute is absent, exactly as if written in the file; may be "{key}".
  // No default means the port is required (a load error when missing).
  std::optional<std::string> defaultValue;
  std::string description;
  // For a string input: the only values a literal may take (checked when the program is built,
  // with a did-you-mean); empty: any. A port bound to an entry is checked by the skill.
  std::vector<std::string> choices;
  // For an output: a literal names the entry, as `{name}` does (BT.CPP's SetBlackboard
  // `output_key="k"`). Otherwise an output takes only `{key}`.
  bool literalNamesEntry = false;
};

// What kind of node an ID names. Action and Condition are leaves (skills); the others are
// built-in node kinds of the formalisms.
enum class NodeCategory : std::uint8_t { Action, Condition, Control, Decorator, SubTree };
std::string_view toString(NodeCategory c);

// Everything the builder, `libero plugins` and the Groot2 model need to know about a node kind.
struct NodeManifest {
  std::string id;
  NodeCategory category = NodeCategory::Action;
  std::string description;
  std::vector<PortSpec> ports;
  std::vector<ParamSpec> params;
  std::string plugin;  // the plugin that registered it; "builtin" for the engine's own nodes
  // Children allowed: leaves 0..0, decorators 1..1, controls 1..unbounded.
  int minChildren = 0;
  int maxChildren = 0;  // -1: unbounded
  const PortSpec* port(std::string_view name) const;
};

// Convenience builders for manifests, so a skill's declaration reads like a table.
PortSpec inputPort(std::string name, ValueType type, std::string description = {},
                   std::optional<std::string> defaultValue = std::nullopt);
PortSpec outputPort(std::string name, ValueType type, std::string description = {},
                    std::optional<std::string> defaultValue = std::nullopt);
// A string input that takes one of `choices` (PortSpec::choices).
PortSpec choicePort(std::string name, std::vector<std::string> choices,
                    std::string description = {},
                    std::optional<std::string> defaultValue = std::nullopt);
ParamSpec param(std::string name, double defaultValue, double min, double max, std::string unit,
                std::string description);

}  // namespace libero
