# calib: board detection and calibration (OpenCV's and the thesis's §2.2), the
# FOV circle; the camera model they produce is app/camera's. (The CPU board
# renderer the tests use is in tests/support.)
toolsight_app_module(NAME calib
  SOURCES
    board.cpp
    calibration.cpp
    fov_circle.cpp
    frame_source.cpp
    thesis_calibration.cpp
  PUBLIC toolsight_camera toolsight_core toolsight_opencv toolsight_frames)
target_sources(toolsight PRIVATE ../cli/calibrate.cpp)
