# One folder per skill plugin library; each has its own CMakeLists.txt and tests.
# `common` comes first: it defines libero_add_skill_plugin() and the shared helpers.
add_subdirectory(common)
file(GLOB children CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt AND NOT child STREQUAL "${CMAKE_CURRENT_SOURCE_DIR}/common")
    add_subdirectory(${child})
  endif()
endforeach()
