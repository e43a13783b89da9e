toolsight_test(NAME test_window SOURCES test_window.cpp LIBS toolsight_app LABELS window)
target_include_directories(test_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
