// A test library without the entry point (its only export has a misspelt name).
#include <libero/plugin.hpp>

extern "C" LIBERO_PLUGIN_EXPORT int libero_plugn(void) { return 0; }
