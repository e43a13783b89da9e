// The volume layer: 16-bit volumes as 3D textures with a min/max block grid,
// ray-marched inside an oriented box (shaders/volume.frag).
#include <algorithm>
#include <cstring>

#include "engine/renderer.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {
namespace {
constexpr int kBlock = 8;  // voxels per block edge of the empty-space grid
}

Result<VolumeHandle> Renderer::addVolume(const VolumeData& v) {
  if (v.nx <= 0 || v.ny <= 0 || v.nz <= 0) return makeError("volume: dimensions must be positive");
  const std::uint64_t count = static_cast<std::uint64_t>(v.nx) * static_cast<std::uint64_t>(v.ny) * static_cast<std::uint64_t>(v.nz);
  if (count * 2 > (std::uint64_t{2} << 30)) return makeError("volume: larger than 2 GiB");
  if (v.voxels.size() != count) {
    return makeError("volume: " + std::to_string(v.voxels.size()) + " voxels given, " + std::to_string(v.nx) + "x" +
                     std::to_string(v.ny) + "x" + std::to_string(v.nz) + " needs " + std::to_string(count));
  }
  const auto limit = ctx_.physicalDevice().getProperties().limits.maxImageDimension3D;
  if (static_cast<std::uint32_t>(std::max({v.nx, v.ny, v.nz})) > limit) {
    return makeError("volume: a dimension exceeds the device's 3D texture limit of " + std::to_string(limit));
  }
  auto gpu = std::make_unique<VolumeGpu>();
  gpu->valueScale = v.valueScale * 65535.0f;  // texture returns stored/65535
  gpu->valueOffset = v.valueOffset;
  auto img = GpuImage::create3D(ctx_, {static_cast<std::uint32_t>(v.nx), static_cast<std::uint32_t>(v.ny), static_cast<std::uint32_t>(v.nz)},
                                vk::Format::eR16Unorm, vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst);
  if (!img) return img.error();
  gpu->voxels = std::move(img).value();
  if (auto st = uploadImage(ctx_, gpu->voxels, v.voxels.data(), v.voxels.size() * 2); !st) return st.error();

  // Min/max per block, including a one-voxel apron so trilinear samples near block faces are covered.
  const int bx = (v.nx + kBlock - 1) / kBlock, by = (v.ny + kBlock - 1) / kBlock, bz = (v.nz + kBlock - 1) / kBlock;
  std::vector<std::uint16_t> mm(static_cast<std::size_t>(bx) * by * bz * 2);
  for (int k = 0; k < bz; ++k)
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        std::uint16_t lo = 65535, hi = 0;
        for (int z = std::max(0, k * kBlock - 1); z < std::min(v.nz, (k + 1) * kBlock + 1); ++z)
          for (int y = std::max(0, j * kBlock - 1); y < std::min(v.ny, (j + 1) * kBlock + 1); ++y) {
            const std::uint16_t* row = v.voxels.data() + (static_cast<std::size_t>(z) * v.ny + y) * v.nx;
            for (int x = std::max(0, i * kBlock - 1); x < std::min(v.nx, (i + 1) * kBlock + 1); ++x) {
              lo = std::min(lo, row[x]);
              hi = std::max(hi, row[x]);
            }
          }
        const std::size_t at = ((static_cast<std::size_t>(k) * by + j) * bx + i) * 2;
        mm[at] = lo;
        mm[at + 1] = hi;
      }
  auto blocks = GpuImage::create3D(ctx_, {static_cast<std::uint32_t>(bx), static_cast<std::uint32_t>(by), static_cast<std::uint32_t>(bz)},
                                   vk::Format::eR16G16Unorm, vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst);
  if (!blocks) return blocks.error();
  gpu->blocks = std::move(blocks).value();
  if (auto st = uploadImage(ctx_, gpu->blocks, mm.data(), mm.size() * 2); !st) return st.error();

  try {
    const vk::DescriptorPoolSize size{vk::DescriptorType::eCombinedImageSampler, 2};
    gpu->pool = vk::raii::DescriptorPool(ctx_.device(), vk::DescriptorPoolCreateInfo{
                                                            .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                            .maxSets = 1, .poolSizeCount = 1, .pPoolSizes = &size});
    const vk::DescriptorSetLayout layout = *pipelines_->videoSetLayout;
    gpu->set = std::move(vk::raii::DescriptorSets(ctx_.device(), vk::DescriptorSetAllocateInfo{
                                                                     .descriptorPool = *gpu->pool,
                                                                     .descriptorSetCount = 1,
                                                                     .pSetLayouts = &layout})[0]);
    const vk::DescriptorImageInfo a{*shared_->linear, *gpu->voxels.view, vk::ImageLayout::eShaderReadOnlyOptimal};
    const vk::DescriptorImageInfo b{*shared_->linear, *gpu->blocks.view, vk::ImageLayout::eShaderReadOnlyOptimal};
    const std::array writes{
        vk::WriteDescriptorSet{.dstSet = *gpu->set, .dstBinding = 0, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &a},
        vk::WriteDescriptorSet{.dstSet = *gpu->set, .dstBinding = 1, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &b}};
    ctx_.device().updateDescriptorSets(writes, {});
  } catch (const vk::SystemError& e) {
    return makeError(std::string("volume: ") + e.what());
  }
  countAllocation();
  volumes_.push_back(std::move(gpu));
  return static_cast<VolumeHandle>(volumes_.size() - 1);
}

void Renderer::recordVolumes(const vk::raii::CommandBuffer& cb, const FrameContent& frame) {
  if (frame.volumes.empty()) return;
  const auto& pl = *pipelines_;
  const vk::Extent2D ext = target_.extent();
  cb.bindPipeline(vk::PipelineBindPoint::eGraphics, *pl.volume);
  for (const auto& d : frame.volumes) {
    if (d.volume >= volumes_.size()) continue;  // checked in prepareSlot
    const VolumeGpu& v = *volumes_[d.volume];
    VolumePush push{};
    const glm::mat4 cameraToBox = glm::inverse(d.boxToCamera);  // once per draw, not per pixel
    std::memcpy(push.cameraToBox, &cameraToBox, sizeof(push.cameraToBox));
    const float intr[4] = {static_cast<float>(camera_.fx), static_cast<float>(camera_.fy), static_cast<float>(camera_.cx),
                           static_cast<float>(camera_.cy)};
    const float params[4] = {static_cast<float>(d.mode), static_cast<float>(std::clamp(d.steps, 1, 2048)),
                             std::clamp(d.opacity, 0.0f, 1.0f), d.isoValue};
    const float values[4] = {v.valueScale, v.valueOffset, d.windowCenter, d.windowWidth};
    const float extra[4] = {static_cast<float>(d.preset), static_cast<float>(ext.width), static_cast<float>(ext.height), 0};
    std::memcpy(push.intrinsics, intr, sizeof(intr));
    std::memcpy(push.params, params, sizeof(params));
    std::memcpy(push.values, values, sizeof(values));
    std::memcpy(push.extra, extra, sizeof(extra));
    cb.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pl.volumeLayout, 0, *v.set, {});
    cb.pushConstants<VolumePush>(*pl.volumeLayout, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0, push);
    cb.draw(36, 1, 0, 0);
  }
}

}  // namespace ts::gfx
