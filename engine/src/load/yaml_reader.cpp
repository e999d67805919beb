// The Libero YAML syntax -> Document. Syntax only; the rules are in docs/formats.md.
//
// A node is `Tag` (nothing else), or a map whose first key is the tag: its value is null, the
// ID (a scalar), or a map of attributes plus `children:`/`root:`; further keys after the tag
// are more attributes. Every element of the XML form maps this way, without special cases.
#include <libero/loader.hpp>

#include <yaml-cpp/yaml.h>

#include "load/text_position.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <tuple>

namespace libero {

namespace {

constexpr int kMaxDepth = 256;

const char* typeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

class YamlReader {
 public:
  YamlReader(const std::string& text, const std::string& path, Diagnostics& diag)
      : text_(text), path_(path), pos_(text, path), diag_(diag) {}

  Document read() {
    Document doc;
    doc.path = path_;
    doc.format = "yaml";
    // One document is parsed: yaml-cpp 0.7's LoadAll never ends on some inputs (a lone ","
    // gives null documents without end, its issue 1040), so a second one is found by its marker.
    YAML::Node root;
    try {
      root = YAML::Load(text_);
    } catch (const YAML::Exception& e) {
      diag_.error(at(e.mark), "malformed YAML: " + e.msg);
      return doc;
    }
    if (!root || root.IsNull()) {
      diag_.error({path_, 1, 1}, "the file is empty",
                  "expected a map with the keys libero, main, include, attributes, definitions");
      return doc;
    }
    if (const std::ptrdiff_t second = secondDocument(); second >= 0)
      diag_.error(pos_.at(second),
                  "a definition file holds one YAML document; another starts here");
    topLevel(root, doc);
    doc.references = references_;
    return doc;
  }

 private:
  void topLevel(const YAML::Node& root, Document& doc) {
    if (!root.IsMap()) {
      diag_.error(at(root.Mark()),
                  std::string("the top level must be a map, found ") + typeName(root),
                  "expected the keys libero, main, include, attributes, definitions");
      return;
    }
    static const std::vector<std::string> keys = {"libero", "main", "include", "attributes",
                                                  "definitions"};
    // The other YAML files of a team, given where definitions were expected: one error that
    // says which command reads them, not one per key.
    for (const auto& [first, what, command] :
         {std::tuple{"role", "a role file", "libero params"},
          std::tuple{"team", "a team file", "libero match --home"},
          std::tuple{"scenario", "a scenario", "libero test"}}) {
      if (root[first] && !root["definitions"]) {
        diag_.error(
            at(root.Mark()),
            std::string("this is ") + what + " (it has '" + first + ":'), not a definition file",
            std::string("check it with ") + command + " " + pos_.file().str());
        return;
      }
    }
    std::set<std::string> seen;
    for (auto it = root.begin(); it != root.end(); ++it) {
      const YAML::Node k = it->first;
      const YAML::Node v = it->second;
      if (!k.IsScalar()) {
        diag_.error(at(k.Mark()),
                    std::string("a top-level key must be a name, found ") + typeName(k));
        continue;
      }
      const std::string& name = k.Scalar();
      if (!seen.insert(name).second) {
        diag_.error(at(k.Mark()), "duplicate top-level key '" + name + "'");
        continue;
      }
      if (name == "libero") {
        if (!v.IsScalar() || v.Scalar() != "1")
          diag_.error(at(v.Mark()), "unsupported format version", "write libero: 1");
      } else if (name == "main") {
        if (auto s = scalar(v, "main")) {
          doc.mainTree = *s;
          doc.mainTreeWhere = at(k.Mark());
        }
      } else if (name == "include") {
        includes(v, doc);
      } else if (name == "attributes") {
        if (!v.IsMap()) {
          diag_.error(
              at(v.Mark()),
              std::string("attributes must be a map of names to values, found ") + typeName(v));
          continue;
        }
        NodeDef holder;
        for (auto a = v.begin(); a != v.end(); ++a) attribute(a->first, a->second, holder);
        doc.rootAttributes = std::move(holder.attributes);
      } else if (name == "definitions") {
        if (!v.IsSequence()) {
          diag_.error(at(v.Mark()), std::string("definitions must be a list, found ") + typeName(v),
                      "write each definition as a list item: - BehaviorTree: Main");
          continue;
        }
        for (const auto& d : v) {
          NodeDef def;
          if (node(d, 1, def)) doc.definitions.push_back(std::move(def));
        }
      } else {
        diag_.error(at(k.Mark()), "unknown top-level key '" + name + "'", [&] {
          std::string hint = didYouMean(name, keys);
          return hint.empty() ? "expected libero, main, include, attributes or definitions" : hint;
        }());
      }
    }
  }

  void includes(const YAML::Node& v, Document& doc) {
    if (v.IsScalar()) {
      doc.includes.push_back({"path", v.Scalar(), at(v.Mark())});
      return;
    }
    if (!v.IsSequence()) {
      diag_.error(at(v.Mark()),
                  std::string("include must be a path or a list of paths, found ") + typeName(v));
      return;
    }
    for (const auto& p : v)
      if (auto s = scalar(p, "an include")) doc.includes.push_back({"path", *s, at(p.Mark())});
  }

  // One element. False (after a diagnostic) when `n` is not a node at all.
  bool node(const YAML::Node& n, int depth, NodeDef& def) {
    if (expanded_) return false;
    def.where = at(n.Mark());
    if (depth > kMaxDepth) {
      diag_.error(def.where, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
      return false;
    }
    if (!withinBudget(def.where)) return false;
    if (n.IsScalar()) {
      def.tag = n.Scalar();
      return true;
    }
    if (!n.IsMap() || n.size() == 0) {
      diag_.error(def.where,
                  std::string("a node must be a name or a map whose first key is its tag, found ") +
                      (n.IsMap() ? "an empty map" : typeName(n)),
                  "write - Tag or - Tag: {attribute: value, children: [...]}");
      return false;
    }
    auto it = n.begin();
    const YAML::Node tagKey = it->first;
    const YAML::Node tagValue = it->second;
    if (!tagKey.IsScalar()) {
      diag_.error(at(tagKey.Mark()),
                  std::string("a node's tag must be a name, found ") + typeName(tagKey));
      return false;
    }
    def.tag = tagKey.Scalar();
    def.where = at(tagKey.Mark());
    const bool single = n.size() == 1;
    bool hasChildren = false;
    if (tagValue.IsScalar()) {
      def.attributes.push_back({"ID", tagValue.Scalar(), at(tagValue.Mark())});
    } else if (tagValue.IsMap() && single) {
      for (auto b = tagValue.begin(); b != tagValue.end(); ++b)
        entry(b->first, b->second, depth, def, hasChildren);
    } else if (tagValue.IsMap()) {
      // Keys under the tag and keys beside it: usually one key indented one level too few.
      diag_.error(at(tagValue.Mark()), "'" + def.tag + "' has keys both under it and beside it",
                  "write its attributes and children: either all indented under '" + def.tag +
                      ":' or all at the level of '" + def.tag + "'");
    } else if (!tagValue.IsNull()) {
      diag_.error(at(tagValue.Mark()),
                  "the value of '" + def.tag +
                      "' must be its ID, or a map of attributes and children, found " +
                      typeName(tagValue),
                  tagValue.IsSequence() ? "put child nodes under children:" : "");
    }
    for (++it; it != n.end(); ++it) entry(it->first, it->second, depth, def, hasChildren);
    return true;
  }

  // One key of a node's body: children, root, the attributes escape, or an attribute.
  void entry(const YAML::Node& k, const YAML::Node& v, int depth, NodeDef& def, bool& hasChildren) {
    if (!withinBudget(def.where)) return;  // attributes repeated by an alias count too
    if (!k.IsScalar()) {
      diag_.error(at(k.Mark()),
                  std::string("an attribute name must be a scalar, found ") + typeName(k));
      return;
    }
    const std::string& name = k.Scalar();
    if (name == "children" || name == "root") {
      if (hasChildren) {
        diag_.error(at(k.Mark()), "'" + def.tag + "' has children twice",
                    "use either root: or children:, once");
        return;
      }
      hasChildren = true;
      if (name == "root") {
        if (v.IsSequence()) {
          diag_.error(at(v.Mark()), "root: is a single node, found a list",
                      "use children: for a list of nodes");
          return;
        }
        NodeDef child;
        if (node(v, depth + 1, child)) def.children.push_back(std::move(child));
        return;
      }
      if (!v.IsSequence()) {
        diag_.error(at(v.Mark()),
                    std::string("children of '") + def.tag + "' must be a list of nodes, found " +
                        typeName(v),
                    "write children: [A, B] or one '- Node' per line");
        return;
      }
      for (const auto& c : v) {
        NodeDef child;
        if (node(c, depth + 1, child)) def.children.push_back(std::move(child));
      }
      return;
    }
    if (name == "attributes" && v.IsMap()) {
      for (auto a = v.begin(); a != v.end(); ++a) attribute(a->first, a->second, def);
      return;
    }
    attribute(k, v, def);
  }

  void attribute(const YAML::Node& k, const YAML::Node& v, NodeDef& def) {
    if (!k.IsScalar()) {
      diag_.error(at(k.Mark()),
                  std::string("an attribute name must be a scalar, found ") + typeName(k));
      return;
    }
    const std::string& name = k.Scalar();
    if (def.attribute(name)) {
      diag_.error(at(k.Mark()), "duplicate attribute '" + name + "'",
                  "first given at " + def.attribute(name)->where.str());
      return;
    }
    // A node is a map or a kind's name, which starts with a capital (ApproachBall).
    auto looksLikeNode = [](const YAML::Node& item) {
      if (item.IsMap()) return true;
      if (!item.IsScalar() || item.Scalar().empty()) return false;
      return std::isupper(static_cast<unsigned char>(item.Scalar()[0])) != 0;
    };
    if (!def.tag.empty() && v.IsSequence() && v.size() > 0 &&
        std::all_of(v.begin(), v.end(), looksLikeNode)) {
      // A list of what reads as nodes under another key: a misspelt or misplaced `children:`.
      std::string hint = didYouMean(name, {"children"});
      diag_.error(at(k.Mark()),
                  "'" + name + "' of '" + def.tag +
                      "' holds a list of nodes, and an attribute is a single value",
                  hint.empty() ? "child nodes go under children:" : hint);
      return;
    }
    if (auto s = scalar(v, "attribute '" + name + "'")) {
      references_ += s->starts_with('{');
      def.attributes.push_back({name, *s, at(k.Mark())});
    }
  }

  // A value kept as text exactly as written. An unquoted `{key}` parses as a map with one
  // null-valued key; it is read back as the text "{key}", so blackboard references need no quotes.
  std::optional<std::string> scalar(const YAML::Node& v, const std::string& what) {
    if (v.IsScalar()) return v.Scalar();
    if (v.IsNull()) return std::string();
    if (v.IsMap() && v.size() == 1) {
      auto it = v.begin();
      if (it->first.IsScalar() && it->second.IsNull()) return "{" + it->first.Scalar() + "}";
    }
    diag_.error(at(v.Mark()), "the value of " + what + " must be a scalar, found " + typeName(v),
                "quote text that contains YAML syntax: \"...\"");
    return std::nullopt;
  }

  // Every element and attribute takes a few characters of the file, unless YAML aliases
  // (`*name`) repeat them: an alias of its own anchor, or aliases of aliases, expand without end
  // (a fuzzer's two lines took gigabytes). More of them than characters is refused, once.
  bool withinBudget(const SourceLocation& where) {
    if (expanded_) return false;
    if (++elements_ <= text_.size()) return true;
    diag_.error(where, "the file expands to more elements than it has characters",
                "YAML aliases (*name) repeat what their anchor (&name) holds; write it out");
    expanded_ = true;
    return false;
  }

  // The offset of the line that starts a second document: a `---` or content after a `...`,
  // once the first has content; -1 if there is none.
  std::ptrdiff_t secondDocument() const {
    bool content = false, ended = false;
    // A byte order mark, which yaml-cpp skips, is not content.
    const std::size_t start = text_.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    for (std::size_t line = start; line < text_.size();) {
      std::size_t end = text_.find('\n', line);
      if (end == std::string::npos) end = text_.size();
      const std::string_view l(text_.data() + line, end - line);
      const auto marker = [&](std::string_view m) {
        return l.starts_with(m) && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
      };
      const std::size_t first = l.find_first_not_of(" \t\r");
      const bool blank = first == std::string_view::npos || l[first] == '#';
      if (marker("---")) {
        if (content) return static_cast<std::ptrdiff_t>(line);
        const std::size_t rest = l.find_first_not_of(" \t\r", 3);
        content = rest != std::string_view::npos && l[rest] != '#';  // `--- {libero: 1}`
      } else if (marker("...")) {
        ended = content;
      } else if (!blank && l[0] != '%') {
        if (ended) return static_cast<std::ptrdiff_t>(line);
        content = true;
      }
      line = end + 1;
    }
    return -1;
  }

  SourceLocation at(const YAML::Mark& m) const {
    // yaml-cpp counts columns in bytes from 0; report characters from 1.
    if (m.line < 0 || m.column < 0) return {path_, 0, 0};
    return pos_.atLineByte(m.line + 1, m.column);
  }

  const std::string& text_;
  const std::string& path_;
  TextPosition pos_;
  Diagnostics& diag_;
  std::size_t references_ = 0;  // see Document::references
  std::size_t elements_ = 0;    // elements and attributes read so far, aliases expanded
  bool expanded_ = false;       // past the limit: nothing more is read
};

}  // namespace

Document readYaml(const std::string& text, const std::string& path, Diagnostics& diag) {
  return YamlReader(text, path, diag).read();
}

}  // namespace libero
