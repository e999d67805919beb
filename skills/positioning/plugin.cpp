// The `positioning` skill plugin (libero_positioning.so): skills in docs/positioning.md.
#include <libero/plugin.hpp>

#include "skill_support.hpp"

LIBERO_PLUGIN("positioning", libero::positioning::registerPositioningSkills)
