# Plugin `conditions`: synchronous conditions on the world model (docs/skills.md).
file(GLOB CONDITION_SKILL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB CONDITION_SKILL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
libero_add_skill_plugin(conditions SOURCES ${CONDITION_SKILL_SOURCES} TESTS ${CONDITION_SKILL_TESTS})
