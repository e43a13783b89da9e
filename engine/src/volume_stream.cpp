// Streamed volume uploads: a volume goes up in bounded slabs, each staged in a
// frame slot's own host-visible memory and copied by that slot's command
// buffer ahead of the frame's passes. Nothing waits for the GPU and nothing is
// submitted outside the frames, so a frame's cost grows by at most one slab.
#include <algorithm>
#include <cstring>

#include "engine/renderer.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {
namespace {

using S = vk::PipelineStageFlagBits2;
using A = vk::AccessFlagBits2;

// Staging offsets are kept on this boundary (a multiple of every texel size streamed).
constexpr vk::DeviceSize kSlabAlignment = 16;

// One image a stream fills: its texels, tightly packed, x fastest.
struct StreamPart {
  vk::Image image;
  const std::uint8_t* bytes = nullptr;
  int nx = 0, ny = 0, nz = 0;
  vk::DeviceSize texelBytes = 0;
  vk::DeviceSize rowBytes() const { return static_cast<vk::DeviceSize>(nx) * texelBytes; }
};

StreamPart partOf(const PreparedVolume& v, const GpuImage& voxels, const GpuImage& blocks, int part) {
  if (part == 0)
    return {*voxels.image, reinterpret_cast<const std::uint8_t*>(v.data.voxels.data()),
            v.data.nx,     v.data.ny,
            v.data.nz,     2};
  return {*blocks.image, reinterpret_cast<const std::uint8_t*>(v.blocks.values.data()),
          v.blocks.nx,   v.blocks.ny,
          v.blocks.nz,   4};
}

vk::DeviceSize alignUp(vk::DeviceSize v) {
  return (v + kSlabAlignment - 1) / kSlabAlignment * kSlabAlignment;
}

}  // namespace

Result<VolumeHandle> Renderer::beginVolumeUpload(PreparedVolume volume, const VolumeUploadParams& params) {
  if (params.slabBytes == 0) return makeError("volume: the upload's slab budget must be positive");
  auto gpu = createVolume(volume.data, volume.blocks);
  if (!gpu) return gpu.error();
  // Each slot's staging holds one frame's slabs: the budget, and at least one row of either part.
  const vk::DeviceSize staging = std::max({static_cast<vk::DeviceSize>(params.slabBytes),
                                           partOf(volume, (*gpu)->voxels, (*gpu)->blocks, 0).rowBytes(),
                                           partOf(volume, (*gpu)->voxels, (*gpu)->blocks, 1).rowBytes()});
  for (auto& slot : slots_) {
    if (*slot->volumeStaging.buffer && slot->volumeStaging.size >= staging) continue;
    auto buffer = GpuBuffer::createMapped(ctx_, staging, vk::BufferUsageFlagBits::eTransferSrc);
    if (!buffer) return buffer.error();
    // The slot's last frame may still read the old one: destroyed once that frame has finished.
    if (*slot->volumeStaging.buffer) slot->retiredBuffers.push_back(std::move(slot->volumeStaging));
    slot->volumeStaging = std::move(buffer).value();
  }
  countUpload();
  const auto handle = static_cast<VolumeHandle>(volumes_.size());
  volumes_.push_back(std::move(gpu).value());
  streams_.push_back(
      VolumeStream{.volume = handle, .source = std::move(volume), .slabBytes = params.slabBytes, .at = {}});
  return handle;
}

bool Renderer::volumeReady(VolumeHandle volume) const {
  return volume < volumes_.size() && volumes_[volume]->ready;
}

// Fills this frame's staging with the next slabs, up to the first stream's budget (at least
// one row), and lists their copies. The slot's fence has signalled: its staging is free.
void Renderer::stageVolumeSlabs(FrameSlot& slot) {
  slot.slabCopies.clear();
  vk::DeviceSize used = 0;
  const vk::DeviceSize budget = streams_.empty() ? 0 : streams_.front().slabBytes;
  auto* staging = static_cast<std::uint8_t*>(slot.volumeStaging.mapped);
  while (!streams_.empty() && !streams_.front().at.done && slot.slabCopies.size() < kMaxSlabCopies) {
    VolumeStream& s = streams_.front();
    VolumeStream::Cursor& c = s.at;
    VolumeGpu& gpu = *volumes_[s.volume];
    const StreamPart p = partOf(s.source, gpu.voxels, gpu.blocks, c.part);
    vk::DeviceSize offset = alignUp(used);
    vk::DeviceSize rowsFit = offset < budget ? (budget - offset) / p.rowBytes() : 0;
    if (rowsFit == 0) {
      if (!slot.slabCopies.empty()) break;
      rowsFit = 1;  // a row larger than the budget: the staging holds one
      offset = 0;
    }
    const bool first = c.z == 0 && c.y == 0;
    vk::BufferImageCopy region{.bufferOffset = offset,
                               .bufferRowLength = 0,
                               .bufferImageHeight = 0,
                               .imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                               .imageOffset = {0, c.y, c.z}};
    const std::size_t from = (static_cast<std::size_t>(c.z) * p.ny + c.y) * p.rowBytes();
    vk::DeviceSize rows = 0;
    if (c.y == 0 && rowsFit >= static_cast<vk::DeviceSize>(p.ny)) {  // whole slices
      const int slices = static_cast<int>(std::min<vk::DeviceSize>(rowsFit / p.ny, p.nz - c.z));
      region.imageExtent = vk::Extent3D{static_cast<std::uint32_t>(p.nx), static_cast<std::uint32_t>(p.ny),
                                        static_cast<std::uint32_t>(slices)};
      rows = static_cast<vk::DeviceSize>(slices) * p.ny;
      c.z += slices;
    } else {  // rows of one slice
      const int n = static_cast<int>(std::min<vk::DeviceSize>(rowsFit, p.ny - c.y));
      region.imageExtent = vk::Extent3D{static_cast<std::uint32_t>(p.nx), static_cast<std::uint32_t>(n), 1};
      rows = static_cast<vk::DeviceSize>(n);
      c.y += n;
      if (c.y == p.ny) {
        c.y = 0;
        ++c.z;
      }
    }
    std::memcpy(staging + offset, p.bytes + from, rows * p.rowBytes());
    used = offset + rows * p.rowBytes();
    const bool last = c.z == p.nz;
    slot.slabCopies.push_back({p.image, region, first, last});
    if (!last) continue;
    if (c.part == 0) {
      c.part = 1;
      c.z = c.y = 0;
      continue;
    }
    gpu.ready = true;  // the copies are recorded ahead of this frame's draws
    c.done = true;
    break;  // the next stream has its own budget: it starts with the next frame
  }
}

// Records the staged copies; the first slab of an image leaves the undefined layout, the others
// follow the earlier ones (disjoint regions, ordered anyway), the last makes it readable.
void Renderer::recordVolumeSlabs(const FrameSlot& slot) {
  const auto& cb = slot.cb;
  const auto colour = vk::ImageAspectFlagBits::eColor;
  const auto dst = vk::ImageLayout::eTransferDstOptimal;
  for (const auto& c : slot.slabCopies) {
    if (c.first)
      transition(cb, c.image, colour, vk::ImageLayout::eUndefined, dst, S::eNone, A::eNone, S::eCopy,
                 A::eTransferWrite);
    else
      transition(cb, c.image, colour, dst, dst, S::eCopy, A::eTransferWrite, S::eCopy, A::eTransferWrite);
    cb.copyBufferToImage(*slot.volumeStaging.buffer, c.image, dst, c.region);
    if (c.last)
      transition(cb, c.image, colour, dst, vk::ImageLayout::eShaderReadOnlyOptimal, S::eCopy,
                 A::eTransferWrite, S::eFragmentShader, A::eShaderSampledRead);
  }
}

}  // namespace ts::gfx
