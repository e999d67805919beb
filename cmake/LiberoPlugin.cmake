# libero_add_plugin(NAME SOURCES...): a skill or platform plugin library named libero_NAME.so,
# built into the plugin folder (${LIBERO_PLUGIN_DIR}), linked against the engine's public API
# only. Works in the Libero source tree and, after find_package(libero), in a team's own project
# (the folder then defaults to <build>/plugins; point LIBERO_PLUGIN_PATH at it).
if(NOT DEFINED LIBERO_PLUGIN_DIR)
  set(LIBERO_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
endif()
function(libero_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE libero::engine)
  target_compile_features(${name} PRIVATE cxx_std_20)  # the public headers are C++20
  if(TARGET libero_warnings)  # the Libero tree's warning set; absent in an installed package
    target_link_libraries(${name} PRIVATE libero_warnings)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX "libero_"
    LIBRARY_OUTPUT_DIRECTORY ${LIBERO_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden)
  include(GNUInstallDirs)
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/libero/plugins)
endfunction()
