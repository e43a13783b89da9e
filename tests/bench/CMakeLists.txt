# toolsight-bench: Google Benchmark programs (medians; baselines in the same binary).
if(NOT TOOLSIGHT_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(toolsight-bench bench_scans.cpp)
target_link_libraries(toolsight-bench PRIVATE toolsight_scans toolsight_gdcm benchmark::benchmark_main toolsight_warnings)
