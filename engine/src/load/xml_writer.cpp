// Document -> the BehaviorTree.CPP v4 / Groot2 XML format, laid out as Groot2 writes it
// (declaration, 4-space indent, self-closing empty elements).
#include <libero/loader.hpp>

#include <pugixml.hpp>

#include <ostream>
#include <sstream>

namespace libero {

namespace {

void element(pugi::xml_node parent, const NodeDef& def) {
  pugi::xml_node e = parent.append_child(def.tag.c_str());
  for (const auto& a : def.attributes) e.append_attribute(a.name.c_str()) = a.value.c_str();
  for (const auto& c : def.children) element(e, c);
}

}  // namespace

void writeXml(const Document& doc, std::ostream& out) {
  pugi::xml_document xml;
  pugi::xml_node decl = xml.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = xml.append_child("root");
  // The format version is the syntax's, not the document's: the reader checks it and does not
  // keep it, so every written file says 4.
  root.append_attribute("BTCPP_format") = "4";
  if (!doc.mainTree.empty()) root.append_attribute("main_tree_to_execute") = doc.mainTree.c_str();
  for (const auto& a : doc.rootAttributes) root.append_attribute(a.name.c_str()) = a.value.c_str();
  for (const auto& inc : doc.includes)
    root.append_child("include").append_attribute("path") = inc.value.c_str();
  for (const auto& def : doc.definitions) element(root, def);
  std::ostringstream text;
  xml.save(text, "    ", pugi::format_indent, pugi::encoding_utf8);
  // pugixml closes empty elements with " />"; Groot2 and BT.CPP write "/>". Attribute values
  // cannot hold a raw newline (pugixml writes &#10;), so a " />" that ends a line is a tag end.
  std::string s = text.str();
  std::string::size_type at = 0;
  while ((at = s.find(" />\n", at)) != std::string::npos) s.erase(at, 1);
  out << s;
}

}  // namespace libero
