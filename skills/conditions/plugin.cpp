// The `conditions` plugin: libero_conditions.so.
#include <libero/plugin.hpp>

#include "src/condition_skills.hpp"

LIBERO_PLUGIN("conditions", libero::skills::registerConditionSkills)
