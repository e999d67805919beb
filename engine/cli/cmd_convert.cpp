// `libero convert IN OUT`: rewrite a definition file in the other syntax (by extension:
// .xml <-> .yaml/.yml). Syntax only: the file is not built, its includes are kept as written.
// Exit codes: 0 written, 1 IN has errors, 2 usage problems (extensions, same file, cannot write).
#include <libero/loader.hpp>

#include "command.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace libero::cli {
namespace {

namespace fs = std::filesystem;

std::string formatOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (ext == ".xml") return "xml";
  if (ext == ".yaml" || ext == ".yml") return "yaml";
  return {};
}

bool isXmlNameStart(unsigned char c) {
  return std::isalpha(c) || c == '_' || c == ':' || c >= 0x80;
}
bool isXmlNameChar(unsigned char c) {
  return isXmlNameStart(c) || std::isdigit(c) || c == '-' || c == '.';
}
bool isXmlName(const std::string& s) {
  if (s.empty() || !isXmlNameStart(static_cast<unsigned char>(s[0]))) return false;
  for (unsigned char c : s)
    if (!isXmlNameChar(c)) return false;
  return true;
}

// YAML allows any text as a tag or attribute name; XML does not.
void checkXmlNames(const NodeDef& def, Diagnostics& diag) {
  if (!isXmlName(def.tag)) diag.error(def.where, "'" + def.tag + "' cannot be an XML element name");
  for (const auto& a : def.attributes)
    if (!isXmlName(a.name)) diag.error(a.where, "'" + a.name + "' cannot be an XML attribute name");
  for (const auto& c : def.children) checkXmlNames(c, diag);
}

int convert(const std::string& in, const std::string& out) {
  const std::string from = formatOf(in), to = formatOf(out);
  if (from.empty() || to.empty()) {
    std::cerr << "libero convert: " << (from.empty() ? in : out)
              << ": unknown file type (expected .xml, .yaml or .yml)\n";
    return 2;
  }
  std::error_code ec;
  if (fs::exists(out) && fs::equivalent(in, out, ec)) {
    std::cerr << "libero convert: refusing to overwrite the input file " << in << "\n";
    return 2;
  }
  Diagnostics diag;
  Document doc = readDocumentFile(in, diag);
  if (to == "xml") {
    for (const auto& a : doc.rootAttributes)
      if (!isXmlName(a.name))
        diag.error(a.where, "'" + a.name + "' cannot be an XML attribute name");
    for (const auto& d : doc.definitions) checkXmlNames(d, diag);
  }
  if (!diag.empty()) {
    std::cerr << diag.str();
    std::cerr << in << ": " << diag.size() << " error" << (diag.size() == 1 ? "" : "s")
              << ", nothing written\n";
    return 1;
  }
  std::ostringstream text;
  if (to == "xml")
    writeXml(doc, text);
  else
    writeYaml(doc, text);
  std::ofstream file(out, std::ios::binary | std::ios::trunc);
  if (!(file << text.str()) || !file.flush()) {
    std::cerr << "libero convert: cannot write " << out << "\n";
    return 2;
  }
  // Counted as `libero check` counts them: a TreeNodesModel declares, it defines nothing.
  const auto definitions =
      std::count_if(doc.definitions.begin(), doc.definitions.end(),
                    [](const NodeDef& d) { return d.tag != "TreeNodesModel"; });
  std::cout << in << " -> " << out << " (" << definitions << " definition"
            << (definitions == 1 ? "" : "s") << ")\n";
  return 0;
}

const CommandRegistration reg{
    {"convert", "Rewrite a definition file as XML or YAML (by the output's extension)",
     [](CLI::App& sub) {
       auto in = std::make_shared<std::string>();
       auto out = std::make_shared<std::string>();
       sub.add_option("in", *in, "the file to read (.xml, .yaml, .yml)")->required();
       sub.add_option("out", *out, "the file to write; never the input")->required();
       return [in, out] { return convert(*in, *out); };
     }}};

}  // namespace
}  // namespace libero::cli
