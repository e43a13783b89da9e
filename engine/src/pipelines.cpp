#include "pipelines.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/mesh.hpp"
#include "engine/overlay.hpp"
#include "shaders/mesh.frag.h"
#include "shaders/mesh.vert.h"
#include "shaders/overlay.frag.h"
#include "shaders/overlay.vert.h"
#include "shaders/overlay_line.frag.h"
#include "shaders/overlay_line.vert.h"
#include "shaders/overlay_ring.frag.h"
#include "shaders/text.frag.h"
#include "shaders/text.vert.h"
#include "shaders/video.frag.h"
#include "shaders/video.vert.h"
#include "shaders/volume.frag.h"
#include "shaders/volume.vert.h"
#include "shaders/volume_half.frag.h"
#include "shaders/volume_up.frag.h"

namespace ts::gfx {
namespace {

template <std::size_t N>
vk::raii::ShaderModule module(const vk::raii::Device& dev, const std::uint32_t (&words)[N]) {
  return vk::raii::ShaderModule(
      dev, vk::ShaderModuleCreateInfo{.codeSize = N * sizeof(std::uint32_t), .pCode = words});
}

struct TextVertexLayout {
  float pos[2];
  float uv[2];
  float color[4];
};

enum class Blend { None, Alpha };
enum class Topology { Triangles, WideLines };  // WideLines: line list, line width dynamic

vk::raii::Pipeline build(const vk::raii::Device& dev, const vk::raii::PipelineLayout& layout,
                         const vk::raii::ShaderModule& vs, const vk::raii::ShaderModule& fs,
                         std::span<const vk::VertexInputBindingDescription> bindings,
                         std::span<const vk::VertexInputAttributeDescription> attributes, vk::Format color,
                         bool depthTest, bool depthWrite, Blend blend,
                         vk::CullModeFlags cull = vk::CullModeFlagBits::eNone,
                         vk::Format depthFormat = kDepthFormat,
                         const vk::SpecializationInfo* fragmentConstants = nullptr,
                         Topology topology = Topology::Triangles) {
  const bool lines = topology == Topology::WideLines;
  const std::array stages{vk::PipelineShaderStageCreateInfo{
                              .stage = vk::ShaderStageFlagBits::eVertex, .module = *vs, .pName = "main"},
                          vk::PipelineShaderStageCreateInfo{.stage = vk::ShaderStageFlagBits::eFragment,
                                                            .module = *fs,
                                                            .pName = "main",
                                                            .pSpecializationInfo = fragmentConstants}};
  vk::PipelineVertexInputStateCreateInfo vi{
      .vertexBindingDescriptionCount = static_cast<std::uint32_t>(bindings.size()),
      .pVertexBindingDescriptions = bindings.data(),
      .vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size()),
      .pVertexAttributeDescriptions = attributes.data()};
  vk::PipelineInputAssemblyStateCreateInfo ia{.topology = lines ? vk::PrimitiveTopology::eLineList
                                                                : vk::PrimitiveTopology::eTriangleList};
  vk::PipelineViewportStateCreateInfo vp{.viewportCount = 1, .scissorCount = 1};
  vk::PipelineRasterizationStateCreateInfo rs{.polygonMode = vk::PolygonMode::eFill,
                                              .cullMode = cull,
                                              .frontFace = vk::FrontFace::eCounterClockwise,
                                              .lineWidth = 1.0f};
  vk::PipelineMultisampleStateCreateInfo ms{.rasterizationSamples = vk::SampleCountFlagBits::e1};
  vk::PipelineDepthStencilStateCreateInfo ds{.depthTestEnable = depthTest,
                                             .depthWriteEnable = depthWrite,
                                             .depthCompareOp = vk::CompareOp::eLessOrEqual};
  using CF = vk::ColorComponentFlagBits;
  vk::PipelineColorBlendAttachmentState att{.blendEnable = blend == Blend::Alpha,
                                            .srcColorBlendFactor = vk::BlendFactor::eSrcAlpha,
                                            .dstColorBlendFactor = vk::BlendFactor::eOneMinusSrcAlpha,
                                            .colorBlendOp = vk::BlendOp::eAdd,
                                            .srcAlphaBlendFactor = vk::BlendFactor::eOne,
                                            .dstAlphaBlendFactor = vk::BlendFactor::eOneMinusSrcAlpha,
                                            .alphaBlendOp = vk::BlendOp::eAdd,
                                            .colorWriteMask = CF::eR | CF::eG | CF::eB | CF::eA};
  vk::PipelineColorBlendStateCreateInfo cb{.attachmentCount = 1, .pAttachments = &att};
  const std::array dyn{vk::DynamicState::eViewport, vk::DynamicState::eScissor, vk::DynamicState::eLineWidth};
  vk::PipelineDynamicStateCreateInfo dy{
      .dynamicStateCount = static_cast<std::uint32_t>(dyn.size()) - (lines ? 0 : 1),
      .pDynamicStates = dyn.data()};
  vk::PipelineRenderingCreateInfo rendering{
      .colorAttachmentCount = 1, .pColorAttachmentFormats = &color, .depthAttachmentFormat = depthFormat};
  vk::GraphicsPipelineCreateInfo gp{.pNext = &rendering,
                                    .stageCount = static_cast<std::uint32_t>(stages.size()),
                                    .pStages = stages.data(),
                                    .pVertexInputState = &vi,
                                    .pInputAssemblyState = &ia,
                                    .pViewportState = &vp,
                                    .pRasterizationState = &rs,
                                    .pMultisampleState = &ms,
                                    .pDepthStencilState = &ds,
                                    .pColorBlendState = &cb,
                                    .pDynamicState = &dy,
                                    .layout = *layout};
  return vk::raii::Pipeline(dev, nullptr, gp);
}

vk::raii::DescriptorSetLayout samplerSetLayout(const vk::raii::Device& dev, std::uint32_t count) {
  std::array<vk::DescriptorSetLayoutBinding, 2> b{};
  for (std::uint32_t i = 0; i < count; ++i) {
    b[i] = vk::DescriptorSetLayoutBinding{.binding = i,
                                          .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                          .descriptorCount = 1,
                                          .stageFlags = vk::ShaderStageFlagBits::eFragment};
  }
  return vk::raii::DescriptorSetLayout(
      dev, vk::DescriptorSetLayoutCreateInfo{.bindingCount = count, .pBindings = b.data()});
}

vk::raii::PipelineLayout pipelineLayout(const vk::raii::Device& dev, const vk::DescriptorSetLayout* set,
                                        std::uint32_t pushBytes, vk::ShaderStageFlags pushStages,
                                        std::uint32_t setCount = 1) {
  vk::PushConstantRange range{.stageFlags = pushStages, .offset = 0, .size = pushBytes};
  return vk::raii::PipelineLayout(dev, vk::PipelineLayoutCreateInfo{.setLayoutCount = set ? setCount : 0u,
                                                                    .pSetLayouts = set,
                                                                    .pushConstantRangeCount = 1,
                                                                    .pPushConstantRanges = &range});
}

}  // namespace

Pipelines Pipelines::create(const Context& ctx, vk::Format colorFormat) {
  const auto& dev = ctx.device();
  Pipelines p;
  using SS = vk::ShaderStageFlagBits;
  p.videoSetLayout = samplerSetLayout(dev, 2);
  p.atlasSetLayout = samplerSetLayout(dev, 1);
  const vk::DescriptorSetLayout videoSet = *p.videoSetLayout, atlasSet = *p.atlasSetLayout;
  p.videoLayout = pipelineLayout(dev, &videoSet, sizeof(VideoPush), SS::eFragment);
  p.meshLayout = pipelineLayout(dev, nullptr, sizeof(MeshPush), SS::eVertex | SS::eFragment);
  p.overlayLayout = pipelineLayout(dev, nullptr, sizeof(ViewportPush), SS::eVertex);
  p.textLayout = pipelineLayout(dev, &atlasSet, sizeof(ViewportPush), SS::eVertex);
  // The volume's two samplers, then one sampler each: the transfer function, the half-resolution image.
  const std::array volumeSets{videoSet, atlasSet, atlasSet};
  p.volumeLayout = pipelineLayout(dev, volumeSets.data(), sizeof(VolumePush), SS::eVertex | SS::eFragment, 2);
  p.volumeUpLayout =
      pipelineLayout(dev, volumeSets.data(), sizeof(VolumePush), SS::eVertex | SS::eFragment, 3);
  p.colorFormat = colorFormat;

  const auto videoVs = module(dev, spv_video_vert), videoFs = module(dev, spv_video_frag);
  const auto meshVs = module(dev, spv_mesh_vert), meshFs = module(dev, spv_mesh_frag);
  const auto ovVs = module(dev, spv_overlay_vert), ovFs = module(dev, spv_overlay_frag);
  const auto txVs = module(dev, spv_text_vert), txFs = module(dev, spv_text_frag);

  p.video = build(dev, p.videoLayout, videoVs, videoFs, {}, {}, colorFormat, false, false, Blend::None);

  const std::array meshBinding{
      vk::VertexInputBindingDescription{0, sizeof(MeshVertex), vk::VertexInputRate::eVertex}};
  const std::array meshAttr{
      vk::VertexInputAttributeDescription{0, 0, vk::Format::eR32G32B32Sfloat, offsetof(MeshVertex, position)},
      vk::VertexInputAttributeDescription{1, 0, vk::Format::eR32G32B32Sfloat, offsetof(MeshVertex, normal)},
      vk::VertexInputAttributeDescription{2, 0, vk::Format::eR32G32B32A32Sfloat,
                                          offsetof(MeshVertex, color)}};
  p.meshOpaque =
      build(dev, p.meshLayout, meshVs, meshFs, meshBinding, meshAttr, colorFormat, true, true, Blend::None);
  p.meshTranslucent =
      build(dev, p.meshLayout, meshVs, meshFs, meshBinding, meshAttr, colorFormat, true, false, Blend::Alpha);

  const std::array ovBinding{
      vk::VertexInputBindingDescription{0, sizeof(OverlayVertex), vk::VertexInputRate::eVertex}};
  const std::array ovAttr{vk::VertexInputAttributeDescription{0, 0, vk::Format::eR32G32B32Sfloat,
                                                              offsetof(OverlayVertex, position)},
                          vk::VertexInputAttributeDescription{1, 0, vk::Format::eR32G32B32A32Sfloat,
                                                              offsetof(OverlayVertex, color)},
                          vk::VertexInputAttributeDescription{2, 0, vk::Format::eR32G32B32A32Sfloat,
                                                              offsetof(OverlayVertex, edge)}};
  p.overlayFlat =
      build(dev, p.overlayLayout, ovVs, ovFs, ovBinding, ovAttr, colorFormat, false, false, Blend::Alpha);
  p.overlayDepth =
      build(dev, p.overlayLayout, ovVs, ovFs, ovBinding, ovAttr, colorFormat, true, false, Blend::Alpha);

  const auto lineVs = module(dev, spv_overlay_line_vert), lineFs = module(dev, spv_overlay_line_frag);
  const auto ringFs = module(dev, spv_overlay_ring_frag);
  const std::array lineBinding{
      vk::VertexInputBindingDescription{0, sizeof(OverlayLineVertex), vk::VertexInputRate::eVertex}};
  const std::array lineAttr{vk::VertexInputAttributeDescription{0, 0, vk::Format::eR32G32B32Sfloat,
                                                                offsetof(OverlayLineVertex, position)},
                            vk::VertexInputAttributeDescription{1, 0, vk::Format::eR32G32B32A32Sfloat,
                                                                offsetof(OverlayLineVertex, color)},
                            vk::VertexInputAttributeDescription{2, 0, vk::Format::eR32G32B32A32Sfloat,
                                                                offsetof(OverlayLineVertex, frame)},
                            vk::VertexInputAttributeDescription{3, 0, vk::Format::eR32G32Sfloat,
                                                                offsetof(OverlayLineVertex, extent)}};
  for (const bool depth : {false, true}) {
    auto& quads = depth ? p.overlayLineQuadsDepth : p.overlayLineQuadsFlat;
    quads = build(dev, p.overlayLayout, lineVs, lineFs, lineBinding, lineAttr, colorFormat, depth, false,
                  Blend::Alpha);
    if (ctx.wideLines()) {
      auto& wide = depth ? p.overlayLineDepth : p.overlayLineFlat;
      wide = build(dev, p.overlayLayout, lineVs, lineFs, lineBinding, lineAttr, colorFormat, depth, false,
                   Blend::Alpha, vk::CullModeFlagBits::eNone, kDepthFormat, nullptr, Topology::WideLines);
    }
    auto& ring = depth ? p.overlayRingDepth : p.overlayRingFlat;
    ring =
        build(dev, p.overlayLayout, ovVs, ringFs, ovBinding, ovAttr, colorFormat, depth, false, Blend::Alpha);
  }

  const std::array txBinding{
      vk::VertexInputBindingDescription{0, sizeof(TextVertexLayout), vk::VertexInputRate::eVertex}};
  const std::array txAttr{
      vk::VertexInputAttributeDescription{0, 0, vk::Format::eR32G32Sfloat, offsetof(TextVertexLayout, pos)},
      vk::VertexInputAttributeDescription{1, 0, vk::Format::eR32G32Sfloat, offsetof(TextVertexLayout, uv)},
      vk::VertexInputAttributeDescription{2, 0, vk::Format::eR32G32B32A32Sfloat,
                                          offsetof(TextVertexLayout, color)}};
  p.text = build(dev, p.textLayout, txVs, txFs, txBinding, txAttr, colorFormat, false, false, Blend::Alpha);
  return p;
}

std::array<vk::raii::Pipeline, 9> Pipelines::nullVolumePipelines() {
  return {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
}

const vk::raii::Pipeline& Pipelines::volumePipeline(const Context& ctx, VolumePass pass, int mode) {
  // Volumes: the box's far faces (front-facing in Vulkan's terms for the box's inward winding, see
  // volume.vert), so rays are found with the camera outside or inside the box. The mode is a
  // specialization constant: the compiler drops the other modes' code (lavapipe runs both sides
  // of every branch under a mask, so that code would cost every pixel).
  auto& slot = volumePipelines[volumePipelineIndex(pass, mode)];
  if (*slot) return slot;
  const auto& dev = ctx.device();
  const std::array<int, 2> constants{mode, kVolumeBlock};
  const std::array entries{
      vk::SpecializationMapEntry{.constantID = 0, .offset = 0, .size = sizeof(int)},
      vk::SpecializationMapEntry{.constantID = 2, .offset = sizeof(int), .size = sizeof(int)}};
  const vk::SpecializationInfo spec{.mapEntryCount = 2,
                                    .pMapEntries = entries.data(),
                                    .dataSize = sizeof(constants),
                                    .pData = constants.data()};
  const auto vs = module(dev, spv_volume_vert);
  if (pass == VolumePass::Full) {
    const auto fs = module(dev, spv_volume_frag);
    slot = build(dev, volumeLayout, vs, fs, {}, {}, colorFormat, false, false, Blend::Alpha,
                 vk::CullModeFlagBits::eBack, kDepthFormat, &spec);
  } else if (pass == VolumePass::Half) {
    // Half resolution into its own RGBA16F image (no depth, no blending).
    const auto fs = module(dev, spv_volume_half_frag);
    slot = build(dev, volumeLayout, vs, fs, {}, {}, kVolumeHalfFormat, false, false, Blend::None,
                 vk::CullModeFlagBits::eBack, vk::Format::eUndefined, &spec);
  } else {
    // Full resolution over the target: upsample the half-resolution image, re-march where it is not smooth.
    const auto fs = module(dev, spv_volume_up_frag);
    slot = build(dev, volumeUpLayout, vs, fs, {}, {}, colorFormat, false, false, Blend::Alpha,
                 vk::CullModeFlagBits::eBack, kDepthFormat, &spec);
  }
  return slot;
}

}  // namespace ts::gfx
