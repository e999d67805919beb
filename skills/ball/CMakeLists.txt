# Plugin `ball`: approaching, aligning, kicking, dribbling and clearing (docs/skills.md).
file(GLOB BALL_SKILL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB BALL_SKILL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
libero_add_skill_plugin(ball SOURCES ${BALL_SKILL_SOURCES} TESTS ${BALL_SKILL_TESTS})
