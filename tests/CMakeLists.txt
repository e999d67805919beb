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
# The 0-allocation rule of composition is checked with the heap counter.
if(TARGET test_params)
  target_link_libraries(test_params PRIVATE libero_heap_count)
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
