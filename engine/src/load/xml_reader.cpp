// The BehaviorTree.CPP v4 / Groot2 XML format -> Document. Syntax only.
#include <libero/loader.hpp>

#include <pugixml.hpp>

#include "load/text_position.hpp"

#include <algorithm>
#include <cstring>

namespace libero {

namespace {

constexpr int kMaxDepth = 256;

// XML whitespace, without the locale lookup of std::isspace (this runs for every byte of every
// start tag).
bool isXmlSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

class XmlReader {
 public:
  XmlReader(const std::string& text, const std::string& path, Diagnostics& diag)
      : text_(text), pos_(text, path), diag_(diag) {}

  Document read() {
    Document doc;
    doc.path = pos_.file();
    doc.format = "xml";
    pugi::xml_document xml;
    // pugixml is lenient with raw '<', '>' and '&&' in attribute values, which real BT.CPP
    // files contain (`_skipIf="a<2"`), so no pre-processing is needed.
    pugi::xml_parse_result r =
        xml.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
      diag_.error(pos_.at(r.offset), std::string("malformed XML: ") + r.description());
      return doc;
    }
    pugi::xml_node root = xml.document_element();
    if (std::strcmp(root.name(), "root") != 0) {
      diag_.error(where(root),
                  std::string("the document element must be <root>, found <") + root.name() + ">");
      return doc;
    }
    for (pugi::xml_attribute a = root.first_attribute(); a; a = a.next_attribute()) {
      if (std::strcmp(a.name(), "BTCPP_format") == 0) {
        // The syntax's version, not the document's: checked, not kept (writeXml writes "4").
        if (std::strcmp(a.value(), "4") != 0)
          diag_.error(where(root, a),
                      std::string("BTCPP_format \"") + a.value() + "\" is not supported",
                      "Libero reads the BehaviorTree.CPP version 4 format");
      } else if (std::strcmp(a.name(), "main_tree_to_execute") == 0) {
        doc.mainTree = a.value();
        doc.mainTreeWhere = where(root, a);
      } else {
        doc.rootAttributes.push_back({a.name(), a.value(), where(root, a)});
      }
    }
    for (pugi::xml_node n = root.first_child(); n; n = n.next_sibling()) {
      if (n.type() != pugi::node_element) continue;
      if (std::strcmp(n.name(), "include") == 0) {
        pugi::xml_attribute p = n.attribute("path");
        if (!p) {
          diag_.error(where(n), "<include> needs a path attribute");
          continue;
        }
        if (n.attribute("ros_pkg"))
          diag_.error(where(n, n.attribute("ros_pkg")), "ros_pkg includes are not supported");
        doc.includes.push_back({"path", p.value(), where(n, p)});
        continue;
      }
      doc.definitions.push_back(element(n, 1));
    }
    return doc;
  }

 private:
  NodeDef element(pugi::xml_node n, int depth) {
    NodeDef def;
    def.tag = n.name();
    def.where = where(n);
    if (depth > kMaxDepth) {
      diag_.error(def.where, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
      return def;
    }
    std::size_t attributes = 0, children = 0;
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) ++attributes;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) ++children;
    def.attributes.reserve(attributes);
    def.children.reserve(children);
    // Attributes come in document order: each one's name is searched from where the previous
    // one was found, so the start tag is scanned once, not once per attribute.
    std::size_t from = static_cast<std::size_t>(std::max<std::ptrdiff_t>(n.offset_debug(), 0));
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute())
      def.attributes.push_back({a.name(), a.value(), where(n, a, from)});
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) def.children.push_back(element(c, depth + 1));
    // Port descriptions in a TreeNodesModel are the element's text.
    if (children == 0 &&
        (def.tag == "input_port" || def.tag == "output_port" || def.tag == "inout_port") &&
        !def.attribute("description")) {
      std::string text = n.text().get();
      if (!text.empty()) def.attributes.push_back({"description", text, def.where});
    }
    return def;
  }

  // pugixml's offset_debug points just past '<'; report the '<'.
  SourceLocation where(pugi::xml_node n) const { return pos_.at(n.offset_debug() - 1); }

  // pugixml keeps no attribute offsets: find `name=` inside the element's start tag, outside
  // quoted values.
  SourceLocation where(pugi::xml_node n, pugi::xml_attribute a) const {
    std::size_t from = static_cast<std::size_t>(std::max<std::ptrdiff_t>(n.offset_debug(), 0));
    return where(n, a, from);
  }

  // The same, searching from `from` (outside a quoted value, inside the start tag); on success
  // `from` moves past the name found, for the next attribute.
  SourceLocation where(pugi::xml_node n, pugi::xml_attribute a, std::size_t& from) const {
    std::ptrdiff_t start = n.offset_debug();
    if (start < 0) return pos_.at(-1);
    const std::size_t nameLen = std::strlen(a.name());
    char quote = 0;
    for (std::size_t i = std::max(from, static_cast<std::size_t>(start)); i < text_.size(); ++i) {
      char c = text_[i];
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '"' || c == '\'') {
        quote = c;
        continue;
      }
      if (c == '>') break;
      if (!isXmlSpace(text_[i - 1]) || text_.compare(i, nameLen, a.name()) != 0) continue;
      std::size_t j = i + nameLen;
      while (j < text_.size() && isXmlSpace(text_[j])) ++j;
      if (j < text_.size() && text_[j] == '=') {
        from = j;
        return pos_.at(static_cast<std::ptrdiff_t>(i));
      }
    }
    return where(n);
  }

  const std::string& text_;
  TextPosition pos_;
  Diagnostics& diag_;
};

}  // namespace

Document readXml(const std::string& text, const std::string& path, Diagnostics& diag) {
  return XmlReader(text, path, diag).read();
}

}  // namespace libero
