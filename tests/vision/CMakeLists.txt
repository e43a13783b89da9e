toolsight_test(NAME test_vision SOURCES test_vision.cpp LIBS toolsight_app LABELS unit)
toolsight_test(NAME test_vision_accuracy SOURCES test_accuracy.cpp LIBS toolsight_app LABELS unit)
toolsight_test(NAME test_vision_tracking SOURCES test_tracking.cpp LIBS toolsight_app LABELS unit)
