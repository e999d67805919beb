// The `motion` plugin: libero_motion.so.
#include <libero/plugin.hpp>

#include "src/motion_skills.hpp"

LIBERO_PLUGIN("motion", libero::skills::registerMotionSkills)
