# app/interaction: the pure state machines the tools drive (issue 12 §2-3,
# issue 13 §1-2): seed contour, cube, ring menu, gestures. Fed by FrameInput
# (tool samples, switch, frame clock), they emit Events and describe what to
# draw; no Vulkan, no tracker. Each part adds its sources in its own folder.
add_library(toolsight_interaction STATIC event.cpp)
target_include_directories(toolsight_interaction PUBLIC ${PROJECT_SOURCE_DIR}/app/include)
target_link_libraries(toolsight_interaction
  PUBLIC toolsight_core toolsight_opencv Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE toolsight_warnings)
foreach(part contour cube menu)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
