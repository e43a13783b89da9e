# Tests of app/viewer: the configuration and statistics in-process (unit), the
# whole `toolsight view` through the binary (render: lavapipe, validation on).
# test_viewer (unit): the configuration, the examples, recordings, the session
# report, the scan library and the tool markers, in-process.
toolsight_test(NAME test_viewer
  SOURCES test_viewer_config.cpp test_examples.cpp test_recording.cpp test_session_report.cpp
          test_scan_library.cpp test_tool_markers.cpp
  LIBS toolsight_viewer toolsight_report toolsight_scene toolsight_camera toolsight_vision toolsight_sim)
# test_viewer_render (render): `toolsight view` through the binary, its faults
# (pseudo-terminal switch) and replays.
toolsight_test(NAME test_viewer_render SOURCES test_viewer_cli.cpp test_viewer_faults.cpp test_viewer_replay.cpp
  LIBS toolsight_viewer nlohmann_json::nlohmann_json util LABELS render)
target_compile_definitions(test_viewer_render PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_viewer_render toolsight)
# The cube carries the scan (issue 12 §3): the volume's model matrix follows the cube; pixels and a golden frame.
toolsight_test(NAME test_volume_in_cube SOURCES test_volume_in_cube.cpp ${PROJECT_SOURCE_DIR}/tests/render/golden_compare.cpp
  LIBS toolsight_interaction toolsight_render toolsight_engine nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO LABELS render)
target_include_directories(test_volume_in_cube PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/render
  ${PROJECT_SOURCE_DIR}/tests/interaction/cube)
toolsight_test(NAME test_viewer_goldens SOURCES test_viewer_goldens.cpp ${PROJECT_SOURCE_DIR}/tests/render/golden_compare.cpp
  LIBS toolsight_core toolsight_opencv nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO LABELS render)
target_include_directories(test_viewer_goldens PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(test_viewer_goldens PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_viewer_goldens toolsight)
