#include "app/render/scene_render.hpp"

#include <variant>

#include "app/render/volume_source.hpp"
#include "engine/image_io.hpp"
#include "engine/offscreen_target.hpp"

namespace ts::render {
namespace {

glm::vec4 rgba(const scene::Rgba& c) { return glm::vec4(c[0], c[1], c[2], c[3]) / 255.0f; }

scans::TransferPreset transferPreset(scene::VolumeLayer::Preset p) {
  switch (p) {
    case scene::VolumeLayer::Preset::CtSoftTissue:
      return scans::TransferPreset::CtSoftTissue;
    case scene::VolumeLayer::Preset::Mr:
      return scans::TransferPreset::Mr;
    case scene::VolumeLayer::Preset::CtBone:
      break;
  }
  return scans::TransferPreset::CtBone;
}

// Scene pixels -> output pixels when the output size differs from the scene's
// (positions scale, pixel-centre convention kept; widths and text sizes do not).
struct PixelScale {
  double sx = 1.0, sy = 1.0;
  glm::dvec2 operator()(const glm::dvec2& p) const {
    return {(p.x + 0.5) * sx - 0.5, (p.y + 0.5) * sy - 0.5};
  }
  double radius(double r) const { return r * 0.5 * (sx + sy); }
};

std::vector<glm::dvec2> xy(const std::vector<glm::dvec3>& pts, const PixelScale& ps) {
  std::vector<glm::dvec2> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(ps(glm::dvec2(p.x, p.y)));
  return out;
}

gfx::MarkerShape markerShape(scene::MarkerLayer::Shape s) {
  switch (s) {
    case scene::MarkerLayer::Shape::Plus:
      return gfx::MarkerShape::Plus;
    case scene::MarkerLayer::Shape::Cross:
      return gfx::MarkerShape::Cross;
    case scene::MarkerLayer::Shape::Circle:
      return gfx::MarkerShape::Circle;
  }
  return gfx::MarkerShape::Plus;
}

}  // namespace

gfx::Intrinsics sceneCamera(const scene::Scene& s, int width, int height) {
  gfx::Intrinsics k;
  k.fx = s.camera.fx;
  k.fy = s.camera.fy;
  k.cx = s.camera.cx;
  k.cy = s.camera.cy;
  k.width = s.width;
  k.height = s.height;
  k.distortion = s.camera.distortion;
  k.nearMm = s.camera.nearMm;
  k.farMm = s.camera.farMm;
  if (width > 0 && height > 0 && (width != s.width || height != s.height)) {
    const double sx = static_cast<double>(width) / s.width, sy = static_cast<double>(height) / s.height;
    k.fx *= sx;
    k.fy *= sy;
    k.cx = (k.cx + 0.5) * sx - 0.5;  // pixel centres: (0,0) is the centre of the top-left pixel
    k.cy = (k.cy + 0.5) * sy - 0.5;
    k.width = width;
    k.height = height;
  }
  return k;
}

Status buildFrame(gfx::Renderer& renderer, const scene::Scene& s, gfx::FrameContent& frame,
                  cv::Mat& background) {
  const auto& bgc = s.background.color;
  frame.clearColor = rgba(bgc);
  frame.clearColor.a = 1.0f;
  if (s.background.image) {
    auto img = gfx::readImage(*s.background.image);
    if (!img) return img.error();
    background = std::move(img).value();
    frame.video = &background;
    if (s.background.undistort && !s.camera.distortion.empty()) {
      gfx::Intrinsics k = sceneCamera(s);
      k.width = background.cols;
      k.height = background.rows;
      if (auto st = renderer.setUndistortion(k); !st) return st;
      frame.undistortVideo = true;
    }
  }
  frame.overlay.setCamera(renderer.camera());
  const PixelScale ps{static_cast<double>(renderer.camera().width) / s.width,
                      static_cast<double>(renderer.camera().height) / s.height};
  for (const auto& layer : s.layers) {
    Status st;
    std::visit(
        [&](const auto& l) {
          using T = std::decay_t<decltype(l)>;
          if constexpr (std::is_same_v<T, scene::MeshLayer>) {
            gfx::MeshData mesh;
            const glm::vec4 white(1.0f);
            switch (l.shape) {
              case scene::MeshLayer::Shape::Box:
                mesh = gfx::makeBox(glm::vec3(l.size), white);
                break;
              case scene::MeshLayer::Shape::Sphere:
                mesh = gfx::makeSphere(static_cast<float>(l.radius), white);
                break;
              case scene::MeshLayer::Shape::Cylinder:
                mesh = gfx::makeCylinder(static_cast<float>(l.radius), static_cast<float>(l.length), white);
                break;
            }
            auto handle = renderer.addMesh(mesh);
            if (!handle) {
              st = handle.error();
              return;
            }
            frame.meshes.push_back(
                {*handle, glm::mat4(gfx::poseMatrix(l.pose.translation, l.pose.rotationDeg)), rgba(l.color)});
          } else if constexpr (std::is_same_v<T, scene::LinesLayer>) {
            if (l.space == scene::Space::Camera) {
              frame.overlay.polyline3D(l.points, l.closed, static_cast<float>(l.width), rgba(l.color),
                                       l.depthTest);
            } else {
              const auto p = xy(l.points, ps);
              frame.overlay.polyline(p, l.closed, static_cast<float>(l.width), rgba(l.color));
            }
          } else if constexpr (std::is_same_v<T, scene::PolygonLayer>) {
            if (l.space == scene::Space::Camera) {
              frame.overlay.polygon3D(l.points, rgba(l.color), l.depthTest);
            } else {
              const auto p = xy(l.points, ps);
              frame.overlay.polygon(p, rgba(l.color));
            }
          } else if constexpr (std::is_same_v<T, scene::MarkerLayer>) {
            if (l.space == scene::Space::Camera) {
              frame.overlay.marker3D(l.at, markerShape(l.shape), static_cast<float>(l.size),
                                     static_cast<float>(l.width), rgba(l.color), l.depthTest);
            } else {
              frame.overlay.marker(ps(glm::dvec2(l.at)), markerShape(l.shape), static_cast<float>(l.size),
                                   static_cast<float>(l.width), rgba(l.color));
            }
          } else if constexpr (std::is_same_v<T, scene::ArcLayer>) {
            frame.overlay.arc(ps(l.center), ps.radius(l.radius), l.startDeg, l.endDeg,
                              static_cast<float>(l.width), rgba(l.color));
          } else if constexpr (std::is_same_v<T, scene::SectorLayer>) {
            frame.overlay.sector(ps(l.center), ps.radius(l.innerRadius), ps.radius(l.outerRadius), l.startDeg,
                                 l.endDeg, rgba(l.color));
          } else if constexpr (std::is_same_v<T, scene::VolumeLayer>) {
            auto vol = loadVolumeSource(l.source);
            if (!vol) {
              st = vol.error();
              return;
            }
            auto handle = renderer.addVolume(toVolumeData(*vol));
            if (!handle) {
              st = handle.error();
              return;
            }
            gfx::VolumeDraw d;
            d.volume = *handle;
            const glm::dvec3 size = l.sizeMm ? *l.sizeMm : physicalExtent(*vol);
            d.boxToCamera = glm::mat4(gfx::poseMatrix(l.pose.translation, l.pose.rotationDeg) *
                                      glm::dmat4(glm::dvec4(size.x, 0, 0, 0), glm::dvec4(0, size.y, 0, 0),
                                                 glm::dvec4(0, 0, size.z, 0), glm::dvec4(0, 0, 0, 1)));
            d.mode = static_cast<gfx::VolumeMode>(static_cast<int>(l.mode));
            const scans::Window display{l.windowCenter, l.windowWidth};
            d.window = toValueWindow(scans::valueRange(display));
            if (l.mode == scene::VolumeLayer::Mode::Direct) {
              const scans::TransferTable table = scans::transferPreset(transferPreset(l.preset));
              auto transfer = renderer.addTransferFunction(toTransferFunction(table));
              if (!transfer) {
                st = transfer.error();
                return;
              }
              d.transfer = *transfer;
              d.window = toValueWindow(scans::transferWindow(table, display));
            }
            d.opacity = static_cast<float>(l.opacity);
            d.isoValue = static_cast<float>(l.iso);
            d.steps = l.steps;
            d.halfResolution = l.halfResolution;
            frame.volumes.push_back(d);
          } else if constexpr (std::is_same_v<T, scene::TextLayer>) {
            frame.overlay.text(l.text, glm::vec2(ps(l.at)), static_cast<float>(l.size), rgba(l.color));
          }
        },
        layer);
    if (!st) return st;
  }
  return {};
}

Result<cv::Mat> renderScene(const gfx::Context& ctx, const scene::Scene& s, int width, int height) {
  const gfx::Intrinsics k = sceneCamera(s, width, height);
  auto target = gfx::OffscreenTarget::create(
      ctx, {static_cast<std::uint32_t>(k.width), static_cast<std::uint32_t>(k.height)});
  if (!target) return target.error();
  auto renderer = gfx::Renderer::create(ctx, **target, k);
  if (!renderer) return renderer.error();
  gfx::FrameContent frame;
  cv::Mat background;
  if (auto st = buildFrame(**renderer, s, frame, background); !st) return st.error();
  return (*renderer)->renderAndRead(frame);
}

}  // namespace ts::render
