# The `toolsight` binary run as a user would (issue 14 §2 outputs, §3 flags, §4 compare).
foreach(t test_cli_outputs test_cli_flags test_cli_compare test_cli_help)
  toolsight_test(NAME ${t} SOURCES ${t}.cpp LABELS unit)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  add_dependencies(${t} toolsight)
endforeach()
# Issue 14 §4 through the binary, Vulkan under validation: track --overlay, sim --codec lossless.
foreach(t test_cli_track_overlay test_cli_sim_codec)
  toolsight_test(NAME ${t} SOURCES ${t}.cpp LIBS toolsight_testsupport toolsight_opencv LABELS render)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  add_dependencies(${t} toolsight)
endforeach()
