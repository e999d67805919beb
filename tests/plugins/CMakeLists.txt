# Plugin libraries for the loader tests, built into a test-only folder (never the real plugin
# folder): a good skill plugin, a platform plugin, and one of each kind the loader must refuse.
set(LIBERO_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test-plugins)

function(libero_add_test_plugin name)
  add_library(test_plugin_${name} MODULE ${ARGN})
  target_link_libraries(test_plugin_${name} PRIVATE libero::engine libero_warnings)
  set_target_properties(test_plugin_${name} PROPERTIES
    OUTPUT_NAME ${name} PREFIX "libero_" LIBRARY_OUTPUT_DIRECTORY ${LIBERO_TEST_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden)
  if(TARGET test_plugin)
    add_dependencies(test_plugin test_plugin_${name})
  endif()
endfunction()

libero_add_test_plugin(counter counter.cpp)          # good: TestCounter, TestAt
libero_add_test_plugin(rival rival.cpp)              # registers TestCounter too
libero_add_test_plugin(oldabi oldabi.cpp)            # descriptor with another ABI number
libero_add_test_plugin(noentry noentry.cpp)          # no libero_plugin symbol
libero_add_test_plugin(thrower thrower.cpp)          # its registration throws
libero_add_test_plugin(toyplatform toyplatform.cpp)  # a platform plugin
# Not a library at all, but named like one.
file(WRITE ${LIBERO_TEST_PLUGIN_DIR}/libero_junk.so "this is not a shared library\n")

if(TARGET test_plugin)
  target_compile_definitions(test_plugin PRIVATE LIBERO_TEST_PLUGIN_DIR="${LIBERO_TEST_PLUGIN_DIR}")
  target_link_libraries(test_plugin PRIVATE pugixml::pugixml)
endif()

# `libero plugins` lists the test plugins' skills with their ports and parameters (it exits 1
# because the folder also holds refused plugins; the regular expressions decide).
add_test(NAME cli_plugins_listing COMMAND ${CMAKE_COMMAND} -E env LIBERO_PLUGIN_PATH=${LIBERO_TEST_PLUGIN_DIR}
  $<TARGET_FILE:libero> plugins)
set_tests_properties(cli_plugins_listing PROPERTIES
  PASS_REGULAR_EXPRESSION "TestCounter  \\(Action, counter\\).*input   target  int  default 3        ticks until success.*test\\.step  double  default 1  range \\[0, 10\\]  added to the count each tick"
  FAIL_REGULAR_EXPRESSION "libero_rival\\.so  ")
