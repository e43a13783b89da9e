#include "engine/renderer.hpp"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "core/log.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {

using S = vk::PipelineStageFlagBits2;
using A = vk::AccessFlagBits2;

Result<bool> ensureCapacity(const Context& ctx, FrameSlot& slot, GpuBuffer& buffer, vk::DeviceSize bytes,
                            vk::BufferUsageFlags usage) {
  if (*buffer.buffer && buffer.size >= bytes) return false;
  const vk::DeviceSize capacity =
      std::max<vk::DeviceSize>({bytes, buffer.size * 2, kInitialVertexBufferBytes});
  auto next = GpuBuffer::createMapped(ctx, capacity, usage);
  if (!next) return next.error();
  if (*buffer.buffer) slot.retiredBuffers.push_back(std::move(buffer));
  buffer = std::move(next).value();
  return true;
}

namespace {

// The slot's depth buffer at the target's extent; true when it allocated.
Result<bool> ensureDepth(const Context& ctx, FrameSlot& slot, vk::Extent2D ext) {
  if (*slot.depth.image && slot.depthExtent == ext) return false;
  auto depth = GpuImage::create2D(ctx, ext, kDepthFormat, vk::ImageUsageFlagBits::eDepthStencilAttachment,
                                  vk::ImageAspectFlagBits::eDepth);
  if (!depth) return depth.error();
  if (*slot.depth.image) slot.retiredImages.push_back(std::move(slot.depth));
  slot.depth = std::move(depth).value();
  slot.depthExtent = ext;
  return true;
}

// What a slot needs whatever it draws, created with it: the depth buffer of the
// target's size and the vertex buffers at their initial size. A slot first used
// late (the scan view draws only when it changes) then allocates nothing.
Status createSlotBuffers(const Context& ctx, const RenderTarget& target, FrameSlot& slot) {
  const vk::Extent2D ext = target.extent();
  if (ext.width > 0 && ext.height > 0) {  // a minimised window has none yet: made on its first frame
    if (auto depth = ensureDepth(ctx, slot, ext); !depth) return depth.error();
  }
  for (GpuBuffer* b : {&slot.overlayVertices, &slot.textVertices, &slot.translucentVertices}) {
    auto buffer =
        GpuBuffer::createMapped(ctx, kInitialVertexBufferBytes, vk::BufferUsageFlagBits::eVertexBuffer);
    if (!buffer) return buffer.error();
    *b = std::move(buffer).value();
  }
  return {};
}

}  // namespace

Renderer::Renderer(const Context& ctx, RenderTarget& target) : ctx_(ctx), target_(target) {}

Renderer::~Renderer() { waitIdle(); }

void Renderer::waitIdle() {
  if (*ctx_.device()) ctx_.device().waitIdle();
}

Status Renderer::waitLastFrame() {
  if (frameNumber_ == 0) return {};
  const FrameSlot& slot = *slots_[(frameNumber_ - 1) % kFramesInFlight];
  if (!slot.submitted) return {};
  try {
    const auto r = ctx_.device().waitForFences(*slot.fence, VK_TRUE, UINT64_MAX);
    if (r != vk::Result::eSuccess) return makeError("waiting for a frame fence failed: " + vk::to_string(r));
  } catch (const vk::SystemError& e) {
    return makeError(std::string("waiting for a frame fence failed: ") + e.what());
  }
  return {};
}

Result<std::unique_ptr<Renderer>> Renderer::create(const Context& ctx, RenderTarget& target,
                                                   const Intrinsics& camera) {
  std::unique_ptr<Renderer> r(new Renderer(ctx, target));
  r->camera_ = camera;
  r->maxLineWidth_ = ctx.physicalDevice().getProperties().limits.lineWidthRange[1];
  r->scratch_ = std::make_unique<Scratch>();
  try {
    r->pipelines_ = std::make_unique<Pipelines>(Pipelines::create(ctx, target.format()));
    r->shared_ = std::make_unique<SharedImages>();
    auto& sh = *r->shared_;
    sh.linear = vk::raii::Sampler(ctx.device(),
                                  vk::SamplerCreateInfo{.magFilter = vk::Filter::eLinear,
                                                        .minFilter = vk::Filter::eLinear,
                                                        .mipmapMode = vk::SamplerMipmapMode::eNearest,
                                                        .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                                        .addressModeV = vk::SamplerAddressMode::eClampToEdge,
                                                        .addressModeW = vk::SamplerAddressMode::eClampToEdge,
                                                        .maxLod = 0.0f});
    auto dummy = GpuImage::create2D(ctx, {1, 1}, vk::Format::eR8G8B8A8Unorm,
                                    vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
                                    vk::ImageAspectFlagBits::eColor);
    if (!dummy) return dummy.error();
    sh.dummy = std::move(dummy).value();
    const std::uint8_t black[4] = {0, 0, 0, 255};
    if (auto st = uploadImage(ctx, sh.dummy, black, 4); !st) return st.error();

    const std::array sizes{
        vk::DescriptorPoolSize{vk::DescriptorType::eCombinedImageSampler, 2 * kFramesInFlight + 1}};
    r->descriptorPool_ = vk::raii::DescriptorPool(
        ctx.device(),
        vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                     .maxSets = kFramesInFlight + 1,
                                     .poolSizeCount = static_cast<std::uint32_t>(sizes.size()),
                                     .pPoolSizes = sizes.data()});
    const vk::DescriptorSetLayout atlasLayout = *r->pipelines_->atlasSetLayout;
    r->atlasSet_ = std::move(vk::raii::DescriptorSets(
        ctx.device(),
        vk::DescriptorSetAllocateInfo{
            .descriptorPool = *r->descriptorPool_, .descriptorSetCount = 1, .pSetLayouts = &atlasLayout})[0]);

    for (std::uint32_t i = 0; i < kFramesInFlight; ++i) {
      auto slot = std::make_unique<FrameSlot>();
      slot->pool = vk::raii::CommandPool(
          ctx.device(), vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                                  .queueFamilyIndex = ctx.queueFamily()});
      slot->cb = std::move(vk::raii::CommandBuffers(
          ctx.device(), vk::CommandBufferAllocateInfo{.commandPool = *slot->pool,
                                                      .level = vk::CommandBufferLevel::ePrimary,
                                                      .commandBufferCount = 1})[0]);
      slot->fence =
          vk::raii::Fence(ctx.device(), vk::FenceCreateInfo{.flags = vk::FenceCreateFlagBits::eSignaled});
      slot->acquired = vk::raii::Semaphore(ctx.device(), vk::SemaphoreCreateInfo{});
      const vk::DescriptorSetLayout videoLayout = *r->pipelines_->videoSetLayout;
      slot->videoSet = std::move(vk::raii::DescriptorSets(
          ctx.device(), vk::DescriptorSetAllocateInfo{.descriptorPool = *r->descriptorPool_,
                                                      .descriptorSetCount = 1,
                                                      .pSetLayouts = &videoLayout})[0]);
      const vk::DescriptorImageInfo img{*sh.linear, *sh.dummy.view, vk::ImageLayout::eShaderReadOnlyOptimal};
      const std::array writes{
          vk::WriteDescriptorSet{.dstSet = *slot->videoSet,
                                 .dstBinding = 0,
                                 .descriptorCount = 1,
                                 .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                 .pImageInfo = &img},
          vk::WriteDescriptorSet{.dstSet = *slot->videoSet,
                                 .dstBinding = 1,
                                 .descriptorCount = 1,
                                 .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                 .pImageInfo = &img}};
      ctx.device().updateDescriptorSets(writes, {});
      if (auto st = createSlotBuffers(ctx, target, *slot); !st) return st.error();
      slot->slabCopies.reserve(kMaxSlabCopies);
      r->slots_.push_back(std::move(slot));
    }
    const vk::DescriptorImageInfo img{*sh.linear, *sh.dummy.view, vk::ImageLayout::eShaderReadOnlyOptimal};
    ctx.device().updateDescriptorSets(
        vk::WriteDescriptorSet{.dstSet = *r->atlasSet_,
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &img},
        {});
  } catch (const vk::SystemError& e) {
    return makeError(std::string("renderer set-up failed: ") + e.what());
  }
  auto none = r->uploadTransfer(TransferFunction{{glm::vec4(0.0f), glm::vec4(0.0f)}});
  if (!none) return none.error();
  r->noTransfer_ = std::move(none).value();
  auto font = FontAtlas::load(FontAtlas::defaultFont());
  if (!font) return font.error();
  r->font_ = std::move(font).value();
  return r;
}

Result<MeshHandle> Renderer::addMesh(const MeshData& mesh) {
  if (mesh.vertices.empty() || mesh.indices.empty()) return makeError("mesh: no triangles");
  for (const auto i : mesh.indices) {
    if (i >= mesh.vertices.size())
      return makeError("mesh: index " + std::to_string(i) + " beyond the vertices");
  }
  auto gpu = std::make_unique<MeshGpu>();
  auto vb = uploadBuffer(ctx_, mesh.vertices.data(), mesh.vertices.size() * sizeof(MeshVertex),
                         vk::BufferUsageFlagBits::eVertexBuffer);
  if (!vb) return vb.error();
  auto ib = uploadBuffer(ctx_, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                         vk::BufferUsageFlagBits::eIndexBuffer);
  if (!ib) return ib.error();
  gpu->vertices = std::move(vb).value();
  gpu->indices = std::move(ib).value();
  gpu->indexCount = static_cast<std::uint32_t>(mesh.indices.size());
  gpu->opaque = std::all_of(mesh.vertices.begin(), mesh.vertices.end(),
                            [](const MeshVertex& v) { return v.color.a >= 1.0f; });
  gpu->cpu = mesh;
  countUpload();
  meshes_.push_back(std::move(gpu));
  return static_cast<MeshHandle>(meshes_.size() - 1);
}

Status Renderer::ensureAtlas() {
  if (!font_->dirty() && shared_->atlasValid) return {};
  waitIdle();  // rare (a text size's first use, a glyph outside ASCII): frames in flight may sample the atlas
  auto& sh = *shared_;
  if (!sh.atlasValid) {
    auto img = GpuImage::create2D(
        ctx_, {static_cast<std::uint32_t>(font_->size()), static_cast<std::uint32_t>(font_->size())},
        vk::Format::eR8G8B8A8Unorm, vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
        vk::ImageAspectFlagBits::eColor);
    if (!img) return img.error();
    sh.atlas = std::move(img).value();
    const vk::DescriptorImageInfo info{*sh.linear, *sh.atlas.view, vk::ImageLayout::eShaderReadOnlyOptimal};
    ctx_.device().updateDescriptorSets(
        vk::WriteDescriptorSet{.dstSet = *atlasSet_,
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &info},
        {});
    auto staging =
        GpuBuffer::createMapped(ctx_, font_->pixels().size(), vk::BufferUsageFlagBits::eTransferSrc);
    if (!staging) return staging.error();
    sh.atlasStaging = std::move(staging).value();
    sh.atlasValid = true;
    countAllocation();
  }
  std::memcpy(sh.atlasStaging.mapped, font_->pixels().data(), font_->pixels().size());
  if (auto st = uploadImage(ctx_, sh.atlas, sh.atlasStaging); !st) return st;
  font_->clearDirty();
  return {};
}

Status Renderer::prepareSlot(FrameSlot& slot, const FrameContent& frame) {
  // Depth buffer of the target's size.
  const vk::Extent2D ext = target_.extent();
  auto depthMade = ensureDepth(ctx_, slot, ext);
  if (!depthMade) return depthMade.error();
  if (*depthMade) countAllocation();
  if (frame.video != nullptr) {
    // Same size and no undistortion: copy the frame into the target, no full-screen pass.
    const bool direct = static_cast<std::uint32_t>(frame.video->cols) == ext.width &&
                        static_cast<std::uint32_t>(frame.video->rows) == ext.height &&
                        !(frame.undistortVideo && shared_->hasRemap) && target_.acceptsCopies();
    if (auto st = uploadVideo(slot, *frame.video, direct); !st) return st;
  }
  for (const auto& v : frame.volumes) {
    if (v.volume >= volumes_.size())
      return makeError("volume handle " + std::to_string(v.volume) + " is not known");
    if (v.transfer && *v.transfer >= transfers_.size())
      return makeError("transfer function handle " + std::to_string(*v.transfer) + " is not known");
    if (v.mode == VolumeMode::Direct && !v.transfer)
      return makeError("volume: direct volume rendering needs a transfer function");
  }
  if (auto st = ensureVolumeResources(slot, frame); !st) return st;
  auto& sc = *scratch_;
  // Translucent triangles from every translucent draw, in camera space, sorted far to near.
  sc.triangles.clear();
  sc.keys.clear();
  for (const auto& d : frame.meshes) {
    if (d.mesh >= meshes_.size()) return makeError("mesh handle " + std::to_string(d.mesh) + " is not known");
    const MeshGpu& m = *meshes_[d.mesh];
    if (m.opaque && d.tint.a >= 1.0f) continue;
    const glm::mat3 normalMat(d.model);
    for (std::size_t t = 0; t + 2 < m.cpu.indices.size(); t += 3) {
      const auto first = static_cast<std::uint32_t>(sc.triangles.size());
      float depth = 0;
      for (int k = 0; k < 3; ++k) {
        const MeshVertex& v = m.cpu.vertices[m.cpu.indices[t + static_cast<std::size_t>(k)]];
        const glm::vec3 p = glm::vec3(d.model * glm::vec4(v.position, 1.0f));
        sc.triangles.push_back({p, normalMat * v.normal, v.color * d.tint});
        depth += p.z;
      }
      sc.keys.push_back({depth / 3.0f, first});
    }
  }
  std::sort(sc.keys.begin(), sc.keys.end(),
            [](const TriangleKey& a, const TriangleKey& b) { return a.depth > b.depth; });
  sc.sorted.clear();
  for (const auto& k : sc.keys)
    sc.sorted.insert(sc.sorted.end(), sc.triangles.begin() + k.first, sc.triangles.begin() + k.first + 3);
  slot.translucentVertexCount = static_cast<std::uint32_t>(sc.sorted.size());
  if (!sc.sorted.empty()) {
    auto grown = ensureCapacity(ctx_, slot, slot.translucentVertices, sc.sorted.size() * sizeof(MeshVertex),
                                vk::BufferUsageFlagBits::eVertexBuffer);
    if (!grown) return grown.error();
    if (*grown) countAllocation();
    std::memcpy(slot.translucentVertices.mapped, sc.sorted.data(), sc.sorted.size() * sizeof(MeshVertex));
  }
  if (auto st = uploadOverlay(slot, frame.overlay); !st) return st;
  // Text: lay out (may add glyphs to the atlas), then upload the atlas if it changed.
  sc.text.clear();
  for (const auto& t : frame.overlay.texts()) {
    sc.quads.clear();
    font_->layout(t.text, t.sizePx, t.baseline, sc.quads);
    for (const auto& q : sc.quads) {
      const TextVertex v00{q.p0, q.uv0, t.color}, v11{q.p1, q.uv1, t.color};
      const TextVertex v10{{q.p1.x, q.p0.y}, {q.uv1.x, q.uv0.y}, t.color},
          v01{{q.p0.x, q.p1.y}, {q.uv0.x, q.uv1.y}, t.color};
      sc.text.insert(sc.text.end(), {v00, v10, v11, v00, v11, v01});
    }
  }
  slot.textVertexCount = static_cast<std::uint32_t>(sc.text.size());
  if (!sc.text.empty()) {
    if (auto st = ensureAtlas(); !st) return st;
    auto grown = ensureCapacity(ctx_, slot, slot.textVertices, sc.text.size() * sizeof(TextVertex),
                                vk::BufferUsageFlagBits::eVertexBuffer);
    if (!grown) return grown.error();
    if (*grown) countAllocation();
    std::memcpy(slot.textVertices.mapped, sc.text.data(), sc.text.size() * sizeof(TextVertex));
  }
  return {};
}

void Renderer::record(FrameSlot& slot, const TargetImage& image, FrameContent& frame, bool readback) {
  const auto& cb = slot.cb;
  const auto& pl = *pipelines_;
  const vk::Extent2D ext = target_.extent();
  cb.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  recordVolumeSlabs(slot);

  const bool directVideo = frame.video != nullptr && slot.videoUploadPending && slot.videoDirect;
  if (slot.videoUploadPending && !slot.videoDirect) {
    transition(cb, *slot.video.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eTransferDstOptimal, S::eFragmentShader, A::eNone, S::eCopy,
               A::eTransferWrite);
    const vk::BufferImageCopy region{.bufferOffset = 0,
                                     .bufferRowLength = 0,
                                     .bufferImageHeight = 0,
                                     .imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                     .imageOffset = {0, 0, 0},
                                     .imageExtent = slot.video.extent};
    cb.copyBufferToImage(*slot.videoStaging.buffer, *slot.video.image, vk::ImageLayout::eTransferDstOptimal,
                         region);
    transition(cb, *slot.video.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferDstOptimal,
               vk::ImageLayout::eShaderReadOnlyOptimal, S::eCopy, A::eTransferWrite, S::eFragmentShader,
               A::eShaderSampledRead);
    slot.videoUploadPending = false;
  }

  if (directVideo) {
    transition(cb, image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eTransferDstOptimal, S::eColorAttachmentOutput | S::eCopy, A::eNone, S::eCopy,
               A::eTransferWrite);
    const vk::BufferImageCopy region{.bufferOffset = 0,
                                     .bufferRowLength = 0,
                                     .bufferImageHeight = 0,
                                     .imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                     .imageOffset = {0, 0, 0},
                                     .imageExtent = {ext.width, ext.height, 1}};
    cb.copyBufferToImage(*slot.videoStaging.buffer, image.image, vk::ImageLayout::eTransferDstOptimal,
                         region);
    transition(cb, image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferDstOptimal,
               vk::ImageLayout::eColorAttachmentOptimal, S::eCopy, A::eTransferWrite,
               S::eColorAttachmentOutput, A::eColorAttachmentWrite | A::eColorAttachmentRead);
    slot.videoUploadPending = false;
  } else {
    transition(cb, image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
               vk::ImageLayout::eColorAttachmentOptimal, S::eColorAttachmentOutput | S::eCopy, A::eNone,
               S::eColorAttachmentOutput, A::eColorAttachmentWrite | A::eColorAttachmentRead);
  }
  transition(cb, *slot.depth.image, vk::ImageAspectFlagBits::eDepth, vk::ImageLayout::eUndefined,
             vk::ImageLayout::eDepthAttachmentOptimal, S::eEarlyFragmentTests | S::eLateFragmentTests,
             A::eNone, S::eEarlyFragmentTests | S::eLateFragmentTests,
             A::eDepthStencilAttachmentWrite | A::eDepthStencilAttachmentRead);

  recordVolumeHalf(slot, frame);

  const auto& cc = frame.clearColor;
  vk::RenderingAttachmentInfo color{
      .imageView = image.view,
      .imageLayout = vk::ImageLayout::eColorAttachmentOptimal,
      .loadOp = directVideo ? vk::AttachmentLoadOp::eLoad : vk::AttachmentLoadOp::eClear,
      .storeOp = vk::AttachmentStoreOp::eStore,
      .clearValue = vk::ClearValue{
          .color = vk::ClearColorValue{.float32 = std::array<float, 4>{cc.r, cc.g, cc.b, cc.a}}}};
  // Only meshes and depth-tested overlay items read depth (volumes do not): without them its
  // clear would be a full-screen pass for nothing.
  const auto& batches = frame.overlay.batches();
  const bool depthRead =
      !frame.meshes.empty() ||
      std::any_of(batches.begin(), batches.end(), [](const OverlayBatch& b) { return b.depthTest; });
  vk::RenderingAttachmentInfo depth{
      .imageView = *slot.depth.view,
      .imageLayout = vk::ImageLayout::eDepthAttachmentOptimal,
      .loadOp = depthRead ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eDontCare,
      .storeOp = vk::AttachmentStoreOp::eDontCare,
      .clearValue = vk::ClearValue{.depthStencil = vk::ClearDepthStencilValue{1.0f, 0}}};
  cb.beginRendering(vk::RenderingInfo{.renderArea = {{0, 0}, ext},
                                      .layerCount = 1,
                                      .colorAttachmentCount = 1,
                                      .pColorAttachments = &color,
                                      .pDepthAttachment = &depth});
  cb.setViewport(
      0, vk::Viewport{0.0f, 0.0f, static_cast<float>(ext.width), static_cast<float>(ext.height), 0.0f, 1.0f});
  cb.setScissor(0, vk::Rect2D{{0, 0}, ext});
  const float viewport[2] = {static_cast<float>(ext.width), static_cast<float>(ext.height)};

  // 1. Video (the clear colour already fills the target when there is none).
  if (frame.video != nullptr && slot.hasVideo && !directVideo) {
    VideoPush push{};
    std::memcpy(push.clearColor, &cc, sizeof(push.clearColor));
    push.viewport[0] = viewport[0];
    push.viewport[1] = viewport[1];
    push.mode = frame.undistortVideo && shared_->hasRemap ? 2 : 1;
    cb.bindPipeline(vk::PipelineBindPoint::eGraphics, *pl.video);
    cb.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pl.videoLayout, 0, *slot.videoSet, {});
    cb.pushConstants<VideoPush>(*pl.videoLayout, vk::ShaderStageFlagBits::eFragment, 0, push);
    cb.draw(3, 1, 0, 0);
  }

  // 2. Meshes: opaque with depth writes, then the sorted translucent triangles.
  MeshPush mp{};
  const glm::mat4 proj = projectionMatrix(camera_);
  const float projA[4] = {proj[0][0], proj[2][0], proj[1][1], proj[2][1]},
              projB[4] = {proj[2][2], proj[3][2], 0.0f, 0.0f};
  std::memcpy(mp.projA, projA, sizeof(projA));
  std::memcpy(mp.projB, projB, sizeof(projB));
  const auto& lighting = frame.lighting;
  const float light[4] = {lighting.referenceMm, lighting.ambient, lighting.specular, lighting.shininess};
  std::memcpy(mp.light, light, sizeof(light));
  const auto stages = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
  bool boundOpaque = false;
  for (const auto& d : frame.meshes) {
    const MeshGpu& m = *meshes_[d.mesh];
    if (!m.opaque || d.tint.a < 1.0f) continue;
    if (!boundOpaque) {
      cb.bindPipeline(vk::PipelineBindPoint::eGraphics, *pl.meshOpaque);
      boundOpaque = true;
    }
    std::memcpy(mp.model, &d.model, sizeof(mp.model));
    std::memcpy(mp.tint, &d.tint, sizeof(mp.tint));
    cb.pushConstants<MeshPush>(*pl.meshLayout, stages, 0, mp);
    cb.bindVertexBuffers(0, *m.vertices.buffer, vk::DeviceSize{0});
    cb.bindIndexBuffer(*m.indices.buffer, 0, vk::IndexType::eUint32);
    cb.drawIndexed(m.indexCount, 1, 0, 0, 0);
  }
  if (slot.translucentVertexCount > 0) {
    cb.bindPipeline(vk::PipelineBindPoint::eGraphics, *pl.meshTranslucent);
    const glm::mat4 identity(1.0f);
    const glm::vec4 one(1.0f);
    std::memcpy(mp.model, &identity, sizeof(mp.model));
    std::memcpy(mp.tint, &one, sizeof(mp.tint));
    cb.pushConstants<MeshPush>(*pl.meshLayout, stages, 0, mp);
    cb.bindVertexBuffers(0, *slot.translucentVertices.buffer, vk::DeviceSize{0});
    cb.draw(slot.translucentVertexCount, 1, 0, 0);
  }

  recordVolumes(slot, frame);

  // 3. Vector overlay, in the order items were added.
  recordOverlay(slot, frame.overlay);
  const ViewportPush vpush{{viewport[0], viewport[1]}};
  // 4. Text.
  if (slot.textVertexCount > 0) {
    cb.bindPipeline(vk::PipelineBindPoint::eGraphics, *pl.text);
    cb.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pl.textLayout, 0, *atlasSet_, {});
    cb.pushConstants<ViewportPush>(*pl.textLayout, vk::ShaderStageFlagBits::eVertex, 0, vpush);
    cb.bindVertexBuffers(0, *slot.textVertices.buffer, vk::DeviceSize{0});
    cb.draw(slot.textVertexCount, 1, 0, 0);
  }
  cb.endRendering();

  const vk::ImageLayout finalLayout = target_.finalLayout();
  if (readback) {
    transition(cb, image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eColorAttachmentOptimal,
               vk::ImageLayout::eTransferSrcOptimal, S::eColorAttachmentOutput, A::eColorAttachmentWrite,
               S::eCopy, A::eTransferRead);
    const vk::BufferImageCopy region{.bufferOffset = 0,
                                     .bufferRowLength = ext.width,
                                     .bufferImageHeight = ext.height,
                                     .imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                     .imageOffset = {0, 0, 0},
                                     .imageExtent = {ext.width, ext.height, 1}};
    cb.copyImageToBuffer(image.image, vk::ImageLayout::eTransferSrcOptimal, *slot.readback.buffer, region);
    const vk::BufferMemoryBarrier2 toHost{.srcStageMask = S::eCopy,
                                          .srcAccessMask = A::eTransferWrite,
                                          .dstStageMask = S::eHost,
                                          .dstAccessMask = A::eHostRead,
                                          .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .buffer = *slot.readback.buffer,
                                          .offset = 0,
                                          .size = VK_WHOLE_SIZE};
    cb.pipelineBarrier2(vk::DependencyInfo{.bufferMemoryBarrierCount = 1, .pBufferMemoryBarriers = &toHost});
    if (finalLayout != vk::ImageLayout::eTransferSrcOptimal) {
      transition(cb, image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferSrcOptimal,
                 finalLayout, S::eCopy, A::eNone, S::eNone, A::eNone);
    }
  } else {
    const bool present = finalLayout == vk::ImageLayout::ePresentSrcKHR;
    transition(cb, image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eColorAttachmentOptimal,
               finalLayout, S::eColorAttachmentOutput, A::eColorAttachmentWrite,
               present ? S::eNone : S::eCopy, present ? A::eNone : A::eTransferRead);
  }
  cb.end();
}

Status Renderer::submitFrame(FrameContent& frame, bool readback, bool* rendered, FrameSlot** used) {
  if (rendered) *rendered = false;
  try {
    FrameSlot& slot = *slots_[frameNumber_ % kFramesInFlight];
    if (slot.submitted) {
      const auto r = ctx_.device().waitForFences(*slot.fence, VK_TRUE, UINT64_MAX);
      if (r != vk::Result::eSuccess)
        return makeError("waiting for a frame fence failed: " + vk::to_string(r));
    }
    slot.retiredBuffers.clear();  // their last use was this slot's previous frame, now finished
    slot.retiredImages.clear();

    frame.overlay.setCamera(camera_);
    auto acquired =
        target_.acquire(static_cast<std::uint32_t>(frameNumber_ % kFramesInFlight), *slot.acquired);
    if (!acquired) return acquired.error();
    if (!acquired->has_value()) return {};  // minimised or swapchain recreated: no frame this time
    const TargetImage image = **acquired;

    // Before prepareSlot: a volume whose last slab this frame copies is drawn. A frame that fails
    // before its submission gives its slabs back (the next frame stages them again).
    if (!streams_.empty() && streams_.front().at.done) streams_.erase(streams_.begin());  // submitted
    const std::optional<VolumeStream::Cursor> streamed =
        streams_.empty() ? std::nullopt : std::optional(streams_.front().at);
    stageVolumeSlabs(slot);
    auto unstage = [&] {
      if (!streamed || streams_.empty()) return;
      if (streams_.front().at.done) volumes_[streams_.front().volume]->ready = false;
      streams_.front().at = *streamed;
      slot.slabCopies.clear();
    };
    if (auto st = prepareSlot(slot, frame); !st) {
      unstage();
      return st;
    }
    if (readback) {
      const vk::Extent2D ext = target_.extent();
      const vk::DeviceSize bytes = static_cast<vk::DeviceSize>(ext.width) * ext.height * 4;
      auto grown = ensureCapacity(ctx_, slot, slot.readback, bytes, vk::BufferUsageFlagBits::eTransferDst);
      if (!grown) {
        unstage();
        return grown.error();
      }
      slot.readbackExtent = ext;
      slot.readbackFormat = target_.format();
    }
    slot.cb.reset();
    record(slot, image, frame, readback);
    ctx_.device().resetFences(*slot.fence);
    const vk::CommandBufferSubmitInfo cbi{.commandBuffer = *slot.cb};
    // The image is first written by a copy (direct video) or as a colour attachment.
    const vk::SemaphoreSubmitInfo waitInfo{.semaphore = *slot.acquired,
                                           .stageMask = S::eColorAttachmentOutput | S::eCopy};
    const vk::Semaphore done = target_.renderDoneSemaphore(image.index);
    const vk::SemaphoreSubmitInfo signalInfo{.semaphore = done, .stageMask = S::eAllCommands};
    const bool window = target_.usesAcquireSemaphore();
    ctx_.queue().submit2(vk::SubmitInfo2{.waitSemaphoreInfoCount = window ? 1u : 0u,
                                         .pWaitSemaphoreInfos = &waitInfo,
                                         .commandBufferInfoCount = 1,
                                         .pCommandBufferInfos = &cbi,
                                         .signalSemaphoreInfoCount = done ? 1u : 0u,
                                         .pSignalSemaphoreInfos = &signalInfo},
                         *slot.fence);
    slot.submitted = true;
    ++frameNumber_;
    if (auto st = target_.present(image); !st) return st;
    if (rendered) *rendered = true;
    if (used) *used = &slot;
  } catch (const vk::SystemError& e) {
    return makeError(std::string("rendering a frame failed: ") + e.what());
  }
  return {};
}

Status Renderer::render(FrameContent& frame, bool* rendered) {
  return submitFrame(frame, false, rendered, nullptr);
}

Result<cv::Mat> Renderer::renderAndRead(FrameContent& frame) {
  cv::Mat bgr;
  if (auto st = renderAndRead(frame, bgr); !st) return st.error();
  return bgr;
}

Status Renderer::renderAndRead(FrameContent& frame, cv::Mat& bgr) {
  bool rendered = false;
  FrameSlot* slot = nullptr;
  if (auto st = submitFrame(frame, true, &rendered, &slot); !st) return st;
  if (!rendered || slot == nullptr)
    return makeError("no frame was rendered (window minimised or being resized)");
  const auto r = ctx_.device().waitForFences(*slot->fence, VK_TRUE, UINT64_MAX);
  if (r != vk::Result::eSuccess) return makeError("waiting for the read-back failed: " + vk::to_string(r));
  const vk::Extent2D ext = slot->readbackExtent;
  const std::size_t rowPitch =
      static_cast<std::size_t>(ext.width) * 4;  // bufferRowLength = width, 4 bytes/texel
  const cv::Mat raw(static_cast<int>(ext.height), static_cast<int>(ext.width), CV_8UC4, slot->readback.mapped,
                    rowPitch);
  const bool bgra =
      slot->readbackFormat == vk::Format::eB8G8R8A8Unorm || slot->readbackFormat == vk::Format::eB8G8R8A8Srgb;
  cv::cvtColor(raw, bgr,
               bgra ? cv::COLOR_BGRA2BGR : cv::COLOR_RGBA2BGR);  // reuses bgr's buffer at the same size
  return {};
}

}  // namespace ts::gfx
