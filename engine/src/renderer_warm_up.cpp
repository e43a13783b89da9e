// The warm-up frame: lavapipe (llvmpipe) compiles a pipeline's fragment and
// set-up code on its first draw, not when the pipeline is created, so the
// first frame that uses a primitive kind stalls (hundreds of ms on two cores).
// One frame that draws every overlay pipeline once, flat and depth-tested,
// over a video frame of the target's size, in each frame slot, moves that cost
// before the stream.
#include <array>
#include <opencv2/core.hpp>

#include "engine/renderer.hpp"

namespace ts::gfx {

namespace {

// What the warm-up frame draws: invisible (zero alpha), so a window shows only black.
struct WarmUpItems {
  glm::vec4 colour{0.0f};
  float thinPx = 2.0f;   // drawn as wide lines where the device has them
  float widePx = 40.0f;  // wider than any line the device draws: quads
  float markerPx = 12.0f;
  double depthMm = 100.0;  // camera-space items, in front of the near plane
};

void addOverlayItems(Overlay& o, const WarmUpItems& w) {
  const std::array<glm::dvec2, 3> tri{glm::dvec2{10, 10}, glm::dvec2{40, 10}, glm::dvec2{10, 40}};
  const std::array<glm::dvec3, 3> tri3{glm::dvec3{0, 0, w.depthMm}, glm::dvec3{5, 0, w.depthMm},
                                       glm::dvec3{0, 5, w.depthMm}};
  o.polyline(tri, true, w.thinPx, w.colour);
  o.polyline(tri, false, w.widePx, w.colour);
  o.polygon(tri, w.colour);
  o.arc({50, 50}, 20, 0, 90, w.thinPx, w.colour);
  o.sector({50, 50}, 10, 20, 90, 180, w.colour);
  for (const MarkerShape s : {MarkerShape::Plus, MarkerShape::Cross, MarkerShape::Circle})
    o.marker({60, 20}, s, w.markerPx, w.thinPx, w.colour);
  for (const bool depthTest : {false, true}) {
    o.polyline3D(tri3, true, w.thinPx, w.colour, depthTest);
    o.polyline3D(tri3, false, w.widePx, w.colour, depthTest);
    o.polygon3D(tri3, w.colour, depthTest);
    for (const MarkerShape s : {MarkerShape::Plus, MarkerShape::Cross, MarkerShape::Circle})
      o.marker3D(tri3[0], s, w.markerPx, w.thinPx, w.colour, depthTest);
  }
}

}  // namespace

Status Renderer::warmUp(std::span<const float> textSizesPx) {
  const vk::Extent2D ext = target_.extent();
  const cv::Mat black(static_cast<int>(ext.height), static_cast<int>(ext.width), CV_8UC3, cv::Scalar::all(0));
  FrameContent frame;
  frame.video = &black;
  frame.overlay.setCamera(camera_);
  const WarmUpItems items;
  addOverlayItems(frame.overlay, items);
  // A text size's first use rasterises its glyphs and re-uploads the atlas (a wait for the GPU).
  // The text pipeline is drawn in any case (at TextItem's default size when none is given).
  for (const float px : textSizesPx) frame.overlay.text("0", {8.0f, 20.0f}, px, items.colour);
  if (textSizesPx.empty()) frame.overlay.text("0", {8.0f, 20.0f}, TextItem{}.sizePx, items.colour);
  // Every frame slot once: a slot's first frame also sizes its buffers and first touches their pages.
  for (std::uint32_t k = 0; k < kFramesInFlight; ++k) {
    bool rendered = false;
    if (auto st = render(frame, &rendered); !st) return st;
    if (rendered)
      if (auto st = waitLastFrame(); !st) return st;
  }
  return {};
}

}  // namespace ts::gfx
