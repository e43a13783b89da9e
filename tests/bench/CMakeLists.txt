# toolsight-bench: Google Benchmark programs (medians; baselines in the same binary).
find_package(benchmark REQUIRED)
add_executable(toolsight-bench bench_tracking.cpp)
target_link_libraries(toolsight-bench PRIVATE toolsight_app benchmark::benchmark_main toolsight_warnings)
