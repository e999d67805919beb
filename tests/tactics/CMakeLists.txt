# Every scenario file here is one CTest test (label "tactics"): `libero test FILE`.
file(GLOB LIBERO_TACTIC_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(scenario ${LIBERO_TACTIC_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME tactics.${name} COMMAND $<TARGET_FILE:libero> test ${scenario})
  set_tests_properties(tactics.${name} PROPERTIES LABELS tactics
                       ENVIRONMENT "LIBERO_PLUGIN_PATH=${LIBERO_PLUGIN_DIR}")
endforeach()
# The scenario unit tests run sim2d micro-matches too.
if(TARGET test_testing)
  target_link_libraries(test_testing PRIVATE libero_scenario_sim2d)
  target_compile_definitions(test_testing PRIVATE LIBERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
