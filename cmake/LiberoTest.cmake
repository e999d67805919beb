# One Catch2 main shared by every test executable (Catch2 v2's main is slow to compile).
add_library(libero_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
target_link_libraries(libero_catch_main PUBLIC Catch2::Catch2)

# libero_add_test(NAME SOURCES... [LIBS libs...]): a Catch2 executable registered with CTest.
function(libero_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE libero_catch_main libero_warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    LIBERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LIBERO_PLUGIN_DIR="${LIBERO_PLUGIN_DIR}")
  add_test(NAME ${name} COMMAND ${name} --reporter compact --use-colour no)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()
