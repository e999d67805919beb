// Loading plugin libraries: search folders, the ABI check, atomic registration of a plugin's
// node kinds, platform factories. See plugin_loader.hpp for the lifetime rule (never unload).
#include <libero/plugin.hpp>
#include <libero/plugin_loader.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace libero {

namespace fs = std::filesystem;

// A loaded library: its handle (kept open for the life of the process) and its descriptor.
struct PluginLoader::Entry {
  void* handle = nullptr;
  const LiberoPluginDescriptor* descriptor = nullptr;
  std::string canonical;  // canonical path, to recognise a file loaded twice
};

namespace {

constexpr std::string_view kPrefix = "libero_";
constexpr std::string_view kSuffix = ".so";

bool isPluginFileName(const std::string& fileName) {
  return fileName.size() > kPrefix.size() + kSuffix.size() && fileName.starts_with(kPrefix) &&
         fileName.ends_with(kSuffix);
}

std::string pluginNameOf(const std::string& fileName) {
  return fileName.substr(kPrefix.size(), fileName.size() - kPrefix.size() - kSuffix.size());
}

std::string canonicalOf(const std::string& file) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(file, ec);
  return ec ? file : p.string();
}

// The libero_*.so files of one folder, sorted by name; none if it does not exist.
std::vector<fs::path> pluginFilesIn(const std::string& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return out;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    if (isPluginFileName(e.path().filename().string()) && !e.is_directory(ec))
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

}  // namespace

PluginLoader::PluginLoader() = default;
PluginLoader::~PluginLoader() = default;  // deliberately no dlclose (see the header)

void PluginLoader::addFolder(const std::string& folder) {
  if (folder.empty()) return;
  if (std::find(folders_.begin(), folders_.end(), folder) == folders_.end())
    folders_.push_back(folder);
}

void PluginLoader::addEnvironmentFolders() {
  const char* path = std::getenv("LIBERO_PLUGIN_PATH");
  if (!path) return;
  std::stringstream ss(path);
  std::string folder;
  while (std::getline(ss, folder, ':')) addFolder(folder);
}

void PluginLoader::addDefaultFolders() {
  addEnvironmentFolders();
#ifdef LIBERO_DEFAULT_PLUGIN_DIR
  addFolder(LIBERO_DEFAULT_PLUGIN_DIR);
#endif
#ifdef LIBERO_INSTALL_PLUGIN_DIR
  addFolder(LIBERO_INSTALL_PLUGIN_DIR);
#endif
}

void PluginLoader::addConfigEntries(const std::vector<std::string>& entries,
                                    const std::string& baseDir) {
  for (const auto& entry : entries) {
    fs::path p(entry);
    if (p.is_relative() && !baseDir.empty()) p = fs::path(baseDir) / p;
    std::error_code ec;
    if (fs::is_directory(p, ec))
      addFolder(p.string());
    else
      files_.push_back(p.string());
  }
}

int PluginLoader::loadAll(Registry& registry, Diagnostics& diag) {
  int count = 0;
  std::set<std::string> seenNames;  // file names already taken from an earlier folder
  for (const auto& folder : folders_) {
    for (const auto& file : pluginFilesIn(folder)) {
      if (!seenNames.insert(file.filename().string()).second) continue;  // shadowed
      std::size_t before = loaded_.size();
      if (loadFile(file.string(), registry, diag) && loaded_.size() > before) ++count;
    }
  }
  for (const auto& file : files_) {
    std::size_t before = loaded_.size();
    if (loadFile(file, registry, diag) && loaded_.size() > before) ++count;
  }
  return count;
}

bool PluginLoader::load(const std::string& nameOrFile, Registry& registry, Diagnostics& diag) {
  if (nameOrFile.find('/') != std::string::npos) return loadFile(nameOrFile, registry, diag);
  if (find(nameOrFile)) return true;
  std::string file = locate(nameOrFile);
  if (file.empty()) {
    std::vector<std::string> candidates = available();
    for (const auto& p : loaded_) candidates.push_back(p.name);
    diag.error({std::string(kPrefix) + nameOrFile + std::string(kSuffix), 0, 0},
               "plugin '" + nameOrFile + "' not found in the plugin folders (" +
                   (folders_.empty() ? std::string("none configured") : joined(folders_)) + ")",
               didYouMean(nameOrFile, candidates));
    return false;
  }
  return loadFile(file, registry, diag);
}

std::string PluginLoader::locate(const std::string& name) const {
  const std::string fileName = std::string(kPrefix) + name + std::string(kSuffix);
  for (const auto& folder : folders_) {
    std::error_code ec;
    fs::path p = fs::path(folder) / fileName;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  for (const auto& file : files_)
    if (fs::path(file).filename() == fileName) return file;
  return {};
}

std::vector<std::string> PluginLoader::available() const {
  std::set<std::string> names;
  for (const auto& folder : folders_)
    for (const auto& file : pluginFilesIn(folder))
      names.insert(pluginNameOf(file.filename().string()));
  for (const auto& file : files_) {
    std::string fileName = fs::path(file).filename().string();
    if (isPluginFileName(fileName)) names.insert(pluginNameOf(fileName));
  }
  return {names.begin(), names.end()};
}

const LoadedPlugin* PluginLoader::find(const std::string& name) const {
  for (const auto& p : loaded_)
    if (p.name == name) return &p;
  return nullptr;
}

bool PluginLoader::loadFile(const std::string& file, Registry& registry, Diagnostics& diag) {
  const SourceLocation where{file, 0, 0};
  const std::string canonical = canonicalOf(file);
  for (const auto& e : entries_)
    if (e->canonical == canonical) return true;  // this loader has it already

  dlerror();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    diag.error(where,
               std::string("cannot load plugin library: ") + (why ? why : "unknown dlopen error"),
               "rebuild it against this libero, or remove it from the plugin folder");
    return false;
  }
  // Never dlclose, even on refusal: a refused library may have run static constructors that
  // registered callbacks elsewhere; unmapping it could leave dangling pointers.
  dlerror();
  void* symbol = dlsym(handle, LIBERO_PLUGIN_ENTRY_NAME);
  if (!symbol) {
    diag.error(where,
               "not a Libero plugin: it exports no entry point '" LIBERO_PLUGIN_ENTRY_NAME "'",
               "declare it with LIBERO_PLUGIN(name, registerFn) or LIBERO_PLATFORM_PLUGIN(name, "
               "factoryFn) "
               "and rebuild it");
    return false;
  }
  auto entry = reinterpret_cast<LiberoPluginEntry>(symbol);
  const LiberoPluginDescriptor* d = entry();
  if (!d) {
    diag.error(where, "the plugin's entry point returned no descriptor",
               "rebuild it with LIBERO_PLUGIN(...)");
    return false;
  }
  // Only the stable header is read before this check.
  const std::string name = d->name ? d->name : "";
  const std::string shownName = name.empty() ? fs::path(file).filename().string() : name;
  if (d->abi != LIBERO_PLUGIN_ABI) {
    diag.error(where,
               "plugin " + shownName + " was built for plugin ABI " + std::to_string(d->abi) +
                   ", this libero has ABI " + std::to_string(LIBERO_PLUGIN_ABI) + ": rebuild " +
                   shownName + " against this libero",
               std::string("built with libero ") + (d->liberoVersion ? d->liberoVersion : "?") +
                   ", this is " + LIBERO_VERSION_STRING);
    return false;
  }
  if (name.empty()) {
    diag.error(where, "the plugin's descriptor has no name",
               "pass a name to LIBERO_PLUGIN and rebuild it");
    return false;
  }
  if (const LoadedPlugin* other = find(name)) {
    diag.error(where, "plugin '" + name + "' is already loaded from " + other->file,
               "two libraries claim the same plugin name: remove one of them");
    return false;
  }
  if (!d->registerSkills && !d->createPlatform) {
    diag.error(where, "plugin '" + name + "' has neither skills nor a platform");
    return false;
  }

  // Register into a staging registry first, so a refused plugin adds nothing.
  Registry staging;
  if (d->registerSkills) {
    try {
      d->registerSkills(staging);
    } catch (const std::exception& e) {
      diag.error(where, "plugin '" + name + "' failed while registering its skills: " + e.what());
      return false;
    } catch (...) {
      diag.error(where,
                 "plugin '" + name + "' failed while registering its skills (unknown exception)");
      return false;
    }
  }
  bool clash = false;
  for (const auto& [id, kind] : staging.kinds()) {
    if (const NodeKind* existing = registry.find(id)) {
      const std::string& owner = existing->manifest.plugin;
      const LoadedPlugin* ownerPlugin = find(owner);
      diag.error(where,
                 "skill '" + id + "' of plugin '" + name + "' is already registered by " +
                     (owner == "builtin" ? std::string("the engine's built-in nodes")
                                         : "plugin '" + owner + "'" +
                                               (ownerPlugin ? " (" + ownerPlugin->file + ")" : "")),
                 "rename the skill in one of them; plugin '" + name + "' was not loaded");
      clash = true;
    }
  }
  if (clash) return false;

  LoadedPlugin info{name,   file, d->liberoVersion ? d->liberoVersion : "",
                    d->abi, {},   d->createPlatform != nullptr};
  for (const auto& [id, kind] : staging.kinds()) {
    NodeManifest manifest = kind.manifest;
    manifest.plugin = name;
    registry.add(std::move(manifest), kind.factory);
    info.nodes.push_back(id);
  }
  loaded_.push_back(std::move(info));
  entries_.push_back(std::make_unique<Entry>(Entry{handle, d, canonical}));
  return true;
}

std::unique_ptr<Platform> PluginLoader::createPlatform(const std::string& name,
                                                       const PlatformConfig& config,
                                                       Registry& registry, Diagnostics& diag) {
  if (!find(name) && !load(name, registry, diag)) return nullptr;
  std::size_t index = 0;
  while (loaded_[index].name != name) ++index;
  const LiberoPluginDescriptor* d = entries_[index]->descriptor;
  const SourceLocation where{loaded_[index].file, 0, 0};
  if (!d->createPlatform) {
    std::vector<std::string> platforms;
    for (const auto& p : loaded_)
      if (p.platform) platforms.push_back(p.name);
    diag.error(where, "plugin '" + name + "' is a skill plugin, not a platform",
               platforms.empty() ? std::string("no platform plugin is loaded")
                                 : "loaded platforms: " + joined(platforms));
    return nullptr;
  }
  try {
    std::unique_ptr<Platform> platform(d->createPlatform(config));
    if (!platform)
      diag.error(where, "platform '" + name + "' could not be created (its factory returned null)");
    return platform;
  } catch (const std::exception& e) {
    diag.error(where, "platform '" + name + "' could not be created: " + e.what());
  } catch (...) {
    diag.error(where, "platform '" + name + "' could not be created (unknown exception)");
  }
  return nullptr;
}

}  // namespace libero
