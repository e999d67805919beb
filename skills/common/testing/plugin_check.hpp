#pragma once
// Loads one skill plugin from the build's plugin folder with PluginLoader, as every libero
// command does, and checks that the registry knows each expected skill with its manifest.
#include <catch2/catch.hpp>
#include <libero/plugin_loader.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace libero::skills::test {

struct ExpectedSkill {
  std::string id;
  std::vector<std::string> ports;
  std::vector<std::string> params;
};

inline void checkPluginManifests(const std::string& plugin,
                                 const std::vector<ExpectedSkill>& skills) {
  PluginLoader loader;
  loader.addFolder(LIBERO_PLUGIN_DIR);
  Registry registry;
  Diagnostics diag;
  INFO("plugin " << plugin);
  REQUIRE(loader.load(plugin, registry, diag));
  REQUIRE(diag.empty());
  for (const ExpectedSkill& s : skills) {
    INFO("skill " << s.id);
    const NodeKind* kind = registry.find(s.id);
    REQUIRE(kind != nullptr);
    CHECK(kind->manifest.plugin == plugin);
    CHECK_FALSE(kind->manifest.description.empty());
    CHECK(kind->manifest.ports.size() == s.ports.size());
    for (const std::string& p : s.ports) {
      INFO("port " << p);
      const PortSpec* spec = kind->manifest.port(p);
      REQUIRE(spec != nullptr);
      CHECK_FALSE(spec->description.empty());
    }
    CHECK(kind->manifest.params.size() == s.params.size());
    for (const std::string& name : s.params) {
      INFO("param " << name);
      auto it = std::find_if(kind->manifest.params.begin(), kind->manifest.params.end(),
                             [&](const ParamSpec& p) { return p.name == name; });
      REQUIRE(it != kind->manifest.params.end());
      CHECK_FALSE(it->description.empty());
      CHECK(it->min <= it->max);
    }
  }
}

}  // namespace libero::skills::test
