toolsight_test(NAME test_scene SOURCES test_scene.cpp LIBS toolsight_scene toolsight_opencv nlohmann_json::nlohmann_json LABELS unit)
