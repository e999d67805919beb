// The BehaviorTree.CPP v4 / Groot2 XML format -> Document. Syntax only.
#include <libero/loader.hpp>

#include <pugixml.hpp>

#include "load/text_position.hpp"

#include <algorithm>
#include <cstring>

namespace libero {

namespace {

using namespace std::string_view_literals;

constexpr int kMaxDepth = 256;

class XmlReader {
 public:
  XmlReader(const std::string& text, const std::string& path, Diagnostics& diag)
      : text_(text), buffer_(text), pos_(text, path), diag_(diag) {}

  Document read() {
    Document doc;
    doc.path = pos_.file();
    doc.format = "xml";
    pugi::xml_document xml;
    // Parsed in place, in a copy of the text: every name pugixml hands out then points into
    // buffer_ at its own offset in the text, which gives each attribute its line and column
    // without searching for it (pugixml keeps offsets of elements only). pugixml is lenient with
    // raw '<', '>' and '&&' in attribute values, which real BT.CPP files contain
    // (`_skipIf="a<2"`), so no pre-processing is needed.
    pugi::xml_parse_result r = xml.load_buffer_inplace(buffer_.data(), buffer_.size(),
                                                       pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
      if (r.status == pugi::status_end_element_mismatch) {
        // pugixml points at the name of the end tag that closes the wrong element (and names
        // neither), or at the end of a file that ends with an element open.
        const std::size_t begin = std::min(static_cast<std::size_t>(r.offset), text_.size());
        const std::size_t end = std::min(text_.find_first_of(" \t\r\n>", begin), begin + 64);
        const std::string name = text_.substr(begin, end - begin);
        if (begin >= 2 && text_.compare(begin - 2, 2, "</") == 0 && !name.empty())
          diag_.error(
              pos_.at(r.offset),
              "malformed XML: the end tag </" + name + "> does not close the element open here",
              "an element opened before it is not closed, or this end tag is misspelt");
        else
          diag_.error(pos_.at(r.offset),
                      "malformed XML: the file ends before every element is closed");
        return doc;
      }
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
          diag_.error(where(a), std::string("BTCPP_format \"") + a.value() + "\" is not supported",
                      "Libero reads the BehaviorTree.CPP version 4 format");
      } else if (std::strcmp(a.name(), "main_tree_to_execute") == 0) {
        doc.mainTree = a.value();
        doc.mainTreeWhere = where(a);
      } else {
        doc.rootAttributes.push_back({a.name(), a.value(), where(a)});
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
        if (pugi::xml_attribute ros = n.attribute("ros_pkg"))
          diag_.error(where(ros), "ros_pkg includes are not supported");
        doc.includes.push_back({"path", p.value(), where(p)});
        continue;
      }
      element(n, 1, doc.definitions.emplace_back());
    }
    doc.references = references_;
    return doc;
  }

 private:
  // Fills `def` in place (a definition returned by value was moved into its parent's vector, and
  // every attribute into its element's: 8% of the reader's instructions).
  void element(pugi::xml_node n, int depth, NodeDef& def) {
    // pugixml's accessors are calls into its library: each name is asked for once.
    const char* tag = n.name();
    def.tag = tag;
    def.where = elementAt(tag);
    if (depth > kMaxDepth) {
      diag_.error(def.where, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
      return;
    }
    std::size_t attributes = 0, children = 0;
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) ++attributes;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) ++children;
    def.attributes.reserve(attributes);
    def.children.reserve(children);
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
      AttributeDef& attribute = def.attributes.emplace_back();
      const char* name = a.name();
      attribute.name = name;
      attribute.value = a.value();
      references_ += attribute.value.starts_with('{');
      attribute.where = pos_.at(offsetOf(name));
    }
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) element(c, depth + 1, def.children.emplace_back());
    // Port descriptions in a TreeNodesModel are the element's text.
    if (children == 0 &&
        (def.tag == "input_port"sv || def.tag == "output_port"sv || def.tag == "inout_port"sv) &&
        !def.attribute("description")) {
      std::string text = n.text().get();
      if (!text.empty()) def.attributes.push_back({"description", text, def.where});
    }
  }

  // The '<' of an element: its name starts just after it.
  SourceLocation where(pugi::xml_node n) const { return elementAt(n.name()); }
  SourceLocation elementAt(const char* tag) const {
    const std::ptrdiff_t name = offsetOf(tag);
    return pos_.at(name < 0 ? name : name - 1);
  }
  SourceLocation where(pugi::xml_attribute a) const { return pos_.at(offsetOf(a.name())); }

  // A name handed out by pugixml -> its offset in the text (see read()); -1 if it is not in
  // the buffer.
  std::ptrdiff_t offsetOf(const char* name) const {
    const char* begin = buffer_.data();
    if (name < begin || name >= begin + buffer_.size()) return -1;
    return name - begin;
  }

  const std::string& text_;  // as read, for error messages: buffer_ is parsed in place
  std::string buffer_;  // parsed in place: pugixml writes terminators and decoded values into it
  TextPosition pos_;
  Diagnostics& diag_;
  std::size_t references_ = 0;  // see Document::references
};

}  // namespace

Document readXml(const std::string& text, const std::string& path, Diagnostics& diag) {
  return XmlReader(text, path, diag).read();
}

}  // namespace libero
