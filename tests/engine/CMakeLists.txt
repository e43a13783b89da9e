toolsight_test(NAME test_engine_cpu SOURCES test_camera.cpp test_overlay.cpp test_mesh_font.cpp
  LIBS toolsight_engine toolsight_opencv LABELS unit)
toolsight_test(NAME test_engine_render SOURCES test_render_numbers.cpp test_volume.cpp test_overlay_strokes.cpp
  test_volume_stream.cpp test_warm_up.cpp
  LIBS toolsight_engine toolsight_opencv LABELS render)
target_include_directories(test_engine_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
