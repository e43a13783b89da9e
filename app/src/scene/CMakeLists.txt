# Scene files (docs/SCENE.md): parsed and validated here, drawn by render/.
toolsight_app_module(NAME scene SOURCES scene.cpp json_node.cpp
  PUBLIC toolsight_core glm::glm
  PRIVATE nlohmann_json::nlohmann_json toolsight_opencv)
