#pragma once
// What every subcommand needs to build a program: a registry with the built-in nodes and the
// loaded plugins, and the blackboard schema and parameter table of one team.
#include <libero/loader.hpp>
#include <libero/plugin_loader.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>

#include <memory>
#include <string>
#include <vector>

namespace libero::cli {

class Session {
 public:
  // Registers the built-in nodes and loads every plugin of the default search (LIBERO_PLUGIN_PATH,
  // the build tree's and the installed plugin folder). A plugin that is refused is reported on
  // stderr (once per process) and in pluginErrors; the others still load.
  Session();
  // Reads the files (with includes) and builds `main`; null with diagnostics on error.
  std::shared_ptr<const Program> build(const std::vector<std::string>& files,
                                       const std::string& main, Diagnostics& diag);
  Registry registry;
  PluginLoader plugins;
  Diagnostics pluginErrors;
  BlackboardSchema schema;
  ParamTable params;
};

}  // namespace libero::cli
