// A test plugin built for another plugin ABI: its descriptor is written by hand with an ABI
// number this libero does not have. The loader must refuse it without calling registerSkills.
#include <libero/plugin.hpp>

#include <cstdlib>

namespace {
void mustNotBeCalled(libero::Registry&) { std::abort(); }
}  // namespace

extern "C" LIBERO_PLUGIN_EXPORT const LiberoPluginDescriptor* libero_plugin(void) {
  static const LiberoPluginDescriptor descriptor{LIBERO_PLUGIN_ABI + 1, "9.9.9", "oldabi",
                                                 &mustNotBeCalled, nullptr};
  return &descriptor;
}
