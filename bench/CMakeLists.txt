# Google Benchmark executables, one per file: bench_<name>. Files in support/ are shared by all
# of them (the glob is not recursive, so they are not benchmarks themselves).
# An object library, not a static one: the replaced operator new must always be linked in.
add_library(libero_bench_support OBJECT support/alloc_counter.cpp)
target_link_libraries(libero_bench_support PRIVATE libero_warnings)

file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src} $<TARGET_OBJECTS:libero_bench_support>)
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bench_${name} PRIVATE libero::engine libero_warnings benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE LIBERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
if(TARGET bench_sim2d AND TARGET libero_sim2d_core)
  target_link_libraries(bench_sim2d PRIVATE libero_sim2d_core)
endif()
if(TARGET bench_positioning AND TARGET libero_positioning_skills)
  target_link_libraries(bench_positioning PRIVATE libero_positioning_skills)
endif()
