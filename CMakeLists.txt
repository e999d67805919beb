cmake_minimum_required(VERSION 3.25)
project(libero VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIBERO_WERROR "Treat warnings as errors" OFF)
option(LIBERO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIBERO_BUILD_TESTS "Build the unit and scenario tests" ON)
option(LIBERO_BUILD_BENCH "Build the benchmarks" ON)

# Every target of the project gets the same warnings; CI turns them into errors.
add_library(libero_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives on std::string concatenation (GCC bug 105329).
target_compile_options(libero_warnings INTERFACE -Wall -Wextra -Wno-restrict $<$<BOOL:${LIBERO_WERROR}>:-Werror>)
if(LIBERO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Plugins land in one folder of the build tree; the loader searches it by default.
set(LIBERO_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/LiberoPlugin.cmake)

if(LIBERO_BUILD_TESTS)
  enable_testing()
  include(cmake/LiberoTest.cmake)
endif()

# The heap-allocation counter shared by tests and benchmarks (tests/support/heap_count.hpp). An
# object library, not a static one: the replaced operator new must always be linked in.
if(LIBERO_BUILD_TESTS OR LIBERO_BUILD_BENCH)
  add_library(libero_heap_count OBJECT tests/support/heap_count.cpp)
  target_include_directories(libero_heap_count PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(libero_heap_count PRIVATE libero_warnings)
endif()

add_subdirectory(engine)
add_subdirectory(skills)
add_subdirectory(platforms)
if(LIBERO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LIBERO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
