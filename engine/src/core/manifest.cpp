#include <libero/manifest.hpp>

namespace libero {

std::string_view toString(PortDirection d) {
  switch (d) {
    case PortDirection::Input: return "input";
    case PortDirection::Output: return "output";
    case PortDirection::InOut: return "inout";
  }
  return "?";
}

std::string_view toString(NodeCategory c) {
  switch (c) {
    case NodeCategory::Action: return "Action";
    case NodeCategory::Condition: return "Condition";
    case NodeCategory::Control: return "Control";
    case NodeCategory::Decorator: return "Decorator";
    case NodeCategory::SubTree: return "SubTree";
  }
  return "?";
}

const PortSpec* NodeManifest::port(std::string_view name) const {
  for (const auto& p : ports)
    if (p.name == name) return &p;
  return nullptr;
}

namespace {
PortSpec port(std::string name, PortDirection direction, ValueType type, std::string description,
              std::optional<std::string> defaultValue) {
  PortSpec p;
  p.name = std::move(name);
  p.direction = direction;
  p.type = type;
  p.defaultValue = std::move(defaultValue);
  p.description = std::move(description);
  return p;
}
}  // namespace

PortSpec inputPort(std::string name, ValueType type, std::string description,
                   std::optional<std::string> defaultValue) {
  return port(std::move(name), PortDirection::Input, type, std::move(description),
              std::move(defaultValue));
}

PortSpec choicePort(std::string name, std::vector<std::string> choices, std::string description,
                    std::optional<std::string> defaultValue) {
  PortSpec p = inputPort(std::move(name), ValueType::String, std::move(description),
                         std::move(defaultValue));
  p.choices = std::move(choices);
  return p;
}

PortSpec outputPort(std::string name, ValueType type, std::string description,
                    std::optional<std::string> defaultValue) {
  return port(std::move(name), PortDirection::Output, type, std::move(description),
              std::move(defaultValue));
}

ParamSpec param(std::string name, double defaultValue, double min, double max, std::string unit,
                std::string description) {
  return {std::move(name), ValueType::Double,     Value(defaultValue), min, max,
          std::move(unit), std::move(description)};
}

}  // namespace libero
