find_package(benchmark REQUIRED)
# Every Bench/*.cpp is one Google Benchmark program bench_<name> (lower case).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(TOLOWER ${stem} lower)
  add_executable(bench_${lower} ${source})
  target_link_libraries(bench_${lower} PRIVATE cuefusion_all benchmark::benchmark)
endforeach()
