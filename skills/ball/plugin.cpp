// The `ball` plugin: libero_ball.so.
#include <libero/plugin.hpp>

#include "src/ball_skills.hpp"

LIBERO_PLUGIN("ball", libero::skills::registerBallSkills)
