# Tests of app/viewer: the configuration and statistics in-process (unit), the
# whole `toolsight view` through the binary (render: lavapipe, validation on).
toolsight_test(NAME test_viewer_config SOURCES test_viewer_config.cpp LIBS toolsight_viewer)
toolsight_test(NAME test_examples SOURCES test_examples.cpp LIBS toolsight_scene toolsight_camera toolsight_vision toolsight_sim)
toolsight_test(NAME test_viewer_cli SOURCES test_viewer_cli.cpp LIBS toolsight_viewer nlohmann_json::nlohmann_json LABELS render)
target_compile_definitions(test_viewer_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_viewer_cli toolsight)
toolsight_test(NAME test_viewer_faults SOURCES test_viewer_faults.cpp LIBS toolsight_viewer util LABELS render)
toolsight_test(NAME test_recording SOURCES test_recording.cpp LIBS toolsight_viewer)
toolsight_test(NAME test_session_report SOURCES test_session_report.cpp LIBS toolsight_report)
toolsight_test(NAME test_viewer_replay SOURCES test_viewer_replay.cpp LIBS toolsight_viewer nlohmann_json::nlohmann_json LABELS render)
target_compile_definitions(test_viewer_replay PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_viewer_replay toolsight)
toolsight_test(NAME test_scan_library SOURCES test_scan_library.cpp LIBS toolsight_viewer)
toolsight_test(NAME test_tool_markers SOURCES test_tool_markers.cpp LIBS toolsight_viewer)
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
