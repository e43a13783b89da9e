#pragma once
// The renderer's graphics pipelines (dynamic rendering, one colour format,
// D32 depth). Private to the engine.
#include <array>
#include <vulkan/vulkan_raii.hpp>

#include "engine/context.hpp"
#include "engine/volume.hpp"

namespace ts::gfx {

inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;
// Lines are clipped where their centre line leaves the viewport, which would cut a wide
// stroke's side off at the target's edge: wide lines are drawn into a viewport this much
// larger on every side (scissored to the target), and only those at most twice as wide.
inline constexpr float kLineClipMarginPx = 64.0f;
// Voxels per block edge of a volume's min/max grid for empty-space skipping (16 beat 8, 12
// and 32 on the phantom CT); the shader gets it as a specialization constant.
inline constexpr int kVolumeBlock = VolumeBlocks::kBlockEdge;
inline constexpr vk::Format kVolumeHalfFormat =
    vk::Format::eR16G16B16A16Sfloat;  // half-resolution volume march

struct Pipelines {
  vk::raii::DescriptorSetLayout videoSetLayout{nullptr};  // video + remap samplers
  vk::raii::DescriptorSetLayout atlasSetLayout{nullptr};  // glyph atlas
  vk::raii::PipelineLayout videoLayout{nullptr};
  vk::raii::PipelineLayout meshLayout{nullptr};
  vk::raii::PipelineLayout overlayLayout{nullptr};
  vk::raii::PipelineLayout textLayout{nullptr};
  vk::raii::PipelineLayout volumeLayout{nullptr};    // volume set, transfer-function set
  vk::raii::PipelineLayout volumeUpLayout{nullptr};  // the same + half-resolution image set
  vk::raii::Pipeline video{nullptr};
  vk::raii::Pipeline meshOpaque{nullptr};
  vk::raii::Pipeline meshTranslucent{nullptr};
  vk::raii::Pipeline overlayFlat{nullptr};
  vk::raii::Pipeline overlayDepth{nullptr};
  // Straight strokes (OverlayLineVertex): as wide lines where the context has them, and as
  // triangles (two per stroke, expanded on upload) for devices without or strokes too wide.
  vk::raii::Pipeline overlayLineFlat{nullptr}, overlayLineDepth{nullptr};
  vk::raii::Pipeline overlayLineQuadsFlat{nullptr}, overlayLineQuadsDepth{nullptr};
  vk::raii::Pipeline overlayRingFlat{nullptr}, overlayRingDepth{nullptr};  // circle markers
  vk::raii::Pipeline text{nullptr};
  vk::Format colorFormat = vk::Format::eUndefined;
  // Volume pipelines per pass and mode, built on first use (lavapipe compiles each at
  // creation); index volumePipelineIndex(pass, mode).
  enum class VolumePass { Full = 0, Half = 1, Up = 2 };
  std::array<vk::raii::Pipeline, 9> volumePipelines = nullVolumePipelines();
  static std::array<vk::raii::Pipeline, 9> nullVolumePipelines();
  static std::size_t volumePipelineIndex(VolumePass pass, int mode) {
    return static_cast<std::size_t>(pass) * 3 + static_cast<std::size_t>(mode);
  }

  static Pipelines create(const Context& ctx, vk::Format colorFormat);  // throws vk::SystemError
  // Full: one ray per pixel; Half: half resolution into kVolumeHalfFormat; Up: the
  // edge-aware upsampling over the target. Throws vk::SystemError.
  const vk::raii::Pipeline& volumePipeline(const Context& ctx, VolumePass pass, int mode);
};

struct VideoPush {
  float clearColor[4];
  float viewport[2];
  int mode;
  int pad;
};

struct MeshPush {
  float model[16];
  float projA[4];  // m00, m20, m11, m21 of the projection
  float projB[4];  // m22, m32
  float tint[4];
  float light[4];
};

struct VolumePush {
  float cameraToBox[16];  // inverse of VolumeDraw::boxToCamera
  float intrinsics[4];    // fx, fy, cx, cy
  float params[4];        // mode, steps, opacity, threshold (iso value; direct: transparent below)
  float values[4];        // value scale, offset, window low, window width
  float extra[4];  // unused, viewport w, h (full resolution), half pass: pixels per fragment; upsampling:
                   // agreement
};
static_assert(sizeof(VolumePush) == 128, "lavapipe guarantees 128 bytes of push constants");

struct ViewportPush {
  float viewport[2];
  float origin[2] = {0.0f, 0.0f};  // px of the target's pixel (0,0) in the viewport (overlay_line.vert)
};

}  // namespace ts::gfx
