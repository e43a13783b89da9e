toolsight_test(NAME test_scene SOURCES test_scene.cpp LIBS toolsight_scene LABELS unit)
