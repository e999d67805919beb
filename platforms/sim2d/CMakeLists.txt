# sim2d: the embedded deterministic 2D soccer simulator (see docs/sim2d.md).
# The core is a static library with position-independent code so that the sim2d platform
# plugin can link it. It uses only the engine's headers (types, motion), not the engine.
file(GLOB SIM2D_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(libero_sim2d_core STATIC ${SIM2D_CORE_SOURCES})
set_target_properties(libero_sim2d_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(libero_sim2d_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/engine/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(libero_sim2d_core
  PUBLIC Eigen3::Eigen yaml-cpp::yaml-cpp
  PRIVATE libero_warnings)

if(LIBERO_BUILD_TESTS)
  file(GLOB SIM2D_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  if(SIM2D_TEST_SOURCES)
    libero_add_test(test_sim2d ${SIM2D_TEST_SOURCES} LIBS libero_sim2d_core libero_heap_count)
  endif()
endif()

# The platform plugin (libero_sim2d.so in the plugin folder).
libero_add_plugin(sim2d ${CMAKE_CURRENT_SOURCE_DIR}/plugin/sim2d_platform.cpp)
target_link_libraries(sim2d PRIVATE libero_sim2d_core)
