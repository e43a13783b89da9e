// The vector overlay's upload and draws. One vertex buffer per frame slot holds, in
// order: the triangles (fills, joined strokes, rings), the straight strokes' line
// vertex pairs, and those strokes expanded to two triangles each for batches that
// cannot be drawn as wide lines (a device without them, a stroke wider than its
// line width range). Batches are drawn in the order items were added.
#include <algorithm>
#include <cstring>

#include "engine/renderer.hpp"
#include "renderer_internal.hpp"

namespace ts::gfx {
namespace {

// The two triangles of the rectangle a wide line of `width` px between a and b covers.
void expandStroke(const OverlayLineVertex& a, const OverlayLineVertex& b, float width,
                  OverlayLineVertex* out) {
  const glm::vec3 side(glm::vec2(a.frame.z, a.frame.w) * (0.5f * width), 0.0f);
  OverlayLineVertex aL = a, aR = a, bL = b, bR = b;
  aL.position -= side;
  aR.position += side;
  bL.position -= side;
  bR.position += side;
  const OverlayLineVertex quad[6] = {aL, bL, bR, aL, bR, aR};
  std::memcpy(out, quad, sizeof(quad));
}

}  // namespace

bool Renderer::drawnAsLines(const OverlayBatch& batch) const {
  return ctx_.wideLines() && batch.lineWidthPx <= std::min(maxLineWidth_, 2.0f * kLineClipMarginPx);
}

Status Renderer::uploadOverlay(FrameSlot& slot, const Overlay& overlay) {
  const auto& tri = overlay.vertices();
  const auto& lines = overlay.lineVertices();
  std::size_t quadVertices = 0;
  for (const auto& b : overlay.batches()) {
    if (b.primitive == OverlayPrimitive::Lines && !drawnAsLines(b)) quadVertices += 3 * b.vertexCount;
  }
  const std::size_t triBytes = tri.size() * sizeof(OverlayVertex);
  const std::size_t lineBytes = (lines.size() + quadVertices) * sizeof(OverlayLineVertex);
  if (triBytes + lineBytes == 0) return {};
  auto grown = ensureCapacity(ctx_, slot, slot.overlayVertices, triBytes + lineBytes,
                              vk::BufferUsageFlagBits::eVertexBuffer);
  if (!grown) return grown.error();
  if (*grown) countAllocation();
  auto* base = static_cast<std::uint8_t*>(slot.overlayVertices.mapped);
  if (!tri.empty()) std::memcpy(base, tri.data(), triBytes);
  auto* lineOut = reinterpret_cast<OverlayLineVertex*>(base + triBytes);
  if (!lines.empty()) std::memcpy(lineOut, lines.data(), lines.size() * sizeof(OverlayLineVertex));
  OverlayLineVertex* quadOut = lineOut + lines.size();
  for (const auto& b : overlay.batches()) {
    if (b.primitive != OverlayPrimitive::Lines || drawnAsLines(b)) continue;
    for (std::uint32_t i = 0; i + 1 < b.vertexCount; i += 2, quadOut += 6)
      expandStroke(lines[b.firstVertex + i], lines[b.firstVertex + i + 1], b.lineWidthPx, quadOut);
  }
  return {};
}

void Renderer::recordOverlay(const FrameSlot& slot, const Overlay& overlay) {
  if (overlay.batches().empty()) return;
  const auto& cb = slot.cb;
  const auto& pl = *pipelines_;
  const vk::Extent2D ext = target_.extent();
  const float w = static_cast<float>(ext.width), h = static_cast<float>(ext.height), m = kLineClipMarginPx;
  const ViewportPush targetPush{{w, h}}, widePush{{w + 2.0f * m, h + 2.0f * m}, {m, m}};
  const vk::Viewport targetViewport{0.0f, 0.0f, w, h, 0.0f, 1.0f};
  const vk::Viewport wideViewport{-m, -m, w + 2.0f * m, h + 2.0f * m, 0.0f, 1.0f};
  bool wide = false;  // the viewport set now
  const vk::DeviceSize lineOffset = overlay.vertices().size() * sizeof(OverlayVertex);
  const auto quadFirst = static_cast<std::uint32_t>(overlay.lineVertices().size());
  std::uint32_t quadsDrawn = 0;
  bool lineBufferBound = false, triangleBufferBound = false;
  for (const auto& b : overlay.batches()) {
    if (b.vertexCount == 0) continue;
    const bool lines = b.primitive == OverlayPrimitive::Lines;
    if (lines && !lineBufferBound) {
      cb.bindVertexBuffers(0, *slot.overlayVertices.buffer, lineOffset);
      lineBufferBound = true;
      triangleBufferBound = false;
    } else if (!lines && !triangleBufferBound) {
      cb.bindVertexBuffers(0, *slot.overlayVertices.buffer, vk::DeviceSize{0});
      triangleBufferBound = true;
      lineBufferBound = false;
    }
    std::uint32_t first = b.firstVertex, count = b.vertexCount;
    const vk::raii::Pipeline* pipeline = nullptr;
    if (!lines) {
      const bool ring = b.primitive == OverlayPrimitive::Rings;
      pipeline = ring ? (b.depthTest ? &pl.overlayRingDepth : &pl.overlayRingFlat)
                      : (b.depthTest ? &pl.overlayDepth : &pl.overlayFlat);
    } else if (drawnAsLines(b)) {
      pipeline = b.depthTest ? &pl.overlayLineDepth : &pl.overlayLineFlat;
    } else {
      pipeline = b.depthTest ? &pl.overlayLineQuadsDepth : &pl.overlayLineQuadsFlat;
      first = quadFirst + quadsDrawn;
      count = 3 * b.vertexCount;
      quadsDrawn += count;
    }
    cb.bindPipeline(vk::PipelineBindPoint::eGraphics, **pipeline);
    const bool asLines = lines && drawnAsLines(b);
    if (asLines) cb.setLineWidth(b.lineWidthPx);
    if (asLines != wide) {
      cb.setViewport(0, asLines ? wideViewport : targetViewport);
      wide = asLines;
    }
    cb.pushConstants<ViewportPush>(*pl.overlayLayout, vk::ShaderStageFlagBits::eVertex, 0,
                                   asLines ? widePush : targetPush);
    cb.draw(count, 1, first, 0);
  }
  if (wide) cb.setViewport(0, targetViewport);
}

}  // namespace ts::gfx
