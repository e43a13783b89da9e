add_library(toolsight_calib_testdata STATIC synthetic_views.cpp)
target_link_libraries(toolsight_calib_testdata PUBLIC toolsight_calib toolsight_testsupport GTest::gtest PRIVATE toolsight_warnings)
target_compile_definitions(toolsight_calib_testdata PRIVATE TOOLSIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Calibration on CPU-rendered boards, the thesis's method, the frame source,
# `toolsight calibrate` through the binary, and the markup pre-check in front
# of both --calibration readers (issue 14 §3). One executable (label unit).
toolsight_test(NAME test_calib
  SOURCES test_calibration.cpp test_board_renderer.cpp test_thesis_calibration.cpp test_frame_source.cpp
          test_calibrate_cli.cpp test_calibration_precheck.cpp
  LIBS toolsight_calib_testdata toolsight_vision LABELS unit)
target_compile_definitions(test_calib PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_calib toolsight)
# Calibration on boards rendered by the engine simulator (app/sim props): the
# OpenCV boards, the thesis's calibration, and `toolsight calibrate --method
# thesis` on them (label render).
add_library(toolsight_calib_simboards STATIC sim_boards.cpp)
target_link_libraries(toolsight_calib_simboards PUBLIC toolsight_calib_testdata toolsight_sim PRIVATE toolsight_warnings)
toolsight_test(NAME test_calib_sim SOURCES test_calib_sim.cpp test_thesis_sim.cpp
  LIBS toolsight_calib_simboards LABELS render)
target_include_directories(test_calib_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_calib_sim PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_calib_sim toolsight)
