# Tests of app/input (issue 12 §1): the decoder and sources on fake time; the
# serial switch through a pseudo-terminal pair standing in for the radio module;
# the `toolsight switch` command line (runs the binary; no Vulkan).
toolsight_test(NAME test_input
  SOURCES test_radio_decoder.cpp test_switch_sources.cpp test_serial_switch.cpp test_switch_cli.cpp
  LIBS toolsight_input nlohmann_json::nlohmann_json util)
target_include_directories(test_input PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_input PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_input toolsight)
