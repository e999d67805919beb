// The plugin loader's rules (docs/plugins.md): what loads, what is refused and with which
// message, where plugins are searched.
#include <catch2/catch.hpp>
#include <libero/plugin.hpp>
#include <libero/plugin_loader.hpp>

#include "support/fixtures.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace libero;
namespace fs = std::filesystem;

namespace {

const std::string kDir = LIBERO_TEST_PLUGIN_DIR;
std::string lib(const std::string& name) { return kDir + "/libero_" + name + ".so"; }

// A fresh temporary folder per test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    static int n = 0;
    path = fs::temp_directory_path() /
           ("libero-plugin-test-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

// Sets an environment variable for one test and restores it after.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(std::string n, const std::string& value) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) old = v;
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

}  // namespace

TEST_CASE("A good plugin registers its skills under its own name", "[plugin][loader]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  REQUIRE(loader.load(lib("counter"), registry, diag));
  CHECK(diag.empty());
  REQUIRE(loader.loaded().size() == 1);
  const LoadedPlugin& p = loader.loaded()[0];
  CHECK(p.name == "counter");
  CHECK(p.file == lib("counter"));
  CHECK(p.liberoVersion == LIBERO_VERSION_STRING);
  CHECK(p.abi == LIBERO_PLUGIN_ABI);
  CHECK_FALSE(p.platform);
  CHECK(p.nodes == std::vector<std::string>{"TestAt", "TestCounter"});
  REQUIRE(registry.find("TestCounter"));
  CHECK(registry.find("TestCounter")->manifest.plugin == "counter");
  CHECK(registry.find("TestAt")->manifest.category == NodeCategory::Condition);
}

TEST_CASE("A plugin's skill builds into a program and ticks", "[plugin][loader]") {
  test::Fixture f;
  PluginLoader loader;
  REQUIRE(loader.load(lib("counter"), f.registry, f.diag));
  REQUIRE(f.load(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><TestCounter target="3" count="{n}"/><Act name="After"/></Sequence></BehaviorTree></root>)"));
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str().empty());
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:After");
  SlotId n = f.schema.find("n");
  REQUIRE(n != kNoSlot);
  REQUIRE(f.blackboard->get<std::int64_t>(n));
  CHECK(*f.blackboard->get<std::int64_t>(n) == 3);
  // The skill's parameter was declared with its manifest default.
  CHECK(f.params.find("test.step") != kNoParam);
}

TEST_CASE("Loading the same file twice with one loader is a no-op", "[plugin][loader]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  REQUIRE(loader.load(lib("counter"), registry, diag));
  REQUIRE(loader.load(lib("counter"), registry, diag));
  CHECK(diag.empty());
  CHECK(loader.loaded().size() == 1);
}

TEST_CASE("Refused: a plugin built for another plugin ABI", "[plugin][loader][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  CHECK_FALSE(loader.load(lib("oldabi"), registry, diag));
  REQUIRE(diag.size() == 1);
  const std::string expected = "plugin oldabi was built for plugin ABI " +
                               std::to_string(LIBERO_PLUGIN_ABI + 1) + ", this libero has ABI " +
                               std::to_string(LIBERO_PLUGIN_ABI) +
                               ": rebuild oldabi against this libero";
  CHECK(diag.items()[0].message == expected);
  CHECK(diag.items()[0].where.file == lib("oldabi"));
  CHECK_THAT(diag.items()[0].hint, Catch::Contains("built with libero 9.9.9"));
  CHECK(loader.loaded().empty());
}

TEST_CASE("Refused: a library without the entry point", "[plugin][loader][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  CHECK_FALSE(loader.load(lib("noentry"), registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message ==
        "not a Libero plugin: it exports no entry point 'libero_plugin'");
  CHECK_THAT(diag.items()[0].hint, Catch::Contains("LIBERO_PLUGIN(name, registerFn)"));
  CHECK_THAT(diag.str(), Catch::StartsWith(lib("noentry") + ": error: "));
}

TEST_CASE("Refused: a file that is not a loadable library, with dlerror's text",
          "[plugin][loader][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  CHECK_FALSE(loader.load(lib("junk"), registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.items()[0].message, Catch::StartsWith("cannot load plugin library: "));
  CHECK_THAT(diag.items()[0].message, Catch::Contains("libero_junk.so"));  // dlerror names the file
  CHECK_FALSE(loader.load(kDir + "/libero_missing.so", registry, diag));
  CHECK_THAT(diag.items()[1].message, Catch::Contains("No such file"));
}

TEST_CASE("Refused: a skill name another plugin registered; nothing of the plugin is added",
          "[plugin][loader][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  REQUIRE(loader.load(lib("counter"), registry, diag));
  CHECK_FALSE(loader.load(lib("rival"), registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message ==
        "skill 'TestCounter' of plugin 'rival' is already registered by plugin 'counter' (" +
            lib("counter") + ")");
  CHECK(diag.items()[0].hint == "rename the skill in one of them; plugin 'rival' was not loaded");
  CHECK(registry.find("RivalOnly") == nullptr);
  CHECK(registry.find("TestCounter")->manifest.plugin == "counter");
  CHECK(loader.find("rival") == nullptr);
}

TEST_CASE("Refused: a skill name of the engine's built-in nodes", "[plugin][loader][refusal]") {
  Registry registry;
  registerBuiltinNodes(registry);
  registry.add(NodeManifest{"TestAt", NodeCategory::Action, "", {}, {}, "builtin", 0, 0},
               NodeFactory{});
  Diagnostics diag;
  PluginLoader loader;
  CHECK_FALSE(loader.load(lib("counter"), registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message ==
        "skill 'TestAt' of plugin 'counter' is already registered by the engine's built-in nodes");
}

TEST_CASE("Refused: a plugin whose registration throws; nothing of it is added",
          "[plugin][loader][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  CHECK_FALSE(loader.load(lib("thrower"), registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message ==
        "plugin 'thrower' failed while registering its skills: calibration file missing");
  CHECK(registry.find("ThrowerFirst") == nullptr);
}

TEST_CASE("Refused: a second library claiming a loaded plugin's name",
          "[plugin][loader][refusal]") {
  TempDir tmp;
  fs::copy_file(lib("counter"), tmp.path / "libero_counter_copy.so");
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  REQUIRE(loader.load(lib("counter"), registry, diag));
  CHECK_FALSE(loader.load((tmp.path / "libero_counter_copy.so").string(), registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message == "plugin 'counter' is already loaded from " + lib("counter"));
}

TEST_CASE("Refused: a named plugin that is not in the folders, with did-you-mean",
          "[plugin][loader][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  loader.addFolder(kDir);
  CHECK_FALSE(loader.load("countr", registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message ==
        "plugin 'countr' not found in the plugin folders (" + kDir + ")");
  CHECK(diag.items()[0].hint == "did you mean 'counter'?");
}

TEST_CASE("Loading a folder loads every good plugin and reports every refused one",
          "[plugin][loader]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  loader.addFolder(kDir);
  CHECK(loader.loadAll(registry, diag) == 2);  // counter, toyplatform
  CHECK(loader.find("counter"));
  CHECK(loader.find("toyplatform"));
  // junk, noentry, oldabi, rival (clash with counter, which sorts first), thrower
  CHECK(diag.size() == 5);
  CHECK(registry.find("TestCounter")->manifest.plugin == "counter");
  CHECK(loader.available() == std::vector<std::string>{"counter", "junk", "noentry", "oldabi",
                                                       "rival", "thrower", "toyplatform"});
}

TEST_CASE("A plugin file name found in two folders is taken from the first",
          "[plugin][loader][search]") {
  TempDir tmp;
  fs::copy_file(lib("counter"), tmp.path / "libero_counter.so");
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  loader.addFolder(tmp.path.string());
  loader.addFolder(kDir);
  loader.loadAll(registry, diag);
  REQUIRE(loader.find("counter"));
  CHECK(loader.find("counter")->file == (tmp.path / "libero_counter.so").string());
  for (const auto& d : diag.items()) CHECK_THAT(d.message, !Catch::Contains("already loaded"));
}

TEST_CASE("LIBERO_PLUGIN_PATH adds its colon-separated folders", "[plugin][loader][search]") {
  Registry registry;
  Diagnostics diag;
  {
    ScopedEnv none("LIBERO_PLUGIN_PATH", "");
    PluginLoader without;
    without.addEnvironmentFolders();
    CHECK(without.folders().empty());
    CHECK_FALSE(without.load("counter", registry, diag));
  }
  ScopedEnv env("LIBERO_PLUGIN_PATH", "/nonexistent/libero:" + kDir);
  PluginLoader loader;
  loader.addEnvironmentFolders();
  CHECK(loader.folders() == std::vector<std::string>{"/nonexistent/libero", kDir});
  CHECK(loader.load("counter", registry, diag));
  PluginLoader defaults;
  defaults.addDefaultFolders();
  REQUIRE(defaults.folders().size() >= 2);
  CHECK(defaults.folders()[1] == kDir);  // environment first, then the build and install folders
}

TEST_CASE("A configuration's plugins: list names files and folders, relative to the file",
          "[plugin][loader][config]") {
  TempDir tmp;
  fs::create_directories(tmp.path / "mine");
  fs::copy_file(lib("counter"), tmp.path / "mine" / "libero_counter.so");
  std::string config =
      tmp.file("team.yaml", "name: test\nplugins:\n  - " + lib("toyplatform") + "\n  - mine\n");
  std::vector<std::string> entries;
  Diagnostics diag;
  REQUIRE(readPluginEntries(config, entries, diag));
  CHECK(entries == std::vector<std::string>{lib("toyplatform"), "mine"});
  PluginLoader loader;
  loader.addConfigEntries(entries, tmp.path.string());
  CHECK(loader.folders() == std::vector<std::string>{(tmp.path / "mine").string()});
  Registry registry;
  CHECK(loader.loadAll(registry, diag) == 2);
  CHECK(diag.empty());
  CHECK(loader.find("counter"));
  CHECK(loader.find("toyplatform"));
}

TEST_CASE("A configuration's plugins: must be a list of paths", "[plugin][loader][config]") {
  TempDir tmp;
  std::vector<std::string> entries;
  Diagnostics diag;
  CHECK(readPluginEntries(tmp.file("none.yaml", "name: x\n"), entries, diag));
  CHECK(entries.empty());
  CHECK_FALSE(readPluginEntries(tmp.file("bad.yaml", "name: x\nplugins: 3\n"), entries, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message == "'plugins' must be a list of plugin folders or library files");
  CHECK(diag.items()[0].where.line == 2);
  CHECK(diag.items()[0].where.column == 10);
  CHECK_FALSE(
      readPluginEntries(tmp.file("item.yaml", "plugins:\n  - a\n  - {x: 1}\n"), entries, diag));
  REQUIRE(diag.size() == 2);
  CHECK(diag.items()[1].where.line == 3);
  CHECK_FALSE(readPluginEntries((tmp.path / "absent.yaml").string(), entries, diag));
  CHECK(diag.items()[2].message == "cannot read the configuration file");
}

TEST_CASE("A platform plugin builds its platform from the config", "[plugin][platform]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  loader.addFolder(kDir);
  PlatformConfig config;
  config.teams = 2;
  config.robotsPerTeam = 3;
  auto platform = loader.createPlatform("toyplatform", config, registry, diag);
  REQUIRE(platform);
  CHECK(diag.empty());
  CHECK(platform->robots().size() == 6);
  platform->step();
  CHECK(platform->time() == 0.5);
  CHECK(loader.find("toyplatform")->platform);
}

TEST_CASE("Refused: a platform that is not found, with did-you-mean",
          "[plugin][platform][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  loader.addFolder(kDir);
  CHECK_FALSE(loader.createPlatform("toyplatfrom", {}, registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK_THAT(diag.items()[0].message,
             Catch::StartsWith("plugin 'toyplatfrom' not found in the plugin folders"));
  CHECK(diag.items()[0].hint == "did you mean 'toyplatform'?");
}

TEST_CASE("Refused: a skill plugin asked for a platform, and a factory that throws",
          "[plugin][platform][refusal]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  loader.addFolder(kDir);
  CHECK_FALSE(loader.createPlatform("counter", {}, registry, diag));
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].message == "plugin 'counter' is a skill plugin, not a platform");
  PlatformConfig failing;
  failing.options["fail"] = "yes";
  CHECK_FALSE(loader.createPlatform("toyplatform", failing, registry, diag));
  REQUIRE(diag.size() == 2);
  CHECK(diag.items()[1].message == "platform 'toyplatform' could not be created: asked to fail");
  CHECK(diag.items()[0].hint == "no platform plugin is loaded");
}
