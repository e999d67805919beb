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
  // stderr (once per process) and in pluginErrors; the others still load. Every `*.lua` file of
  // those folders is loaded as a Lua skill, so a skill written in Lua needs no compiler.
  Session();
  // Reads the files (with includes) and builds `main`; null with diagnostics on error.
  // `mainWhere`: where `main` was written, when not in the files (a role file's `main:`).
  std::shared_ptr<const Program> build(const std::vector<std::string>& files,
                                       const std::string& main, Diagnostics& diag,
                                       const SourceLocation& mainWhere = {});
  Registry registry;
  PluginLoader plugins;
  std::vector<std::string> luaSkills;  // the Lua skill files loaded from the plugin folders
  Diagnostics pluginErrors;
  BlackboardSchema schema;
  ParamTable params;

 private:
  void loadLuaSkills();
};

}  // namespace libero::cli
