# The runtime library: one shared library that plugins and embedding programs link against.
# Each src/ folder is one part of the map in docs/ (core, tree, fsm, bdi, load, ...).
file(GLOB_RECURSE LIBERO_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The scenario runner's sim2d physics links the simulator, which the engine must not depend on.
list(FILTER LIBERO_ENGINE_SOURCES EXCLUDE REGEX "src/testing/sim2d_physics\\.cpp$")
add_library(libero_engine SHARED ${LIBERO_ENGINE_SOURCES})
add_library(libero::engine ALIAS libero_engine)
set_target_properties(libero_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME libero VERSION ${PROJECT_VERSION} SOVERSION 0)
# libero/version.hpp is generated, so a plugin records the version it was built against.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in ${PROJECT_BINARY_DIR}/include/libero/version.hpp @ONLY)
target_include_directories(libero_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(libero_engine
  PUBLIC Eigen3::Eigen
  PRIVATE libero_warnings yaml-cpp::yaml-cpp pugixml::pugixml PkgConfig::LUA ${CMAKE_DL_LIBS})
target_compile_definitions(libero_engine PRIVATE
  LIBERO_VERSION="${PROJECT_VERSION}"
  LIBERO_DEFAULT_PLUGIN_DIR="${LIBERO_PLUGIN_DIR}"
  LIBERO_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/libero/plugins")

# sim2d physics for scenarios (`physics: sim2d`, docs/scenarios.md): for `libero test` and tests.
add_library(libero_scenario_sim2d STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/testing/sim2d_physics.cpp)
target_include_directories(libero_scenario_sim2d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(libero_scenario_sim2d PUBLIC libero::engine PRIVATE libero_sim2d_core libero_warnings)

# The `libero` command.
file(GLOB LIBERO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(libero ${LIBERO_CLI_SOURCES})
target_include_directories(libero PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(libero PRIVATE LIBERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(libero PRIVATE libero::engine libero_scenario_sim2d libero_warnings CLI11::CLI11 yaml-cpp::yaml-cpp ${OpenCV_LIBS})
