#include "engine/gpu_resources.hpp"

#include <cstring>

namespace ts::gfx {

Result<GpuBuffer> GpuBuffer::create(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage,
                                    vk::MemoryPropertyFlags memory) {
  try {
    GpuBuffer b;
    b.size = size;
    b.buffer = vk::raii::Buffer(
        ctx.device(),
        vk::BufferCreateInfo{.size = size, .usage = usage, .sharingMode = vk::SharingMode::eExclusive});
    const auto req = b.buffer.getMemoryRequirements();
    auto type = ctx.memoryType(req.memoryTypeBits, memory);
    if (!type) return type.error();
    b.memory = vk::raii::DeviceMemory(
        ctx.device(), vk::MemoryAllocateInfo{.allocationSize = req.size, .memoryTypeIndex = *type});
    b.buffer.bindMemory(*b.memory, 0);
    if (memory & vk::MemoryPropertyFlagBits::eHostVisible) b.mapped = b.memory.mapMemory(0, VK_WHOLE_SIZE);
    return b;
  } catch (const vk::SystemError& e) {
    return makeError(std::string("buffer of ") + std::to_string(size) + " bytes: " + e.what());
  }
}

Result<GpuBuffer> GpuBuffer::createMapped(const Context& ctx, vk::DeviceSize size,
                                          vk::BufferUsageFlags usage) {
  return create(ctx, size, usage,
                vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent);
}

namespace {
Result<GpuImage> createImage(const Context& ctx, vk::ImageType type, vk::ImageViewType viewType,
                             vk::Extent3D extent, vk::Format format, vk::ImageUsageFlags usage,
                             vk::ImageAspectFlags aspect) {
  try {
    GpuImage img;
    img.format = format;
    img.extent = extent;
    img.image =
        vk::raii::Image(ctx.device(), vk::ImageCreateInfo{.imageType = type,
                                                          .format = format,
                                                          .extent = extent,
                                                          .mipLevels = 1,
                                                          .arrayLayers = 1,
                                                          .samples = vk::SampleCountFlagBits::e1,
                                                          .tiling = vk::ImageTiling::eOptimal,
                                                          .usage = usage,
                                                          .sharingMode = vk::SharingMode::eExclusive,
                                                          .initialLayout = vk::ImageLayout::eUndefined});
    const auto req = img.image.getMemoryRequirements();
    auto mt = ctx.memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal);
    if (!mt) return mt.error();
    img.memory = vk::raii::DeviceMemory(
        ctx.device(), vk::MemoryAllocateInfo{.allocationSize = req.size, .memoryTypeIndex = *mt});
    img.image.bindMemory(*img.memory, 0);
    img.view =
        vk::raii::ImageView(ctx.device(), vk::ImageViewCreateInfo{.image = *img.image,
                                                                  .viewType = viewType,
                                                                  .format = format,
                                                                  .subresourceRange = {aspect, 0, 1, 0, 1}});
    return img;
  } catch (const vk::SystemError& e) {
    return makeError(std::string("image ") + std::to_string(extent.width) + "x" +
                     std::to_string(extent.height) + ": " + e.what());
  }
}
}  // namespace

Result<GpuImage> GpuImage::create1D(const Context& ctx, std::uint32_t width, vk::Format format,
                                    vk::ImageUsageFlags usage) {
  return createImage(ctx, vk::ImageType::e1D, vk::ImageViewType::e1D, {width, 1, 1}, format, usage,
                     vk::ImageAspectFlagBits::eColor);
}

Result<GpuImage> GpuImage::create2D(const Context& ctx, vk::Extent2D extent, vk::Format format,
                                    vk::ImageUsageFlags usage, vk::ImageAspectFlags aspect) {
  return createImage(ctx, vk::ImageType::e2D, vk::ImageViewType::e2D, {extent.width, extent.height, 1},
                     format, usage, aspect);
}

Result<GpuImage> GpuImage::create3D(const Context& ctx, vk::Extent3D extent, vk::Format format,
                                    vk::ImageUsageFlags usage) {
  return createImage(ctx, vk::ImageType::e3D, vk::ImageViewType::e3D, extent, format, usage,
                     vk::ImageAspectFlagBits::eColor);
}

void transition(const vk::raii::CommandBuffer& cb, vk::Image image, vk::ImageAspectFlags aspect,
                vk::ImageLayout from, vk::ImageLayout to, vk::PipelineStageFlags2 srcStage,
                vk::AccessFlags2 srcAccess, vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess) {
  vk::ImageMemoryBarrier2 b{.srcStageMask = srcStage,
                            .srcAccessMask = srcAccess,
                            .dstStageMask = dstStage,
                            .dstAccessMask = dstAccess,
                            .oldLayout = from,
                            .newLayout = to,
                            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                            .image = image,
                            .subresourceRange = {aspect, 0, 1, 0, 1}};
  cb.pipelineBarrier2(vk::DependencyInfo{.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &b});
}

Result<GpuBuffer> uploadBuffer(const Context& ctx, const void* data, std::size_t bytes,
                               vk::BufferUsageFlags usage) {
  auto staging = GpuBuffer::createMapped(ctx, bytes, vk::BufferUsageFlagBits::eTransferSrc);
  if (!staging) return staging.error();
  std::memcpy(staging->mapped, data, bytes);
  auto dst = GpuBuffer::create(ctx, bytes, usage | vk::BufferUsageFlagBits::eTransferDst,
                               vk::MemoryPropertyFlagBits::eDeviceLocal);
  if (!dst) return dst.error();
  auto st = ctx.submitAndWait([&](const vk::raii::CommandBuffer& cb) {
    cb.copyBuffer(*staging->buffer, *dst->buffer, vk::BufferCopy{0, 0, bytes});
  });
  if (!st) return st.error();
  return std::move(dst).value();
}

Status uploadImage(const Context& ctx, GpuImage& image, const void* data, std::size_t bytes) {
  auto staging = GpuBuffer::createMapped(ctx, bytes, vk::BufferUsageFlagBits::eTransferSrc);
  if (!staging) return staging.error();
  std::memcpy(staging->mapped, data, bytes);
  return uploadImage(ctx, image, *staging);
}

Status uploadImage(const Context& ctx, GpuImage& image, const GpuBuffer& staging) {
  return ctx.submitAndWait([&](const vk::raii::CommandBuffer& cb) {
    using S = vk::PipelineStageFlagBits2;
    using A = vk::AccessFlagBits2;
    transition(cb, *image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eTransferDstOptimal, S::eNone, A::eNone, S::eCopy, A::eTransferWrite);
    vk::BufferImageCopy region{.bufferOffset = 0,
                               .bufferRowLength = 0,
                               .bufferImageHeight = 0,
                               .imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                               .imageOffset = {0, 0, 0},
                               .imageExtent = image.extent};
    cb.copyBufferToImage(*staging.buffer, *image.image, vk::ImageLayout::eTransferDstOptimal, region);
    transition(cb, *image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferDstOptimal,
               vk::ImageLayout::eShaderReadOnlyOptimal, S::eCopy, A::eTransferWrite, S::eFragmentShader,
               A::eShaderSampledRead);
  });
}

}  // namespace ts::gfx
