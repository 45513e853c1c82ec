find_package(benchmark REQUIRED)
# Every Bench/*.cpp is one Google Benchmark program bench_<name> (lower case). They are not
# part of the default build (make test does not need them); `make bench` builds and runs them.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_target(benchmarks)
foreach(source ${bench_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(TOLOWER ${stem} lower)
  add_executable(bench_${lower} EXCLUDE_FROM_ALL ${source})
  target_link_libraries(bench_${lower} PRIVATE cuefusion_all benchmark::benchmark)
  add_dependencies(benchmarks bench_${lower})
endforeach()
