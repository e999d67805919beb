# Google Benchmark executables, one per file: bench_<name>.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  target_link_libraries(bench_${name} PRIVATE libero::engine libero_warnings benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE LIBERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
