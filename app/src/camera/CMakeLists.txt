# app/camera: the one camera model (pinhole + OpenCV's distortion set + the
# scope's FOV circle), its --calibration file loader and saver.
# engine_intrinsics.hpp (header-only) adapts it to the engine's gfx::Intrinsics.
toolsight_app_module(NAME camera
  SOURCES camera_model.cpp camera_file.cpp
  PUBLIC toolsight_core toolsight_opencv Eigen3::Eigen)
