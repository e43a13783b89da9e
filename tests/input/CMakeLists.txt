# Tests of app/input (issue 12 §1): the decoder and sources on fake time; the
# serial switch through a pseudo-terminal pair standing in for the radio module.
toolsight_test(NAME test_input_radio SOURCES test_radio_decoder.cpp LIBS toolsight_input)
toolsight_test(NAME test_input_sources SOURCES test_switch_sources.cpp LIBS toolsight_input)
toolsight_test(NAME test_input_serial SOURCES test_serial_switch.cpp LIBS toolsight_input util)

# The `toolsight switch` command line (runs the binary; no Vulkan).
toolsight_test(NAME test_input_cli SOURCES test_switch_cli.cpp LIBS nlohmann_json::nlohmann_json util)
target_include_directories(test_input_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_input_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_input_cli toolsight)
