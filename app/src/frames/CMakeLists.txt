# app/frames: one interface for every source of endoscope frames (video file,
# image directory, camera, GStreamer; the simulator implements it in app/sim).
add_library(toolsight_frames STATIC paths.cpp image_directory_source.cpp capture_source.cpp open_source.cpp
  recording_source.cpp lossless_video.cpp)
target_include_directories(toolsight_frames PUBLIC ${PROJECT_SOURCE_DIR}/app/include)
target_link_libraries(toolsight_frames PUBLIC toolsight_core toolsight_opencv PRIVATE toolsight_warnings)
