# app/viewer: `toolsight view` — capture, tracking thread, surgeon and scan
# views, headless outputs, the session log (docs/VIEWER.md). The simulator
# source is registered by the binary (app/src/cli/view_sim_source.cpp).
add_library(toolsight_viewer STATIC
  event_log.cpp
  stage_stats.cpp
  interaction_layer.cpp
  scan_library.cpp
  surgeon_overlay.cpp
  video_output.cpp
  overlay_video.cpp
  viewer_config.cpp
  viewer_session.cpp
  session_recorder.cpp
  replay_source.cpp
  viewer_source.cpp)
target_include_directories(toolsight_viewer PUBLIC ${PROJECT_SOURCE_DIR}/app/include)
target_link_libraries(toolsight_viewer
  PUBLIC toolsight_camera toolsight_frames toolsight_input toolsight_interaction toolsight_tracked toolsight_vision toolsight_render toolsight_scanview
         toolsight_engine toolsight_scans toolsight_core
  PRIVATE toolsight_toml toolsight_warnings glfw)
target_sources(toolsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/view.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../cli/view_sim_source.cpp)
target_link_libraries(toolsight PRIVATE toolsight_viewer)
