# app/render: scene files drawn by the engine, the demo, volume sources (scans → engine).
toolsight_app_module(NAME render SOURCES scene_render.cpp demo_scene.cpp volume_source.cpp
  PUBLIC toolsight_scene toolsight_engine toolsight_scans toolsight_core toolsight_opencv glm::glm)
target_sources(toolsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/render.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../cli/devices.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cli/demo.cpp)
