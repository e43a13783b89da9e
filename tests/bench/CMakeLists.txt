# toolsight-bench: Google Benchmark programs (medians; baselines in the same binary; not part of ctest).
# Build with the release preset when measuring. Every bench_*.cpp here joins the one binary
# (bench_main.cpp: the main, under the product's heap policy).
if(NOT TOOLSIGHT_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(toolsight-bench ${bench_sources})
target_link_libraries(toolsight-bench PRIVATE toolsight_app toolsight_testsupport toolsight_scans toolsight_gdcm
  benchmark::benchmark toolsight_warnings)
target_compile_definitions(toolsight-bench PRIVATE TOOLSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The renderer's benchmarks alone (engine only, no app): quick to build when measuring the composite.
add_executable(toolsight-bench-render bench_render.cpp bench_main.cpp)
target_link_libraries(toolsight-bench-render PRIVATE toolsight_engine toolsight_core toolsight_opencv benchmark::benchmark
  toolsight_warnings)
