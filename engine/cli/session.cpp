#include "cli/session.hpp"

#include <libero/world_keys.hpp>

#include "script/lua_skill.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

namespace libero::cli {

Session::Session() {
  registerBuiltinNodes(registry);
  // Every robot has the world keys; declaring them first lets scripts read them.
  declareWorldKeys(schema);
  plugins.addDefaultFolders();
  plugins.loadAll(registry, pluginErrors);
  loadLuaSkills();
  // Commands may make several sessions; the same refusals are worth reading once.
  static bool reported = false;
  if (!pluginErrors.empty() && !reported) {
    reported = true;
    for (const auto& d : pluginErrors.items()) std::cerr << d.str() << "\n";
  }
}

// In file-name order within a folder; a file name taken from an earlier folder shadows later
// ones, as for plugins.
void Session::loadLuaSkills() {
  std::set<std::string> seen;
  for (const auto& folder : plugins.folders()) {
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(folder, ec))
      if (e.path().extension() == ".lua") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files)
      if (seen.insert(f.filename().string()).second &&
          loadLuaSkill(f.string(), registry, pluginErrors))
        luaSkills.push_back(f.string());
  }
}

std::shared_ptr<const Program> Session::build(const std::vector<std::string>& files,
                                              const std::string& main, Diagnostics& diag,
                                              const SourceLocation& mainWhere) {
  auto docs = readDocuments(files, diag);
  if (!diag.empty()) return nullptr;
  return buildProgram(registry, schema, params, docs, main, mainWhere, diag);
}

}  // namespace libero::cli
