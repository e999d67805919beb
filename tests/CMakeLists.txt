# Engine unit tests: one executable per engine part (tests/<part>/*.cpp), so a failure names
# the part and each executable stays quick to build.
file(GLOB parts CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(part ${parts})
  if(IS_DIRECTORY ${part})
    get_filename_component(name ${part} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${part}/*.cpp)
    if(sources)
      libero_add_test(test_${name} ${sources} ${PROJECT_SOURCE_DIR}/tests/support/fixtures.cpp LIBS libero::engine)
      target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${PROJECT_SOURCE_DIR}/tests)
    endif()
  endif()
endforeach()
# The blackboard's copies without allocation are checked with the heap counter.
target_link_libraries(test_load PRIVATE libero_heap_count)
# The 0-allocation rule of composition is checked with the heap counter.
if(TARGET test_params)
  target_link_libraries(test_params PRIVATE libero_heap_count)
  # The desperate-defender test plays the shipped defender (its skills' plugins) on sim2d.
  if(TARGET libero_sim2d_core)
    target_link_libraries(test_params PRIVATE libero_sim2d_core)
    add_dependencies(test_params positioning motion ball conditions)
  endif()
endif()
# Team play runs on the sim2d core.
if(TARGET test_team AND TARGET libero_sim2d_core)
  target_link_libraries(test_team PRIVATE libero_sim2d_core)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tactics/CMakeLists.txt)
  add_subdirectory(tactics)
endif()
# Plugin libraries used by test_plugin (built into a test-only folder).
add_subdirectory(plugins)
# The installed package builds an out-of-tree plugin.
add_subdirectory(install)
add_subdirectory(strategy)
# `libero params --explain ROLE`: the shipped defender with the shipped tactics, desperate by the
# world file: every parameter's layers, the tuners in merge order, the override and the winner.
set(LIBERO_PARAMS_CLI $<TARGET_FILE:libero> params --explain ${PROJECT_SOURCE_DIR}/roles/defender.yaml
    --tactics ${PROJECT_SOURCE_DIR}/roles/tactics.yaml)
add_test(NAME cli_params_explain_role COMMAND ${LIBERO_PARAMS_CLI}
         --world ${CMAKE_CURRENT_SOURCE_DIR}/unit/params/desperate_world.yaml --set defender.distance=1.5)
set_tests_properties(cli_params_explain_role PROPERTIES ENVIRONMENT "LIBERO_PLUGIN_PATH=${LIBERO_PLUGIN_DIR}"
  PASS_REGULAR_EXPRESSION "flags: isDesperate=true, isProtectingLead=false, isCounterOpportunity=false.*defender\\.line_x  \\(double in \\[-4\\.5, 4\\.5\\] m\\)\n  default   -2\n  role      -\n  tuner     CounterAttack    max 0                  prio 5    \\(inactive\\)\n  tuner     ProtectLead      min -3\\.5               prio 10   \\(inactive\\)\n  tuner     LineDefense      override 1\\.5           prio 10   -> 1\\.5\n  override  -\n  = 1\\.5  \\(LineDefense\\).*walk\\.max_speed .*  tuner     Pressing         max 0\\.5                prio 5    -> 0\\.5\n.*  = 0\\.5  \\(Pressing\\).*defender\\.distance  \\(double in \\[0\\.2, 4\\.5\\] m\\)\n  default   1\n  role      -\n  override  1\\.5\n  = 1\\.5  \\(override\\)")
# Without a world the team is not desperate; a pinned flag makes it so.
add_test(NAME cli_params_explain_role_flag COMMAND ${LIBERO_PARAMS_CLI} --flag isDesperate=true)
set_tests_properties(cli_params_explain_role_flag PROPERTIES ENVIRONMENT "LIBERO_PLUGIN_PATH=${LIBERO_PLUGIN_DIR}"
  PASS_REGULAR_EXPRESSION "flags: isDesperate=true.*striker\\.shoot_distance .*  = 4  \\(Finishing\\)")
# Bad command-line input is an error naming the option, with did-you-mean, and exit status 1.
add_test(NAME cli_params_explain_role_errors COMMAND ${LIBERO_PARAMS_CLI} --flag isDesprate=true
         --set defender.line=0)
set_tests_properties(cli_params_explain_role_errors PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_params_explain_role_error_text COMMAND ${LIBERO_PARAMS_CLI} --flag isDesprate=true
         --set defender.line=0)
set_tests_properties(cli_params_explain_role_error_text PROPERTIES
  ENVIRONMENT "LIBERO_PLUGIN_PATH=${LIBERO_PLUGIN_DIR}"
  PASS_REGULAR_EXPRESSION "unknown flag 'isDesprate' \\(did you mean 'isDesperate'\\?\\).*unknown parameter 'defender\\.line' \\(did you mean 'defender\\.line_x'\\?\\)")
# A Lua skill on the plugin path is a skill like a plugin's: listed, and usable in a tree.
add_test(NAME cli_lua_skill_on_plugin_path COMMAND $<TARGET_FILE:libero> plugins)
set_tests_properties(cli_lua_skill_on_plugin_path PROPERTIES
  ENVIRONMENT "LIBERO_PLUGIN_PATH=${LIBERO_PLUGIN_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/plugins/lua"
  PASS_REGULAR_EXPRESSION "TurnInPlace  \\(Action[^\n]*\n[^\n]*Turns on the spot")
add_test(NAME cli_lua_skill_in_a_tree
         COMMAND $<TARGET_FILE:libero> tick ${CMAKE_CURRENT_SOURCE_DIR}/plugins/lua/turn_tree.xml --ticks 7)
set_tests_properties(cli_lua_skill_in_a_tree PROPERTIES
  ENVIRONMENT "LIBERO_PLUGIN_PATH=${LIBERO_PLUGIN_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/plugins/lua"
  PASS_REGULAR_EXPRESSION "tick 5 [^\n]*RUNNING  TurnTest/TurnInPlace\ntick 6 [^\n]*SUCCESS")
