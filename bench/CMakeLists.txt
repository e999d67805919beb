# Google Benchmark executables, one per file: bench_<name>. Each counts its heap allocations
# with the project's counter (tests/support/heap_count.hpp).

file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bench_${name} PRIVATE libero::engine libero_warnings libero_heap_count benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE LIBERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
if(TARGET bench_sim2d AND TARGET libero_sim2d_core)
  target_link_libraries(bench_sim2d PRIVATE libero_sim2d_core)
endif()
if(TARGET bench_positioning AND TARGET libero_positioning_skills)
  target_link_libraries(bench_positioning PRIVATE libero_positioning_skills)
endif()
if(TARGET bench_tree)
  target_link_libraries(bench_tree PRIVATE pugixml::pugixml)  # the reader's baseline
endif()
