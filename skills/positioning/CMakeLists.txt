# The positioning skills (docs/positioning.md). The skills are a static library so that the
# plugin, the tests and the benchmark share one build of them.
add_library(libero_positioning_skills STATIC
  ball_filter.cpp field_utility.cpp team_ball_fusion.cpp
  goalkeeper_position.cpp defender_position.cpp utility_position.cpp select_pass_target.cpp
  team_ball.cpp time_to_ball.cpp register.cpp)
set_target_properties(libero_positioning_skills PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(libero_positioning_skills PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libero_positioning_skills PUBLIC libero::engine libero_skills_common PRIVATE libero_warnings)

libero_add_plugin(positioning plugin.cpp)
target_link_libraries(positioning PRIVATE libero_positioning_skills)

if(LIBERO_BUILD_TESTS)
  file(GLOB POSITIONING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  if(POSITIONING_TESTS)
    libero_add_test(test_skills_positioning ${POSITIONING_TESTS}
      ${PROJECT_SOURCE_DIR}/tests/support/fixtures.cpp
      LIBS libero_heap_count libero_positioning_skills libero::engine libero_sim2d_core)
    target_include_directories(test_skills_positioning PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    add_dependencies(test_skills_positioning positioning)  # the plugin-loading test
  endif()
endif()
