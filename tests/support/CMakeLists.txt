# toolsight_testsupport: code only the tests and benchmarks use, kept out of
# the product libraries: the analytic endoscope (a CPU ray-caster with exact
# ground truth for tracking tests) and the CPU board renderer (calibration
# images with exact distortion). The header-only helpers here (cli_run.hpp,
# vulkan_fixture.hpp, xvfb.hpp) come with its include directory.
add_library(toolsight_testsupport STATIC analytic_endoscope.cpp board_renderer.cpp)
target_include_directories(toolsight_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(toolsight_testsupport
  PUBLIC toolsight_vision toolsight_calib toolsight_core toolsight_opencv Eigen3::Eigen
  PRIVATE toolsight_warnings)
# The board renderer generates the test suites' images (millions of samples per
# frame); unoptimised it makes the Debug test run several times slower.
set_source_files_properties(board_renderer.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>")
# toolsight_test_main: the tests' main (GoogleTest under the product's heap policy).
add_library(toolsight_test_main STATIC test_main.cpp)
target_link_libraries(toolsight_test_main PUBLIC GTest::gtest PRIVATE toolsight_core toolsight_warnings)
# toolsight_keep_loaded (sanitizer builds): the dlclose that tools/test --asan
# preloads so LeakSanitizer can name the library of a leak (keep_libraries_loaded.cpp).
# Not instrumented: a preloaded library comes before the ASan runtime.
if(TOOLSIGHT_SANITIZE)
  add_library(toolsight_keep_loaded SHARED keep_libraries_loaded.cpp)
endif()
