// Placeholder until the YAML reader and the writers land.
#include <libero/loader.hpp>

namespace libero {
Document readYaml(const std::string&, const std::string& path, Diagnostics& diag) {
  diag.error({path, 0, 0}, "YAML definitions are not available in this build");
  return Document{path, "yaml", {}, {}, {}, {}, {}};
}
void writeXml(const Document&, std::ostream&) {}
void writeYaml(const Document&, std::ostream&) {}
}  // namespace libero
