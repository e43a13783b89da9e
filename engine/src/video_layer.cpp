// The video layer: a BGR8 frame is converted to RGBA straight into the slot's
// persistently mapped staging buffer (no per-frame allocation once the frame
// size is known, in any frame slot) and copied into the slot's sampled image; optional
// undistortion samples through a remap table computed once.
#include <cstring>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/renderer.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {

Status Renderer::uploadVideo(FrameSlot& slot, const cv::Mat& bgr, bool direct) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return makeError("video frame: expected a non-empty BGR8 image (CV_8UC3)");
  }
  const vk::Extent2D ext{static_cast<std::uint32_t>(bgr.cols), static_cast<std::uint32_t>(bgr.rows)};
  const vk::DeviceSize bytes = static_cast<vk::DeviceSize>(ext.width) * ext.height * 4;
  // The first frame of a size sizes every slot's staging for it: a slot first used
  // later (a view that draws only when it changes) allocates nothing. An old
  // buffer goes to its own slot's retire list, freed once that slot's fence signals.
  if (slot.videoStaging.size < bytes) {
    for (auto& each : slots_) {
      auto grown =
          ensureCapacity(ctx_, *each, each->videoStaging, bytes, vk::BufferUsageFlagBits::eTransferSrc);
      if (!grown) return grown.error();
      if (*grown) countAllocation();
    }
  }
  if (!direct && slot.videoSize != bgr.size()) {
    auto img = GpuImage::create2D(ctx_, ext, vk::Format::eR8G8B8A8Unorm,
                                  vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
                                  vk::ImageAspectFlagBits::eColor);
    if (!img) return img.error();
    if (*slot.video.image) slot.retiredImages.push_back(std::move(slot.video));
    slot.video = std::move(img).value();
    slot.videoSize = bgr.size();
    countAllocation();
    const vk::DescriptorImageInfo info{*shared_->linear, *slot.video.view,
                                       vk::ImageLayout::eShaderReadOnlyOptimal};
    ctx_.device().updateDescriptorSets(
        vk::WriteDescriptorSet{.dstSet = *slot.videoSet,
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &info},
        {});
  }
  // Direct: in the target's own channel order (a swapchain may be BGRA); else RGBA for the sampled image.
  const vk::Format tf = target_.format();
  const bool bgra = direct && (tf == vk::Format::eB8G8R8A8Unorm || tf == vk::Format::eB8G8R8A8Srgb);
  cv::Mat staging(bgr.rows, bgr.cols, CV_8UC4, slot.videoStaging.mapped);
  cv::cvtColor(bgr, staging, bgra ? cv::COLOR_BGR2BGRA : cv::COLOR_BGR2RGBA);  // in place: no allocation
  slot.hasVideo = true;
  slot.videoUploadPending = true;
  slot.videoDirect = direct;
  return {};
}

Status Renderer::setUndistortion(const Intrinsics& k) {
  if (k.width <= 0 || k.height <= 0) return makeError("undistortion: camera size must be positive");
  const cv::Matx33d cameraMatrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Mat dist(k.distortion, true);
  cv::Mat mapx, mapy;
  // Output pixel -> source pixel in the distorted video, same camera matrix.
  cv::initUndistortRectifyMap(cameraMatrix, dist, cv::noArray(), cameraMatrix, cv::Size(k.width, k.height),
                              CV_32FC1, mapx, mapy);
  cv::Mat rg;
  cv::merge(std::vector<cv::Mat>{mapx, mapy}, rg);
  waitIdle();
  auto img = GpuImage::create2D(
      ctx_, {static_cast<std::uint32_t>(k.width), static_cast<std::uint32_t>(k.height)},
      vk::Format::eR32G32Sfloat, vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
      vk::ImageAspectFlagBits::eColor);
  if (!img) return img.error();
  if (auto st = uploadImage(ctx_, *img, rg.ptr(), rg.total() * rg.elemSize()); !st) return st;
  shared_->remap = std::move(img).value();
  shared_->hasRemap = true;
  countUpload();
  const vk::DescriptorImageInfo info{*shared_->linear, *shared_->remap.view,
                                     vk::ImageLayout::eShaderReadOnlyOptimal};
  for (auto& slot : slots_) {
    ctx_.device().updateDescriptorSets(
        vk::WriteDescriptorSet{.dstSet = *slot->videoSet,
                               .dstBinding = 1,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &info},
        {});
  }
  return {};
}

}  // namespace ts::gfx
