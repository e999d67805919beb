#include "cli/session.hpp"

#include <libero/world_keys.hpp>
#include <iostream>

namespace libero::cli {

Session::Session() {
  registerBuiltinNodes(registry);
  // Every robot has the world keys; declaring them first lets scripts read them.
  declareWorldKeys(schema);
  plugins.addDefaultFolders();
  plugins.loadAll(registry, pluginErrors);
  // Commands may make several sessions; the same refusals are worth reading once.
  static bool reported = false;
  if (!pluginErrors.empty() && !reported) {
    reported = true;
    for (const auto& d : pluginErrors.items()) std::cerr << d.str() << "\n";
  }
}

std::shared_ptr<const Program> Session::build(const std::vector<std::string>& files,
                                              const std::string& main, Diagnostics& diag) {
  auto docs = readDocuments(files, diag);
  if (!diag.empty()) return nullptr;
  return buildProgram(registry, schema, params, docs, main, diag);
}

}  // namespace libero::cli
