# `cmake --install` puts the public headers, the engine library, the `libero` command, the
# plugins and a CMake package, so a team's robot program can find_package(libero).
include(CMakePackageConfigHelpers)
install(DIRECTORY engine/include/libero DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/libero/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/libero)
install(TARGETS libero_engine EXPORT liberoTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS libero RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT liberoTargets NAMESPACE libero:: FILE liberoTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libero)
configure_package_config_file(cmake/liberoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/liberoConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libero)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/liberoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/liberoConfig.cmake ${PROJECT_BINARY_DIR}/liberoConfigVersion.cmake
  cmake/LiberoPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/libero)
