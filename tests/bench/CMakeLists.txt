# toolsight-bench: Google Benchmark programs (medians; baselines in the same binary; not part of ctest).
# Build with the release preset when measuring.
find_package(benchmark REQUIRED)
add_executable(toolsight-bench bench_render.cpp bench_tracking.cpp)
target_link_libraries(toolsight-bench PRIVATE toolsight_app benchmark::benchmark benchmark::benchmark_main toolsight_warnings)
target_compile_definitions(toolsight-bench PRIVATE TOOLSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
