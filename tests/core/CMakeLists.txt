toolsight_test(NAME test_core SOURCES test_result.cpp test_atomic_file.cpp test_output_guard.cpp test_progress.cpp test_markup_precheck.cpp test_library_output.cpp LIBS toolsight_core LABELS unit)
