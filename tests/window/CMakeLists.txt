toolsight_test(NAME test_window SOURCES test_window.cpp LIBS toolsight_render toolsight_scanview nlohmann_json::nlohmann_json LABELS window)
target_include_directories(test_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_window PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_window toolsight)
