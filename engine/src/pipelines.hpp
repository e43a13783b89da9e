#pragma once
// The renderer's graphics pipelines (dynamic rendering, one colour format,
// D32 depth). Private to the engine.
#include <array>
#include <vulkan/vulkan_raii.hpp>

#include "engine/context.hpp"
#include "engine/volume.hpp"

namespace ts::gfx {

inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;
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
};

}  // namespace ts::gfx
