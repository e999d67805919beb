# libero_add_plugin(NAME SOURCES...): a skill or platform plugin library, built into the
# build tree's plugin folder, linked against the engine's public API only.
function(libero_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE libero::engine libero_warnings)
  set_target_properties(${name} PROPERTIES
    PREFIX "libero_"
    LIBRARY_OUTPUT_DIRECTORY ${LIBERO_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden)
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/libero/plugins)
endfunction()
