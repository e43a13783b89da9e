toolsight_test(NAME test_camera_model SOURCES test_camera_model.cpp LIBS toolsight_camera LABELS unit)
