#pragma once
// Per-frame-slot state of the renderer (private to the engine).
#include <opencv2/core.hpp>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "engine/font.hpp"
#include "engine/gpu_resources.hpp"
#include "engine/renderer.hpp"
#include "pipelines.hpp"

namespace ts::gfx {

struct FrameSlot {
  vk::raii::CommandPool pool{nullptr};
  vk::raii::CommandBuffer cb{nullptr};
  vk::raii::Fence fence{nullptr};         // signalled when this slot's last submission finished
  vk::raii::Semaphore acquired{nullptr};  // swapchain image ready (window targets)
  GpuImage depth;
  vk::Extent2D depthExtent{};
  GpuBuffer videoStaging;
  GpuImage video;
  cv::Size videoSize{0, 0};
  bool hasVideo = false;
  bool videoUploadPending = false;
  bool videoDirect = false;  // the frame is copied straight into the target (same size, no undistortion)
  vk::raii::DescriptorSet videoSet{nullptr};
  GpuBuffer overlayVertices, textVertices, translucentVertices;
  std::uint32_t textVertexCount = 0, translucentVertexCount = 0;
  // Half-resolution volume marches, one per volume drawn at half resolution (kVolumeHalfFormat).
  struct VolumeHalf {
    GpuImage image;
    vk::raii::DescriptorPool pool{nullptr};
    vk::raii::DescriptorSet set{nullptr};
  };
  std::vector<VolumeHalf> volumeHalf;
  vk::Extent2D volumeHalfExtent{};
  // Slabs of streamed volume uploads (Renderer::beginVolumeUpload): staged in this slot's memory,
  // copied by this slot's command buffer before its passes.
  struct SlabCopy {
    vk::Image image;
    vk::BufferImageCopy region;
    bool first = false;  // the image's first slab: it leaves the undefined layout
    bool last = false;   // its last slab: it becomes readable by the fragment shaders
  };
  GpuBuffer volumeStaging;
  std::vector<SlabCopy> slabCopies;  // this frame's; capacity kMaxSlabCopies, reserved with the slot
  GpuBuffer readback;
  vk::Format readbackFormat = vk::Format::eUndefined;
  vk::Extent2D readbackExtent{};
  // Replaced resources, destroyed once this slot's fence has signalled again.
  std::vector<GpuBuffer> retiredBuffers;
  std::vector<GpuImage> retiredImages;
  bool submitted = false;
};

struct Renderer::MeshGpu {
  GpuBuffer vertices, indices;
  std::uint32_t indexCount = 0;
  bool opaque = true;
  MeshData cpu;  // kept for sorting translucent triangles
};

struct Renderer::VolumeGpu {
  GpuImage voxels;  // R16 unorm 3D
  GpuImage blocks;  // RG16 unorm 3D: min, max per block
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  float valueScale = 1.0f, valueOffset = 0.0f;
  bool ready = false;  // every voxel and block copied (or their last copies recorded before the draw)
};

// A volume on its way up in slabs: the voxels, then the block grid, from the next row to copy.
struct Renderer::VolumeStream {
  VolumeHandle volume = 0;
  PreparedVolume source;
  std::uint64_t slabBytes = 0;
  struct Cursor {
    int part = 0;       // 0 the voxels, 1 the block grid
    int z = 0, y = 0;   // the part's next row
    bool done = false;  // every slab staged: dropped when the next frame stages
  } at;
};

// Copies one frame records for the streamed uploads at most (a partial slice, whole slices, the
// rest of a slice; then the block grid): bounds the frame's work whatever the budget.
inline constexpr std::size_t kMaxSlabCopies = 8;

struct Renderer::TransferGpu {
  GpuImage table;  // RGBA32F 1D: straight colour and optical depth -log2(1 - opacity)
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet set{nullptr};
  // Places in the window (0 low end, 1 high end) up to which the table is transparent:
  // the march skips blocks whose values all lie below. -inf when entry 0 is visible.
  float transparentUpTo = 0.0f;
};

struct Renderer::SharedImages {
  vk::raii::Sampler linear{nullptr};
  GpuImage dummy;  // 1x1, bound where no video / no remap table exists
  GpuImage remap;  // RG32F: source pixel of every output pixel
  bool hasRemap = false;
  GpuImage atlas;          // RGBA8 glyph atlas
  GpuBuffer atlasStaging;  // the atlas' pixels on their way up: kept, so new glyphs allocate nothing
  bool atlasValid = false;
};

struct TextVertex {
  glm::vec2 pos;
  glm::vec2 uv;
  glm::vec4 color;
};

struct TriangleKey {
  float depth;
  std::uint32_t first;  // index into the scratch triangle vertices
};

struct Renderer::Scratch {
  std::vector<MeshVertex> triangles;
  std::vector<TriangleKey> keys;
  std::vector<MeshVertex> sorted;
  std::vector<GlyphQuad> quads;
  std::vector<TextVertex> text;
};

// Every vertex buffer of a frame slot is created with the slot at this size: the
// overlay of the composite target (200 lines, 50 markers, 20 labels) and the
// viewer's overlays fit, so a slot's first frame and later, larger overlays
// (a tool marker appearing, "NO VIDEO SIGNAL") allocate nothing.
inline constexpr vk::DeviceSize kInitialVertexBufferBytes = 256 * 1024;

// Grows `buffer` to hold `bytes` (retiring the old one in `slot`); true when it allocated.
Result<bool> ensureCapacity(const Context& ctx, FrameSlot& slot, GpuBuffer& buffer, vk::DeviceSize bytes,
                            vk::BufferUsageFlags usage);

}  // namespace ts::gfx
