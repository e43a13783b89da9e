# toolsight-bench: Google Benchmark programs (not part of ctest pass/fail).
# Build with the release preset when measuring: cmake --workflow / --preset release.
find_package(benchmark REQUIRED)
add_executable(toolsight-bench bench_render.cpp)
target_link_libraries(toolsight-bench PRIVATE toolsight_app benchmark::benchmark benchmark::benchmark_main toolsight_warnings)
target_compile_definitions(toolsight-bench PRIVATE TOOLSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
