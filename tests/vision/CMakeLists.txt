toolsight_test(NAME test_vision_accuracy SOURCES test_accuracy.cpp LIBS toolsight_app LABELS unit)
