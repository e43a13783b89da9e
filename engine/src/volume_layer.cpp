// The volume layer: 16-bit volumes as 3D textures with a min/max block grid,
// ray-marched inside an oriented box (shaders/volume.frag).
#include <algorithm>
#include <cstring>
#include <string>

#include "engine/renderer.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {

Result<VolumeHandle> Renderer::addVolume(const VolumeData& v) {
  if (auto st = checkVolume(v); !st) return st.error();
  return addVolume(v, volumeBlocks(v));
}

Result<VolumeHandle> Renderer::addVolume(const PreparedVolume& v) { return addVolume(v.data, v.blocks); }

Result<VolumeHandle> Renderer::addVolume(const VolumeData& v, const VolumeBlocks& blocks) {
  auto gpu = createVolume(v, blocks);
  if (!gpu) return gpu.error();
  VolumeGpu& g = **gpu;
  if (auto st = uploadImage(ctx_, g.voxels, v.voxels.data(), v.voxels.size() * 2); !st) return st.error();
  if (auto st = uploadImage(ctx_, g.blocks, blocks.values.data(), blocks.values.size() * 2); !st)
    return st.error();
  g.ready = true;
  countUpload();
  volumes_.push_back(std::move(gpu).value());
  return static_cast<VolumeHandle>(volumes_.size() - 1);
}

Result<std::unique_ptr<Renderer::VolumeGpu>> Renderer::createVolume(const VolumeData& v,
                                                                    const VolumeBlocks& blocks) {
  if (auto st = checkVolume(v); !st) return st.error();
  const auto limit = ctx_.physicalDevice().getProperties().limits.maxImageDimension3D;
  if (static_cast<std::uint32_t>(std::max({v.nx, v.ny, v.nz})) > limit) {
    return makeError("volume: a dimension exceeds the device's 3D texture limit of " + std::to_string(limit));
  }
  if (blocks.values.size() != static_cast<std::size_t>(blocks.nx) * blocks.ny * blocks.nz * 2)
    return makeError("volume: the block grid does not match its size");
  auto gpu = std::make_unique<VolumeGpu>();
  gpu->valueScale = v.valueScale * 65535.0f;  // texture returns stored/65535
  gpu->valueOffset = v.valueOffset;
  auto img = GpuImage::create3D(
      ctx_,
      {static_cast<std::uint32_t>(v.nx), static_cast<std::uint32_t>(v.ny), static_cast<std::uint32_t>(v.nz)},
      vk::Format::eR16Unorm, vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst);
  if (!img) return img.error();
  gpu->voxels = std::move(img).value();
  auto grid = GpuImage::create3D(
      ctx_,
      {static_cast<std::uint32_t>(blocks.nx), static_cast<std::uint32_t>(blocks.ny),
       static_cast<std::uint32_t>(blocks.nz)},
      vk::Format::eR16G16Unorm, vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst);
  if (!grid) return grid.error();
  gpu->blocks = std::move(grid).value();
  try {
    const vk::DescriptorPoolSize size{vk::DescriptorType::eCombinedImageSampler, 2};
    gpu->pool = vk::raii::DescriptorPool(
        ctx_.device(),
        vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                     .maxSets = 1,
                                     .poolSizeCount = 1,
                                     .pPoolSizes = &size});
    const vk::DescriptorSetLayout layout = *pipelines_->videoSetLayout;
    gpu->set = std::move(vk::raii::DescriptorSets(
        ctx_.device(),
        vk::DescriptorSetAllocateInfo{
            .descriptorPool = *gpu->pool, .descriptorSetCount = 1, .pSetLayouts = &layout})[0]);
    const vk::DescriptorImageInfo a{*shared_->linear, *gpu->voxels.view,
                                    vk::ImageLayout::eShaderReadOnlyOptimal};
    const vk::DescriptorImageInfo b{*shared_->linear, *gpu->blocks.view,
                                    vk::ImageLayout::eShaderReadOnlyOptimal};
    const std::array writes{
        vk::WriteDescriptorSet{.dstSet = *gpu->set,
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &a},
        vk::WriteDescriptorSet{.dstSet = *gpu->set,
                               .dstBinding = 1,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &b}};
    ctx_.device().updateDescriptorSets(writes, {});
  } catch (const vk::SystemError& e) {
    return makeError(std::string("volume: ") + e.what());
  }
  return gpu;
}

bool Renderer::drawable(const VolumeDraw& d) const { return volumes_[d.volume]->ready; }

namespace {

using S = vk::PipelineStageFlagBits2;
using A = vk::AccessFlagBits2;

VolumePush volumePush(const VolumeDraw& d, float valueScale, float valueOffset, float transparentUpTo,
                      const Intrinsics& camera, vk::Extent2D ext, float extraW) {
  VolumePush push{};
  const glm::mat4 cameraToBox = glm::inverse(d.boxToCamera);  // once per draw, not per pixel
  std::memcpy(push.cameraToBox, &cameraToBox, sizeof(push.cameraToBox));
  const float intr[4] = {static_cast<float>(camera.fx), static_cast<float>(camera.fy),
                         static_cast<float>(camera.cx), static_cast<float>(camera.cy)};
  const float width = d.window.high - d.window.low;
  // The skipping threshold: the iso value, or (direct) the value up to which the table is transparent.
  const float threshold =
      d.mode == VolumeMode::Direct ? d.window.low + transparentUpTo * std::max(width, 0.0f) : d.isoValue;
  const float params[4] = {static_cast<float>(d.mode), static_cast<float>(std::clamp(d.steps, 1, 2048)),
                           std::clamp(d.opacity, 0.0f, 1.0f), threshold};
  const float values[4] = {valueScale, valueOffset, d.window.low, width};
  const float extra[4] = {0.0f, static_cast<float>(ext.width), static_cast<float>(ext.height),
                          extraW};  // half pass: pixels per fragment; upsampling: agreement threshold
  std::memcpy(push.intrinsics, intr, sizeof(intr));
  std::memcpy(push.params, params, sizeof(params));
  std::memcpy(push.values, values, sizeof(values));
  std::memcpy(push.extra, extra, sizeof(extra));
  return push;
}

// The draw's pipeline among those built in ensureVolumeResources (the mode is a constant).
std::size_t pipelineIndex(Pipelines::VolumePass pass, const VolumeDraw& d) {
  return Pipelines::volumePipelineIndex(pass, std::clamp(static_cast<int>(d.mode), 0, 2));
}

vk::Extent2D halfExtent(vk::Extent2D ext) { return {(ext.width + 1) / 2, (ext.height + 1) / 2}; }

}  // namespace

const Renderer::TransferGpu& Renderer::transferOf(const VolumeDraw& d) const {
  return d.transfer ? *transfers_[*d.transfer] : *noTransfer_;  // handles checked in prepareSlot
}

Status Renderer::prepareVolumePipelines(VolumeMode mode, bool halfResolution) {
  const int m = std::clamp(static_cast<int>(mode), 0, 2);
  try {
    if (halfResolution) {
      (void)pipelines_->volumePipeline(ctx_, Pipelines::VolumePass::Half, m);
      (void)pipelines_->volumePipeline(ctx_, Pipelines::VolumePass::Up, m);
    } else {
      (void)pipelines_->volumePipeline(ctx_, Pipelines::VolumePass::Full, m);
    }
  } catch (const vk::SystemError& e) {
    return makeError(std::string("volume: pipeline: ") + e.what());
  }
  return {};
}

Status Renderer::ensureVolumeResources(FrameSlot& slot, const FrameContent& frame) {
  const std::size_t needed = static_cast<std::size_t>(
      std::count_if(frame.volumes.begin(), frame.volumes.end(),
                    [this](const VolumeDraw& d) { return d.halfResolution && drawable(d); }));
  for (const auto& d : frame.volumes)
    if (drawable(d))
      if (auto st = prepareVolumePipelines(d.mode, d.halfResolution); !st) return st;
  const vk::Extent2D ext = halfExtent(target_.extent());
  if (slot.volumeHalfExtent != ext) {
    // Resized target: every half-resolution image is replaced. This slot's fence has
    // signalled, so their descriptor sets are no longer in use; the images are retired.
    for (auto& h : slot.volumeHalf) slot.retiredImages.push_back(std::move(h.image));
    slot.volumeHalf.clear();
    slot.volumeHalfExtent = ext;
  }
  try {
    while (slot.volumeHalf.size() < needed) {
      FrameSlot::VolumeHalf h;
      auto img =
          GpuImage::create2D(ctx_, ext, kVolumeHalfFormat,
                             vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled,
                             vk::ImageAspectFlagBits::eColor);
      if (!img) return img.error();
      h.image = std::move(img).value();
      const vk::DescriptorPoolSize size{vk::DescriptorType::eCombinedImageSampler, 1};
      h.pool = vk::raii::DescriptorPool(
          ctx_.device(),
          vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                       .maxSets = 1,
                                       .poolSizeCount = 1,
                                       .pPoolSizes = &size});
      const vk::DescriptorSetLayout layout = *pipelines_->atlasSetLayout;  // one fragment sampler
      h.set = std::move(vk::raii::DescriptorSets(
          ctx_.device(), vk::DescriptorSetAllocateInfo{
                             .descriptorPool = *h.pool, .descriptorSetCount = 1, .pSetLayouts = &layout})[0]);
      const vk::DescriptorImageInfo info{*shared_->linear, *h.image.view,
                                         vk::ImageLayout::eShaderReadOnlyOptimal};
      ctx_.device().updateDescriptorSets(
          vk::WriteDescriptorSet{.dstSet = *h.set,
                                 .dstBinding = 0,
                                 .descriptorCount = 1,
                                 .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                 .pImageInfo = &info},
          {});
      slot.volumeHalf.push_back(std::move(h));
      countAllocation();
    }
  } catch (const vk::SystemError& e) {
    return makeError(std::string("volume: half-resolution image: ") + e.what());
  }
  return {};
}

void Renderer::recordVolumeHalf(FrameSlot& slot, const FrameContent& frame) {
  const auto& cb = slot.cb;
  const auto& pl = *pipelines_;
  const vk::Extent2D ext = target_.extent(), half = slot.volumeHalfExtent;
  std::size_t next = 0;
  for (const auto& d : frame.volumes) {
    if (!d.halfResolution || !drawable(d)) continue;
    const VolumeGpu& v = *volumes_[d.volume];
    const TransferGpu& tf = transferOf(d);
    const FrameSlot::VolumeHalf& h = slot.volumeHalf[next++];
    // The previous frame of this slot read the image in its fragment shader.
    transition(cb, *h.image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eColorAttachmentOptimal, S::eFragmentShader, A::eNone,
               S::eColorAttachmentOutput, A::eColorAttachmentWrite);
    const vk::RenderingAttachmentInfo color{
        .imageView = *h.image.view,
        .imageLayout = vk::ImageLayout::eColorAttachmentOptimal,
        .loadOp = vk::AttachmentLoadOp::eClear,
        .storeOp = vk::AttachmentStoreOp::eStore,
        .clearValue =
            vk::ClearValue{.color = vk::ClearColorValue{.float32 = std::array<float, 4>{0, 0, 0, -1}}}};
    cb.beginRendering(vk::RenderingInfo{.renderArea = {{0, 0}, half},
                                        .layerCount = 1,
                                        .colorAttachmentCount = 1,
                                        .pColorAttachments = &color});
    // The full-resolution viewport halved: fragment (i, j) covers full-resolution pixels 2i..2i+1.
    cb.setViewport(0, vk::Viewport{0.0f, 0.0f, 0.5f * static_cast<float>(ext.width),
                                   0.5f * static_cast<float>(ext.height), 0.0f, 1.0f});
    cb.setScissor(0, vk::Rect2D{{0, 0}, half});
    cb.bindPipeline(vk::PipelineBindPoint::eGraphics,
                    *pl.volumePipelines[pipelineIndex(Pipelines::VolumePass::Half, d)]);
    cb.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pl.volumeLayout, 0, {*v.set, *tf.set}, {});
    cb.pushConstants<VolumePush>(
        *pl.volumeLayout, vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0,
        volumePush(d, v.valueScale, v.valueOffset, tf.transparentUpTo, camera_, ext, 2.0f));
    cb.draw(36, 1, 0, 0);
    cb.endRendering();
    transition(cb, *h.image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eColorAttachmentOptimal,
               vk::ImageLayout::eShaderReadOnlyOptimal, S::eColorAttachmentOutput, A::eColorAttachmentWrite,
               S::eFragmentShader, A::eShaderSampledRead);
  }
}

void Renderer::recordVolumes(const FrameSlot& slot, const FrameContent& frame) {
  if (frame.volumes.empty()) return;
  const auto& cb = slot.cb;
  const auto& pl = *pipelines_;
  const vk::Extent2D ext = target_.extent();
  const auto stages = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
  std::size_t next = 0;
  for (const auto& d : frame.volumes) {
    if (!drawable(d)) continue;
    const VolumeGpu& v = *volumes_[d.volume];  // handles checked in prepareSlot
    const TransferGpu& tf = transferOf(d);
    const VolumePush push = volumePush(d, v.valueScale, v.valueOffset, tf.transparentUpTo, camera_, ext,
                                       std::max(d.upsampleTolerance, 0.0f));
    if (d.halfResolution) {
      cb.bindPipeline(vk::PipelineBindPoint::eGraphics,
                      *pl.volumePipelines[pipelineIndex(Pipelines::VolumePass::Up, d)]);
      cb.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pl.volumeUpLayout, 0,
                            {*v.set, *tf.set, *slot.volumeHalf[next++].set}, {});
      cb.pushConstants<VolumePush>(*pl.volumeUpLayout, stages, 0, push);
    } else {
      cb.bindPipeline(vk::PipelineBindPoint::eGraphics,
                      *pl.volumePipelines[pipelineIndex(Pipelines::VolumePass::Full, d)]);
      cb.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pl.volumeLayout, 0, {*v.set, *tf.set}, {});
      cb.pushConstants<VolumePush>(*pl.volumeLayout, stages, 0, push);
    }
    cb.draw(36, 1, 0, 0);
  }
}

}  // namespace ts::gfx
