// Transfer functions: a table of colour and opacity uploaded once as a 1D
// RGBA32F texture of colour and optical depth (-log2(1 - opacity), so the march
// corrects a sample's opacity for its step with one exp2 instead of a pow), read
// with two texel fetches and a linear blend (no filtering needed), with its own
// descriptor set (set 1 of the volume pipelines).
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/renderer.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {
namespace {

constexpr vk::Format kTransferFormat = vk::Format::eR32G32B32A32Sfloat;
// Optical depth stored for an opaque entry (opacity 1): at the finest step (2048 per
// diagonal, exponent 128/2048) the march's 1 - 2^(-512/16) is still 1 in float.
constexpr float kOpaqueDepth = 512.0f;

Status checkEntries(const TransferFunction& t) {
  const std::size_t n = t.entries.size();
  if (n < TransferFunction::kMinEntries || n > TransferFunction::kMaxEntries) {
    return makeError("transfer function: " + std::to_string(n) + " entries, expected " +
                     std::to_string(TransferFunction::kMinEntries) + " to " +
                     std::to_string(TransferFunction::kMaxEntries));
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 4; ++c) {
      const float x = t.entries[i][c];
      if (!(x >= 0.0f && x <= 1.0f))  // also refuses NaN
        return makeError("transfer function: entry " + std::to_string(i) + " has a channel outside [0, 1]");
    }
  }
  return {};
}

// Where in the window (0..1) the table stops being transparent: values at or below the
// entry before the first visible one sample only transparent entries.
float transparentUpTo(const TransferFunction& t) {
  const std::size_t n = t.entries.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (t.entries[i].a > 0.0f) {
      return i == 0 ? -std::numeric_limits<float>::infinity()
                    : static_cast<float>(i - 1) / static_cast<float>(n - 1);
    }
  }
  return std::numeric_limits<float>::infinity();
}

// The texels: colour as given, opacity a as optical depth -log2(1 - a) (in double: exact
// for small a), kOpaqueDepth for a = 1.
std::vector<glm::vec4> texels(const TransferFunction& t) {
  std::vector<glm::vec4> out(t.entries);
  for (glm::vec4& e : out) {
    e.a = e.a < 1.0f ? static_cast<float>(-std::log1p(-static_cast<double>(e.a)) / std::numbers::ln2)
                     : kOpaqueDepth;
  }
  return out;
}

}  // namespace

Result<std::unique_ptr<Renderer::TransferGpu>> Renderer::uploadTransfer(const TransferFunction& t) {
  if (auto st = checkEntries(t); !st) return st.error();
  auto gpu = std::make_unique<TransferGpu>();
  gpu->transparentUpTo = transparentUpTo(t);
  auto img = GpuImage::create1D(ctx_, static_cast<std::uint32_t>(t.entries.size()), kTransferFormat,
                                vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst);
  if (!img) return img.error();
  gpu->table = std::move(img).value();
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "tightly packed RGBA32F texels");
  const std::vector<glm::vec4> data = texels(t);
  if (auto st = uploadImage(ctx_, gpu->table, data.data(), data.size() * sizeof(glm::vec4)); !st)
    return st.error();
  try {
    const vk::DescriptorPoolSize size{vk::DescriptorType::eCombinedImageSampler, 1};
    gpu->pool = vk::raii::DescriptorPool(
        ctx_.device(),
        vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                     .maxSets = 1,
                                     .poolSizeCount = 1,
                                     .pPoolSizes = &size});
    const vk::DescriptorSetLayout layout = *pipelines_->atlasSetLayout;  // one fragment sampler
    gpu->set = std::move(vk::raii::DescriptorSets(
        ctx_.device(),
        vk::DescriptorSetAllocateInfo{
            .descriptorPool = *gpu->pool, .descriptorSetCount = 1, .pSetLayouts = &layout})[0]);
    const vk::DescriptorImageInfo info{*shared_->linear, *gpu->table.view,
                                       vk::ImageLayout::eShaderReadOnlyOptimal};
    ctx_.device().updateDescriptorSets(
        vk::WriteDescriptorSet{.dstSet = *gpu->set,
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &info},
        {});
  } catch (const vk::SystemError& e) {
    return makeError(std::string("transfer function: ") + e.what());
  }
  return gpu;
}

Result<TransferHandle> Renderer::addTransferFunction(const TransferFunction& transfer) {
  auto gpu = uploadTransfer(transfer);
  if (!gpu) return gpu.error();
  countUpload();
  transfers_.push_back(std::move(gpu).value());
  return static_cast<TransferHandle>(transfers_.size() - 1);
}

}  // namespace ts::gfx
