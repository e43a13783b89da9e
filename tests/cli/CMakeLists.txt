# The `toolsight` binary run as a user would (issue 14 §2 outputs, §3 flags, §4 compare).
toolsight_test(NAME test_cli SOURCES test_cli_outputs.cpp test_cli_flags.cpp test_cli_compare.cpp test_cli_help.cpp
  LABELS unit)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(test_cli toolsight)
# Issue 14 §4 through the binary, Vulkan under validation: track --overlay, sim --codec lossless.
toolsight_test(NAME test_cli_render SOURCES test_cli_track_overlay.cpp test_cli_sim_codec.cpp
  LIBS toolsight_testsupport toolsight_opencv LABELS render)
target_include_directories(test_cli_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(test_cli_render toolsight)
