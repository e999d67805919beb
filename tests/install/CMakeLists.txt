# The installed package is usable: an out-of-tree plugin builds with find_package(libero) and
# libero_add_plugin, and `libero plugins` loads it.
add_test(NAME install_out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DLIBERO=$<TARGET_FILE:libero>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_out_of_tree_plugin PROPERTIES TIMEOUT 300 LABELS install)
