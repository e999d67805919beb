# Shared, header-only geometry and controllers of the soccer skill plugins (motion, ball,
# conditions), and the sim2d test harness their tests use. Not a plugin itself.
add_library(libero_skills_common INTERFACE)
target_include_directories(libero_skills_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(LIBERO_BUILD_TESTS)
  add_library(libero_skills_testing STATIC testing/skill_harness.cpp)
  target_include_directories(libero_skills_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing)
  target_link_libraries(libero_skills_testing PUBLIC libero::engine libero_sim2d_core
                        libero_skills_common PRIVATE libero_warnings)
endif()

# Builds the skills of one plugin folder into a static library (used by the plugin and by its
# tests) and the plugin libero_<name>.so from it.
function(libero_add_skill_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;TESTS" ${ARGN})
  add_library(libero_skills_${name} STATIC ${P_SOURCES})
  set_target_properties(libero_skills_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden)
  target_include_directories(libero_skills_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(libero_skills_${name} PUBLIC libero::engine libero_skills_common
                        PRIVATE libero_warnings)
  libero_add_plugin(${name} ${CMAKE_CURRENT_SOURCE_DIR}/plugin.cpp)
  target_link_libraries(${name} PRIVATE libero_skills_${name})
  if(LIBERO_BUILD_TESTS AND P_TESTS)
    libero_add_test(test_skills_${name} ${P_TESTS} LIBS libero_skills_${name} libero_skills_testing)
    add_dependencies(test_skills_${name} ${name})
  endif()
endfunction()
