// Groot2 TreeNodesModel export of a registry (reference/bt-semantics.md §8.3): one entry per
// node kind, sorted by ID, ports with type, default and description, 4-space indentation.
#include <libero/plugin_loader.hpp>

#include <pugixml.hpp>

#include <sstream>

namespace libero {

std::string_view grootTypeName(ValueType type) {
  switch (type) {
    case ValueType::Any: return "BT::AnyTypeAllowed";
    case ValueType::Bool: return "bool";
    case ValueType::Int: return "int";
    case ValueType::Double: return "double";
    case ValueType::String: return "std::string";
    case ValueType::Vec2: return "libero::Vec2";
    case ValueType::Pose2: return "libero::Pose2";
  }
  return "BT::AnyTypeAllowed";
}

namespace {

const char* portElement(PortDirection d) {
  switch (d) {
    case PortDirection::Input: return "input_port";
    case PortDirection::Output: return "output_port";
    case PortDirection::InOut: return "inout_port";
  }
  return "input_port";
}

void writeEntry(pugi::xml_node model, const NodeManifest& m) {
  pugi::xml_node node = model.append_child(std::string(toString(m.category)).c_str());
  node.append_attribute("ID") = m.id.c_str();
  for (const auto& p : m.ports) {
    pugi::xml_node port = node.append_child(portElement(p.direction));
    port.append_attribute("name") = p.name.c_str();
    port.append_attribute("type") = std::string(grootTypeName(p.type)).c_str();
    if (p.defaultValue) port.append_attribute("default") = p.defaultValue->c_str();
    if (!p.description.empty()) port.text() = p.description.c_str();
  }
  // Groot2 shows metadata in the node's panel: the description and the plugin it comes from.
  if (!m.description.empty() || !m.plugin.empty()) {
    pugi::xml_node fields = node.append_child("MetadataFields");
    if (!m.description.empty())
      fields.append_child("Metadata").append_attribute("description") = m.description.c_str();
    if (!m.plugin.empty())
      fields.append_child("Metadata").append_attribute("plugin") = m.plugin.c_str();
  }
}

}  // namespace

std::string writeGrootModel(const Registry& registry, bool includeBuiltins) {
  pugi::xml_document doc;
  pugi::xml_node root = doc.append_child("root");
  root.append_attribute("BTCPP_format") = "4";
  pugi::xml_node model = root.append_child("TreeNodesModel");
  for (const auto& [id, kind] : registry.kinds()) {  // std::map: sorted by ID
    if (!includeBuiltins && kind.manifest.plugin == "builtin") continue;
    writeEntry(model, kind.manifest);
  }
  std::ostringstream out;
  doc.save(out, "    ", pugi::format_indent | pugi::format_no_declaration);
  return out.str();
}

}  // namespace libero
