# Plugin `motion`: walking, turning, head and safety skills (docs/skills.md).
file(GLOB MOTION_SKILL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB MOTION_SKILL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
libero_add_skill_plugin(motion SOURCES ${MOTION_SKILL_SOURCES} TESTS ${MOTION_SKILL_TESTS})
