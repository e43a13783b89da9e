add_library(toolsight_calib_testdata STATIC synthetic_views.cpp)
target_link_libraries(toolsight_calib_testdata PUBLIC toolsight_calib toolsight_testsupport GTest::gtest PRIVATE toolsight_warnings)
target_compile_definitions(toolsight_calib_testdata PRIVATE TOOLSIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")

toolsight_test(NAME test_calib SOURCES test_calibration.cpp
  LIBS toolsight_calib_testdata LABELS unit)
toolsight_test(NAME test_calib_renderer SOURCES test_board_renderer.cpp
  LIBS toolsight_calib_testdata LABELS unit)
toolsight_test(NAME test_calib_thesis SOURCES test_thesis_calibration.cpp
  LIBS toolsight_calib_testdata LABELS unit)
toolsight_test(NAME test_calib_frames SOURCES test_frame_source.cpp
  LIBS toolsight_calib_testdata LABELS unit)
toolsight_test(NAME test_calib_cli SOURCES test_calibrate_cli.cpp
  LIBS toolsight_calib_testdata LABELS unit)
target_compile_definitions(test_calib_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_calib_cli toolsight)
# Calibration on boards rendered by the engine simulator (app/sim props).
add_library(toolsight_calib_simboards STATIC sim_boards.cpp)
target_link_libraries(toolsight_calib_simboards PUBLIC toolsight_calib_testdata toolsight_sim PRIVATE toolsight_warnings)
toolsight_test(NAME test_calib_sim SOURCES test_calib_sim.cpp LIBS toolsight_calib_simboards LABELS render)
target_include_directories(test_calib_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The thesis's calibration on simulator images, and `toolsight calibrate --method thesis` on them.
toolsight_test(NAME test_calib_thesis_sim SOURCES test_thesis_sim.cpp LIBS toolsight_calib_simboards LABELS render)
target_include_directories(test_calib_thesis_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_calib_thesis_sim PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_calib_thesis_sim toolsight)
# The markup pre-check in front of both --calibration readers (issue 14 §3).
toolsight_test(NAME test_calib_precheck SOURCES test_calibration_precheck.cpp
  LIBS toolsight_calib toolsight_vision LABELS unit)
