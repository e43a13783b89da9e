target_sources(toolsight_app PRIVATE scene_render.cpp demo_scene.cpp volume_source.cpp)
target_sources(toolsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/render.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../cli/devices.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cli/demo.cpp)
