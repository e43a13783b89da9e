# calib: the camera model every --calibration reads, board detection and
# calibration (OpenCV's and the thesis's §2.2), the FOV circle, and a CPU board
# renderer for tests and the simulator.
target_sources(toolsight_app PRIVATE
  atomic_file.cpp
  board.cpp
  board_renderer.cpp
  calibration.cpp
  camera_model.cpp
  fov_circle.cpp
  frame_source.cpp
  thesis_calibration.cpp)
target_sources(toolsight PRIVATE ../cli/calibrate.cpp)
# The board renderer generates the test suites' images (millions of samples per
# frame); unoptimised it makes the Debug test run several times slower.
set_source_files_properties(board_renderer.cpp TARGET_DIRECTORY toolsight_app PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>")
