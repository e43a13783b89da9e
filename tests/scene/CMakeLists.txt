toolsight_test(NAME test_scene SOURCES test_scene.cpp LIBS toolsight_app LABELS unit)
