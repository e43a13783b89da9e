#pragma once
// Move-only owners of a buffer or image together with its memory.
// Created at warm-up (or on resize); per-frame code reuses them.
#include <cstddef>
#include <vulkan/vulkan_raii.hpp>

#include "core/result.hpp"
#include "engine/context.hpp"

namespace ts::gfx {

struct GpuBuffer {
  vk::raii::Buffer buffer{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::DeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped when host-visible

  static Result<GpuBuffer> create(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage,
                                  vk::MemoryPropertyFlags memory);
  // Host-visible, coherent, persistently mapped.
  static Result<GpuBuffer> createMapped(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage);
};

struct GpuImage {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::ImageView view{nullptr};
  vk::Format format = vk::Format::eUndefined;
  vk::Extent3D extent{};

  static Result<GpuImage> create1D(const Context& ctx, std::uint32_t width, vk::Format format,
                                   vk::ImageUsageFlags usage);
  static Result<GpuImage> create2D(const Context& ctx, vk::Extent2D extent, vk::Format format,
                                   vk::ImageUsageFlags usage, vk::ImageAspectFlags aspect);
  static Result<GpuImage> create3D(const Context& ctx, vk::Extent3D extent, vk::Format format,
                                   vk::ImageUsageFlags usage);
};

// One image-layout transition with synchronization2 (whole colour or depth image).
void transition(const vk::raii::CommandBuffer& cb, vk::Image image, vk::ImageAspectFlags aspect,
                vk::ImageLayout from, vk::ImageLayout to, vk::PipelineStageFlags2 srcStage,
                vk::AccessFlags2 srcAccess, vk::PipelineStageFlags2 dstStage, vk::AccessFlags2 dstAccess);

// Uploads bytes into a device-local buffer through a temporary staging buffer (warm-up only).
Result<GpuBuffer> uploadBuffer(const Context& ctx, const void* data, std::size_t bytes,
                               vk::BufferUsageFlags usage);

// Uploads tightly packed pixels into a sampled image (warm-up only); leaves it shader-read-only.
Status uploadImage(const Context& ctx, GpuImage& image, const void* data, std::size_t bytes);
// The same from a staging buffer the caller keeps (an image re-uploaded after warm-up): no allocation.
Status uploadImage(const Context& ctx, GpuImage& image, const GpuBuffer& staging);

}  // namespace ts::gfx
