# Scene files (docs/SCENE.md): parsed and validated here, drawn by render/.
target_sources(toolsight_app PRIVATE scene.cpp json_node.cpp)
