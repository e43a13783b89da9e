#include "app/viewer/overlay_video.hpp"

#include "app/camera/engine_intrinsics.hpp"
#include "app/viewer/surgeon_overlay.hpp"
#include "app/viewer/video_output.hpp"
#include "engine/context.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"

namespace ts::viewer {

namespace fs = std::filesystem;

struct OverlayVideo::Impl {
  camera::CameraModel camera;
  ToolMarkerStyle style;
  // Declared in creation order: destroyed renderer first, context last.
  std::unique_ptr<gfx::Context> ctx;
  std::unique_ptr<gfx::OffscreenTarget> target;
  std::unique_ptr<gfx::Renderer> renderer;
  std::unique_ptr<VideoOutput> video;
  gfx::FrameContent content;

  ~Impl() {
    if (renderer) renderer->waitIdle();
  }
};

fs::path overlayFramesFolder(const fs::path& out) { return fs::path(out).replace_extension(); }

OverlayVideo::OverlayVideo(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OverlayVideo::~OverlayVideo() = default;

Result<std::unique_ptr<OverlayVideo>> OverlayVideo::open(const fs::path& out,
                                                         const camera::CameraModel& camera, double fps) {
  auto impl = std::make_unique<Impl>();
  impl->camera = camera;
  impl->style.shaftCamera = &impl->camera;
  impl->style.confidence = true;
  impl->style.untrusted = true;
  auto ctx = gfx::Context::create({});
  if (!ctx) return ctx.error();
  impl->ctx = std::move(*ctx);
  auto target = gfx::OffscreenTarget::create(
      *impl->ctx,
      vk::Extent2D{static_cast<std::uint32_t>(camera.width), static_cast<std::uint32_t>(camera.height)});
  if (!target) return target.error();
  impl->target = std::move(*target);
  auto renderer = gfx::Renderer::create(*impl->ctx, *impl->target, camera::toEngineIntrinsics(camera));
  if (!renderer) return renderer.error();
  impl->renderer = std::move(*renderer);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  impl->video = std::make_unique<VideoOutput>(dir, out.stem().string(), fps, /*lastFrameStill=*/false);
  return std::unique_ptr<OverlayVideo>(new OverlayVideo(std::move(impl)));
}

Status OverlayVideo::frame(const cv::Mat& bgr, const std::vector<vision::ToolState>& states) {
  Impl& m = *impl_;
  m.content.clear();
  m.content.video = &bgr;
  m.content.overlay.setCamera(camera::toEngineIntrinsics(m.camera));
  drawToolMarkers(m.content.overlay, states, m.style);
  auto img = m.renderer->renderAndRead(m.content);
  if (!img) return img.error();
  return m.video->write(*img);
}

Status OverlayVideo::finish() { return impl_->video->finish(); }

std::string OverlayVideo::describe() const { return impl_->video->describe(); }

}  // namespace ts::viewer
