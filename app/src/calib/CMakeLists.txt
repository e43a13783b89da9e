# calib: the camera model every --calibration reads, board detection and
# calibration (OpenCV's and the thesis's §2.2), the FOV circle. (The CPU board
# renderer the tests use is in tests/support.)
toolsight_app_module(NAME calib
  SOURCES
    board.cpp
    calibration.cpp
    camera_model.cpp
    fov_circle.cpp
    frame_source.cpp
    thesis_calibration.cpp
  PUBLIC toolsight_core toolsight_opencv toolsight_frames)
target_sources(toolsight PRIVATE ../cli/calibrate.cpp)
