# engine/: the Vulkan renderer. Knows nothing of surgery: it composites a
# video texture, lit meshes, vector overlays and text onto an off-screen or a
# window target.
include(Shaders)

add_library(toolsight_engine STATIC
  src/context.cpp
  src/gpu_resources.cpp
  src/camera.cpp
  src/mesh.cpp
  src/overlay.cpp
  src/overlay_primitives.cpp
  src/font.cpp
  src/offscreen_target.cpp
  src/window_target.cpp
  src/pipelines.cpp
  src/video_layer.cpp
  src/renderer_warm_up.cpp
  src/volume_layer.cpp
  src/volume_prepare.cpp
  src/volume_stream.cpp
  src/transfer_function.cpp
  src/renderer.cpp
  src/overlay_layer.cpp
  src/image_io.cpp)
target_include_directories(toolsight_engine PUBLIC include)
target_link_libraries(toolsight_engine
  PUBLIC toolsight_core Vulkan::Vulkan glm::glm toolsight_opencv glfw
  PRIVATE toolsight_warnings Freetype::Freetype OpenImageIO::OpenImageIO)
target_compile_definitions(toolsight_engine PUBLIC
  VULKAN_HPP_NO_CONSTRUCTORS GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLFW_INCLUDE_NONE
  PRIVATE TOOLSIGHT_FONT_PATH="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
# vulkan_raii.hpp is large: precompile it once for the engine's sources. A
# unity build (ci preset) parses it once per batch anyway, and the PCH would
# cost more than the two or three parses it saves.
if(NOT CMAKE_UNITY_BUILD)
  target_precompile_headers(toolsight_engine PRIVATE <vulkan/vulkan_raii.hpp>)
endif()

toolsight_embed_shaders(TARGET toolsight_engine SOURCES
  ${PROJECT_SOURCE_DIR}/shaders/video.vert
  ${PROJECT_SOURCE_DIR}/shaders/video.frag
  ${PROJECT_SOURCE_DIR}/shaders/mesh.vert
  ${PROJECT_SOURCE_DIR}/shaders/mesh.frag
  ${PROJECT_SOURCE_DIR}/shaders/overlay.vert
  ${PROJECT_SOURCE_DIR}/shaders/overlay.frag
  ${PROJECT_SOURCE_DIR}/shaders/overlay_line.vert
  ${PROJECT_SOURCE_DIR}/shaders/overlay_line.frag
  ${PROJECT_SOURCE_DIR}/shaders/overlay_ring.frag
  ${PROJECT_SOURCE_DIR}/shaders/text.vert
  ${PROJECT_SOURCE_DIR}/shaders/text.frag
  ${PROJECT_SOURCE_DIR}/shaders/volume.vert
  ${PROJECT_SOURCE_DIR}/shaders/volume.frag
  ${PROJECT_SOURCE_DIR}/shaders/volume_half.frag
  ${PROJECT_SOURCE_DIR}/shaders/volume_up.frag)
