#pragma once
// The plugin ABI: what a skill or platform plugin library exports so that the engine can load it
// (docs/plugins.md). A plugin author writes, after the skills:
//
//   void registerBallSkills(libero::Registry& r) {
//   r.addSkill<ApproachBall>(approachBallManifest()); } LIBERO_PLUGIN("ball", registerBallSkills)
//
// and builds the library with `libero_add_plugin(ball ...)` (cmake/LiberoPlugin.cmake).
#include <libero/platform.hpp>
#include <libero/registry.hpp>
#include <libero/version.hpp>

#include <memory>

// The plugin ABI version. Bump it whenever a plugin built against the old headers could
// misbehave with the new engine: a change of this descriptor after its stable header, of the
// layout or virtual functions of a public class a plugin derives from or passes across
// (Behavior, Skill, SyncSkill, NodeConfig, Input/Output/Param, NodeManifest, PortSpec, ParamSpec,
// Registry, Platform, PlatformConfig, WorldModel, MotionCommand, TickContext, Blackboard), of an
// inline function's meaning, or of the signature of a function a plugin calls. Additions that
// leave every existing layout and signature as it was (a new free function, a new class) do not
// need a bump. The loader refuses a plugin whose ABI differs, before it calls any of its code.
#define LIBERO_PLUGIN_ABI 4

// Marks the entry point visible: plugins are built with hidden visibility.
#define LIBERO_PLUGIN_EXPORT __attribute__((visibility("default")))

// The name of the one C entry point every plugin exports.
#define LIBERO_PLUGIN_ENTRY_NAME "libero_plugin"

extern "C" {

// Plain data returned by a plugin's entry point. The first three fields are the stable header:
// they keep their type and position in every ABI version, so the loader can read them from any
// plugin and refuse a mismatch before anything else crosses the boundary. The rest is only
// touched after the ABI check.
struct LiberoPluginDescriptor {
  // Stable header.
  int abi;                    // LIBERO_PLUGIN_ABI the plugin was compiled with
  const char* liberoVersion;  // LIBERO_VERSION_STRING the plugin was compiled with
  const char* name;           // the plugin's name: "ball" for libero_ball.so
  // ABI-versioned part.
  // Adds the plugin's skills to the registry (may be null for a platform-only plugin). Each
  // manifest's `plugin` field is set by the loader; the plugin need not fill it.
  void (*registerSkills)(libero::Registry& registry);
  // Builds a platform (null for a skill-only plugin). The caller owns the result and deletes it
  // through Platform's virtual destructor. May throw std::exception for a bad configuration.
  libero::Platform* (*createPlatform)(const libero::PlatformConfig& config);
};

// The entry point's type.
typedef const LiberoPluginDescriptor* (*LiberoPluginEntry)(void);

}  // extern "C"

namespace libero::plugin_detail {
// Adapts a factory returning std::unique_ptr<Platform> (what an author writes) to the
// descriptor's raw-pointer function.
template <auto Factory>
libero::Platform* createPlatform(const libero::PlatformConfig& config) {
  return std::unique_ptr<libero::Platform>(Factory(config)).release();
}
}  // namespace libero::plugin_detail

// The general form: a plugin with skills, a platform, or both (pass nullptr for what it lacks).
#define LIBERO_PLUGIN_DESCRIPTOR(pluginName, registerFn, createFn)                           \
  extern "C" LIBERO_PLUGIN_EXPORT const LiberoPluginDescriptor* libero_plugin(void) {        \
    static const LiberoPluginDescriptor descriptor{LIBERO_PLUGIN_ABI, LIBERO_VERSION_STRING, \
                                                   pluginName, registerFn, createFn};        \
    return &descriptor;                                                                      \
  }

// A skill plugin: LIBERO_PLUGIN("ball", registerBallSkills) with
// `void registerBallSkills(libero::Registry&)`.
#define LIBERO_PLUGIN(pluginName, registerFn) \
  LIBERO_PLUGIN_DESCRIPTOR(pluginName, &registerFn, nullptr)

// A platform plugin: LIBERO_PLATFORM_PLUGIN("sim2d", makeSim2d) with
// `std::unique_ptr<libero::Platform> makeSim2d(const libero::PlatformConfig&)`.
#define LIBERO_PLATFORM_PLUGIN(pluginName, factoryFn) \
  LIBERO_PLUGIN_DESCRIPTOR(pluginName, nullptr, &libero::plugin_detail::createPlatform<&factoryFn>)

// A platform plugin that also brings skills of its own.
#define LIBERO_PLATFORM_PLUGIN_WITH_SKILLS(pluginName, factoryFn, registerFn) \
  LIBERO_PLUGIN_DESCRIPTOR(pluginName, &registerFn,                           \
                           &libero::plugin_detail::createPlatform<&factoryFn>)
