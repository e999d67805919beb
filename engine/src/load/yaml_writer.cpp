// Document -> the Libero YAML syntax (docs/formats.md), in the canonical spelling the reader
// reads back to the same Document: definitions as `- Tag: ID` plus keys, nested nodes as
// `Tag`, `Tag: ID` or `Tag: {attributes..., children: [...]}`, a tree's one child as `root:`.
#include <libero/loader.hpp>

#include <yaml-cpp/yaml.h>

#include <ostream>

namespace libero {

namespace {

constexpr std::size_t kFlowLimit = 72;  // longest leaf attribute map written on one line

// Attribute names that would read back as structure; such nodes put their attributes under
// the `attributes:` escape map.
bool needsEscape(const NodeDef& def) {
  for (const auto& a : def.attributes)
    if (a.name == "children" || a.name == "root" || a.name == "attributes") return true;
  return false;
}

bool fitsOnOneLine(const NodeDef& def) {
  if (!def.children.empty()) return false;
  std::size_t length = def.tag.size();
  for (const auto& a : def.attributes) {
    if (a.value.find('\n') != std::string::npos) return false;
    length += a.name.size() + a.value.size() + 4;
  }
  return length <= kFlowLimit;
}

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  void node(const NodeDef& def, bool topLevel) {
    const bool escape = needsEscape(def);
    const bool idFirst = !escape && !def.attributes.empty() && def.attributes.front().name == "ID";
    if (def.attributes.empty() && def.children.empty()) {
      out_ << def.tag;
      return;
    }
    out_ << YAML::BeginMap << YAML::Key << def.tag << YAML::Value;
    if (idFirst && (topLevel || (def.attributes.size() == 1 && def.children.empty()))) {
      // `- BehaviorTree: Striker` with the rest as sibling keys; `SubTree: Shoot` alone.
      out_ << def.attributes.front().value;
      body(def, 1, false);
    } else {
      const bool flow = fitsOnOneLine(def);
      if (flow) out_ << YAML::Flow;
      out_ << YAML::BeginMap;
      body(def, 0, escape);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndMap;
  }

 private:
  void body(const NodeDef& def, std::size_t firstAttribute, bool escape) {
    if (escape) out_ << YAML::Key << "attributes" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = firstAttribute; i < def.attributes.size(); ++i)
      out_ << YAML::Key << def.attributes[i].name << YAML::Value << def.attributes[i].value;
    if (escape) out_ << YAML::EndMap;
    if (def.children.empty()) return;
    if (def.tag == "BehaviorTree" && def.children.size() == 1) {
      out_ << YAML::Key << "root" << YAML::Value;
      node(def.children.front(), false);
      return;
    }
    out_ << YAML::Key << "children" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : def.children) node(c, false);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

}  // namespace

void writeYaml(const Document& doc, std::ostream& stream) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap;
  out << YAML::Key << "libero" << YAML::Value << 1;
  if (!doc.mainTree.empty()) out << YAML::Key << "main" << YAML::Value << doc.mainTree;
  if (!doc.includes.empty()) {
    out << YAML::Key << "include" << YAML::Value << YAML::BeginSeq;
    for (const auto& inc : doc.includes) out << inc.value;
    out << YAML::EndSeq;
  }
  if (!doc.rootAttributes.empty()) {
    out << YAML::Key << "attributes" << YAML::Value << YAML::BeginMap;
    for (const auto& a : doc.rootAttributes) out << YAML::Key << a.name << YAML::Value << a.value;
    out << YAML::EndMap;
  }
  if (!doc.definitions.empty()) {
    out << YAML::Key << "definitions" << YAML::Value << YAML::BeginSeq;
    YamlWriter writer(out);
    for (const auto& def : doc.definitions) writer.node(def, true);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  stream << out.c_str() << "\n";
}

}  // namespace libero
