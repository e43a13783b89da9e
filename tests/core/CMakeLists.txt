toolsight_test(NAME test_core SOURCES test_result.cpp LIBS toolsight_core LABELS unit)
