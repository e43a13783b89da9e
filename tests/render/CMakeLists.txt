# Render suite (label `render`): Vulkan off-screen on lavapipe with validation.

# Golden frames. The scene list is read at run time; the glob only makes a new
# or changed scene file rebuild the test so that CTest discovers its case.
file(GLOB golden_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scenes/*.json)
toolsight_test(NAME test_golden SOURCES test_golden.cpp golden_compare.cpp
  LIBS toolsight_render nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO LABELS render)
target_include_directories(test_golden PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
set_source_files_properties(test_golden.cpp PROPERTIES OBJECT_DEPENDS "${golden_scenes}")

# The `toolsight render` command line: exit status, error line, output file.
toolsight_test(NAME test_render_cli SOURCES test_render_cli.cpp
  LIBS OpenImageIO::OpenImageIO LABELS render)
target_compile_definitions(test_render_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_render_cli toolsight)

# Half-resolution volume march against one ray per pixel (the phantom CT and MR).
toolsight_test(NAME test_volume_half SOURCES test_volume_half.cpp
  LIBS toolsight_render LABELS render)
target_include_directories(test_volume_half PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
