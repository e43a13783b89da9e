#pragma once
// Off-screen colour target: one RGBA8 image per frame slot (TRANSFER_SRC so
// the renderer can read it back).
#include <vector>

#include "engine/context.hpp"
#include "engine/gpu_resources.hpp"
#include "engine/target.hpp"

namespace ts::gfx {

class OffscreenTarget final : public RenderTarget {
 public:
  static Result<std::unique_ptr<OffscreenTarget>> create(const Context& ctx, vk::Extent2D extent,
                                                         std::uint32_t slots = 2);
  vk::Format format() const override { return vk::Format::eR8G8B8A8Unorm; }
  vk::Extent2D extent() const override { return extent_; }
  Result<std::optional<TargetImage>> acquire(std::uint32_t slot, vk::Semaphore acquired) override;
  bool usesAcquireSemaphore() const override { return false; }
  vk::Semaphore renderDoneSemaphore(std::uint32_t) const override { return VK_NULL_HANDLE; }
  vk::ImageLayout finalLayout() const override { return vk::ImageLayout::eTransferSrcOptimal; }
  Status present(const TargetImage&) override { return {}; }
  bool acceptsCopies() const override { return true; }

 private:
  vk::Extent2D extent_{};
  std::vector<GpuImage> images_;
};

}  // namespace ts::gfx
