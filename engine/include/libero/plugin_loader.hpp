#pragma once
// Finding and loading skill and platform plugins (docs/plugins.md).
//
// Lifetime rule: a loaded library is never unloaded. The registry's factories, the behaviours
// of every program built from them and every platform point into the library's code, and a
// program may outlive the loader; so the loader never calls dlclose, and a library stays mapped
// until the process exits. Loading the same file again (another loader, another registry) reuses
// the mapped library.
#include <libero/error.hpp>
#include <libero/platform.hpp>
#include <libero/registry.hpp>

#include <memory>
#include <string>
#include <vector>

namespace libero {

// One plugin that loaded.
struct LoadedPlugin {
  std::string name;           // from its descriptor
  std::string file;           // the library's path
  std::string liberoVersion;  // the Libero version it was built against
  int abi = 0;
  std::vector<std::string> nodes;  // the node IDs it registered, sorted
  bool platform = false;           // it can build a platform
};

class PluginLoader {
 public:
  PluginLoader();  // no folders: add them, or call addDefaultFolders()
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // Folders are searched in the order they were added; a plugin file name found in several
  // folders is taken from the first (so a build tree shadows an installed copy).
  void addFolder(const std::string& folder);
  // The folders of LIBERO_PLUGIN_PATH (colon-separated), if set.
  void addEnvironmentFolders();
  // LIBERO_PLUGIN_PATH, then the build tree's plugin folder, then the installed plugin folder.
  void addDefaultFolders();
  // The `plugins:` list of a configuration file: each entry is a folder (searched) or a library
  // file (loaded by loadAll). Relative entries are relative to baseDir (the config's folder).
  void addConfigEntries(const std::vector<std::string>& entries, const std::string& baseDir = {});

  // Loads every libero_*.so of the search folders and every file added by addConfigEntries.
  // A plugin that is refused is reported in diag and the others still load. Returns the number
  // of plugins loaded by this call.
  int loadAll(Registry& registry, Diagnostics& diag);
  // Loads one plugin: a path (contains '/') or a name ("ball" finds libero_ball.so in the
  // folders). Returns false with the reason in diag. A plugin already loaded is not loaded again.
  bool load(const std::string& nameOrFile, Registry& registry, Diagnostics& diag);

  // Builds the platform of the platform plugin `name`, loading it first if needed. Null with the
  // reason (not found with did-you-mean, not a platform, the factory's error) in diag.
  std::unique_ptr<Platform> createPlatform(const std::string& name, const PlatformConfig& config,
                                           Registry& registry, Diagnostics& diag);

  const std::vector<std::string>& folders() const { return folders_; }
  const std::vector<LoadedPlugin>& loaded() const { return loaded_; }
  const LoadedPlugin* find(const std::string& name) const;
  // The plugin names (libero_<name>.so) available in the folders, loaded or not.
  std::vector<std::string> available() const;

 private:
  struct Entry;
  bool loadFile(const std::string& file, Registry& registry, Diagnostics& diag);
  std::string locate(const std::string& name) const;
  std::vector<std::string> folders_;
  std::vector<std::string> files_;  // explicit files from config entries
  std::vector<LoadedPlugin> loaded_;
  std::vector<std::unique_ptr<Entry>> entries_;  // parallel to loaded_
};

// Reads the `plugins:` list of a YAML configuration file (a sequence of strings, or absent).
// Returns false with the reason in diag when the file cannot be read or `plugins` is not a list.
bool readPluginEntries(const std::string& configFile, std::vector<std::string>& entries,
                       Diagnostics& diag);

// The Groot2 TreeNodesModel XML of the registry's node kinds (built-in ones only when asked),
// sorted by ID; see docs/plugins.md for the type names.
std::string writeGrootModel(const Registry& registry, bool includeBuiltins);
// The type name a port of this type has in a Groot2 model ("double", "libero::Pose2", ...).
std::string_view grootTypeName(ValueType type);

}  // namespace libero
