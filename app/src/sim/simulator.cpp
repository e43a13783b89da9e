#include "app/sim/simulator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>

#include "app/sim/marker_visibility.hpp"
#include "app/sim/scene_meshes.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"

namespace ts::sim {

namespace tv = ts::vision;

struct Simulator::Gpu {
  std::unique_ptr<gfx::OffscreenTarget> target;
  std::unique_ptr<gfx::Renderer> renderer;
  std::vector<gfx::MeshHandle> organs;
  std::vector<gfx::MeshHandle> markers;  // one per script tool
  std::vector<gfx::MeshHandle> shafts;   // per tool (diameters differ)
  std::vector<gfx::MeshHandle> housings;
  std::vector<gfx::MeshHandle> jaws;
  std::vector<gfx::MeshHandle> props;  // one per script prop
  ToolGeometry geometry;
  int canvasW = 0, canvasH = 0, supersample = 1;
  gfx::Intrinsics hi;                       // the supersampled pinhole camera
  std::vector<glm::dvec2> subpixelOffsets;  // per pass, in supersampled pixels
  gfx::FrameContent content;
  // Per-frame buffers, reused: a frame allocates only the images it returns.
  cv::Mat hiBgr, hiFloat, hiSum, lowFloat;
};

namespace {

// Sub-pixel offsets of the n renders, in units of one supersampled pixel: the
// standard n-rooks (rotated-grid) sample patterns (Direct3D's 2x/4x/8x, in
// 1/16 px), so that every pass samples a distinct column and a distinct row.
// A near-vertical edge's coverage is then resolved in 1/(s·n) steps, not 1/s.
std::vector<glm::dvec2> subpixelPattern(int n) {
  static const int two[][2] = {{4, 4}, {-4, -4}};
  static const int four[][2] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
  static const int eight[][2] = {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}};
  std::vector<glm::dvec2> out;
  const auto take = [&out](const auto& table) {
    for (const auto& o : table) out.emplace_back(o[0] / 16.0, o[1] / 16.0);
  };
  if (n == 2) {
    take(two);
  } else if (n == 4) {
    take(four);
  } else if (n == 8) {
    take(eight);
  } else {
    out.emplace_back(0.0, 0.0);
  }
  return out;
}

}  // namespace

camera::CameraModel fitCameraToSize(const camera::CameraModel& camera, int width, int height) {
  if (camera.width == width && camera.height == height) return camera;
  camera::CameraModel c = camera;
  const double sx = static_cast<double>(width) / camera.width,
               sy = static_cast<double>(height) / camera.height;
  c.fx *= sx;
  c.fy *= sy;
  c.cx = (camera.cx + 0.5) * sx - 0.5;
  c.cy = (camera.cy + 0.5) * sy - 0.5;
  c.width = width;
  c.height = height;
  if (c.fov) {
    c.fov->cx = (c.fov->cx + 0.5) * sx - 0.5;
    c.fov->cy = (c.fov->cy + 0.5) * sy - 0.5;
    c.fov->radius *= std::sqrt(sx * sy);
  }
  return c;
}

ToolTruth computeTruth(const camera::CameraModel& camera, const vision::ToolSpec& tool,
                       const Keyframe& pose) {
  ToolTruth t;
  t.tool = tool.name;
  t.positionMm = pose.tip;
  t.axis = (pose.entry - pose.tip).normalized();
  t.jawDeg = pose.jawDeg;
  t.switches = pose.switches;
  const Eigen::Vector3d& c = pose.tip;
  if (c.z() <= 1.0) return t;  // behind the near plane: not visible, no pixel
  t.pixel = camera.project(c);
  const camera::FovCircle fov = camera.fovOrFrame();
  t.visible = std::hypot(t.pixel.x() - fov.cx, t.pixel.y() - fov.cy) <= fov.radius && t.pixel.x() >= -0.5 &&
              t.pixel.y() >= -0.5 && t.pixel.x() <= camera.width - 0.5 && t.pixel.y() <= camera.height - 0.5;
  // Silhouette: the two planes through the lens tangent to the shaft cylinder.
  const double r = 0.5 * tool.diameterMm;
  const Eigen::Vector3d p0 = c - c.dot(t.axis) * t.axis;  // lens -> nearest point of the axis line
  const double h = p0.norm();
  if (h > r) {
    const Eigen::Vector3d e1 = p0 / h, e2 = t.axis.cross(e1);
    const double cp = r / h, sp = std::sqrt(1.0 - cp * cp);
    const Eigen::Vector3d xp(c.x() / c.z(), c.y() / c.z(), 1.0);
    double sum = 0;
    for (const double s : {1.0, -1.0}) {
      const Eigen::Vector3d n = cp * e1 + s * sp * e2;
      sum += std::abs(n.dot(xp)) / std::hypot(n.x(), n.y());
    }
    t.breadthPx = sum * camera.fx;
  }
  return t;
}

Simulator::~Simulator() {
  if (gpu_ && gpu_->renderer) gpu_->renderer->waitIdle();
}

namespace {

glm::mat4 toGlm(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) m[c][k] = static_cast<float>(r(k, c));
    m[3][c] = static_cast<float>(t[c]);
  }
  return m;
}

glm::mat4 along(float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, z)); }

}  // namespace

Result<std::unique_ptr<Simulator>> Simulator::create(const gfx::Context& ctx, MotionScript script,
                                                     std::vector<vision::ToolSpec> tools,
                                                     camera::CameraModel camera) {
  if (camera.width != script.width || camera.height != script.height) {
    return makeError(script.source + ": width/height " + std::to_string(script.width) + "x" +
                     std::to_string(script.height) + " differ from the camera's " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  std::unique_ptr<Simulator> sim(new Simulator());
  const SceneOptions& o = script.scene;
  for (const ToolTrack& track : script.tools) {
    const auto it =
        std::find_if(tools.begin(), tools.end(), [&](const tv::ToolSpec& s) { return s.name == track.name; });
    if (it == tools.end()) {
      std::string known;
      for (const auto& s : tools) known += (known.empty() ? "" : ", ") + s.name;
      return makeError(script.source + ": tool '" + track.name +
                       "': name: not in the tools file (it has: " + known + ")");
    }
    sim->specs_.push_back(*it);
  }
  if (!o.distortion) camera.distortion.clear();
  if (!camera.fov) {
    camera.fov = camera::FovCircle{(camera.width - 1) / 2.0, (camera.height - 1) / 2.0,
                                   o.fovRadiusFrac * std::min(camera.width, camera.height)};
  }
  sim->camera_ = camera;
  const int w = camera.width, h = camera.height;
  const camera::FovCircle fov = *camera.fov;

  // Distortion: each output pixel looks up the pinhole canvas where its ray lands.
  if (camera.hasDistortion()) {
    sim->mapX_.create(h, w, CV_32F);
    sim->mapY_.create(h, w, CV_32F);
    double minX = 0, minY = 0, maxX = w - 1, maxY = h - 1;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        float mx = -1e4f, my = -1e4f;
        if (std::hypot(x - fov.cx, y - fov.cy) <= fov.radius + 3.0) {
          const Eigen::Vector2d n = camera.pixelToNormalized({x, y});
          const double px = camera.fx * n.x() + camera.cx, py = camera.fy * n.y() + camera.cy;
          minX = std::min(minX, px), maxX = std::max(maxX, px);
          minY = std::min(minY, py), maxY = std::max(maxY, py);
          mx = static_cast<float>(px), my = static_cast<float>(py);
        }
        sim->mapX_.at<float>(y, x) = mx;
        sim->mapY_.at<float>(y, x) = my;
      }
    }
    const auto pad = [](double lo, double hi, int size) {
      const double need = std::max({0.0, -lo, hi - (size - 1)}) + 2.0;
      return static_cast<int>(std::ceil(std::min(need, size / 2.0)));
    };
    sim->padX_ = pad(minX, maxX, w);
    sim->padY_ = pad(minY, maxY, h);
    sim->mapX_ += static_cast<float>(sim->padX_);
    sim->mapY_ += static_cast<float>(sim->padY_);
  }

  // Sensor gain: vignetting (1 - v·(r/R)²) times the FOV disc's coverage (1 px ramp).
  sim->sensorGain_.create(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double r = std::hypot(x - fov.cx, y - fov.cy);
      const double cover = std::clamp(fov.radius - r + 0.5, 0.0, 1.0);
      const double q = std::min(r / fov.radius, 1.0);
      sim->sensorGain_.at<float>(y, x) = static_cast<float>(cover * (1.0 - o.vignetting * q * q));
    }
  }
  cv::merge(std::vector<cv::Mat>{sim->sensorGain_, sim->sensorGain_, sim->sensorGain_}, sim->sensorGain3_);
  cv::compare(sim->sensorGain_, 0.0, sim->sensorInside_, cv::CMP_GT);

  auto gpu = std::make_unique<Gpu>();
  gpu->supersample = o.supersample;
  gpu->canvasW = w + 2 * sim->padX_;
  gpu->canvasH = h + 2 * sim->padY_;
  const int s = gpu->supersample;
  auto target = gfx::OffscreenTarget::create(
      ctx, {static_cast<std::uint32_t>(gpu->canvasW * s), static_cast<std::uint32_t>(gpu->canvasH * s)});
  if (!target) return makeError("sim: " + target.message());
  gpu->target = std::move(target).value();
  gfx::Intrinsics hi;
  hi.fx = camera.fx * s;
  hi.fy = camera.fy * s;
  hi.cx = s * (camera.cx + sim->padX_ + 0.5) - 0.5;
  hi.cy = s * (camera.cy + sim->padY_ + 0.5) - 0.5;
  hi.width = gpu->canvasW * s;
  hi.height = gpu->canvasH * s;
  gpu->hi = hi;
  gpu->subpixelOffsets = subpixelPattern(o.subpixelPasses);
  auto renderer = gfx::Renderer::create(ctx, *gpu->target, hi);
  if (!renderer) return makeError("sim: " + renderer.message());
  gpu->renderer = std::move(renderer).value();
  gfx::Renderer& r = *gpu->renderer;

  if (o.tissue) {
    const auto organs = abdomenLayout();
    for (std::size_t i = 0; i < organs.size(); ++i) {
      const glm::vec3 vein(static_cast<float>(o.veinRgb.x()), static_cast<float>(o.veinRgb.y()),
                           static_cast<float>(o.veinRgb.z()));
      auto m = r.addMesh(makeOrganMesh(organs[i], o.seed * 31u + static_cast<std::uint32_t>(i), vein,
                                       static_cast<float>(o.veinStrength)));
      if (!m) return makeError("sim: " + m.message());
      gpu->organs.push_back(*m);
    }
  }
  const glm::vec4 steel(0.56f, 0.57f, 0.60f, 1.0f), darkSteel(0.42f, 0.43f, 0.46f, 1.0f);
  const ToolGeometry& g = gpu->geometry;
  for (const tv::ToolSpec& spec : sim->specs_) {
    const float rad = static_cast<float>(0.5 * spec.diameterMm), wid = static_cast<float>(spec.markerWidthMm);
    const float d = static_cast<float>(spec.diameterMm);
    auto marker = r.addMesh(gfx::makeCylinder(rad, wid, glm::vec4(markerColour(spec), 1.0f), 128));
    auto shaft = r.addMesh(gfx::makeCylinder(rad, static_cast<float>(g.shaftLengthMm), steel, 128));
    auto housing = r.addMesh(gfx::makeCylinder(rad, static_cast<float>(g.housingMm), steel, 128));
    auto jaw = r.addMesh(
        gfx::makeBox({d * static_cast<float>(g.jawWidthFrac), d * static_cast<float>(g.jawThicknessFrac),
                      static_cast<float>(g.jawLengthMm)},
                     darkSteel));
    if (!marker || !shaft || !housing || !jaw) return makeError("sim: cannot upload the tool meshes");
    gpu->markers.push_back(*marker);
    gpu->shafts.push_back(*shaft);
    gpu->housings.push_back(*housing);
    gpu->jaws.push_back(*jaw);
  }
  for (const Prop& p : script.props) {
    const glm::vec4 rgb(static_cast<float>(p.rgb.x()), static_cast<float>(p.rgb.y()),
                        static_cast<float>(p.rgb.z()), 1.0f);
    const glm::vec3 size(static_cast<float>(p.size.x()), static_cast<float>(p.size.y()),
                         static_cast<float>(p.size.z()));
    auto mesh = p.shape == Prop::Shape::Cylinder
                    ? r.addMesh(gfx::makeCylinder(0.5f * size.x, size.z, rgb, 128))
                : p.shape == Prop::Shape::Disc ? r.addMesh(makeDisc(0.5f * size.x, rgb))
                                               : r.addMesh(gfx::makeBox(size, rgb));
    if (!mesh) return makeError("sim: cannot upload a prop mesh: " + mesh.message());
    gpu->props.push_back(*mesh);
  }
  sim->gpu_ = std::move(gpu);
  sim->script_ = std::move(script);
  return sim;
}

std::vector<ToolTruth> Simulator::truthAt(double tS) const {
  std::vector<ToolTruth> out;
  std::vector<Keyframe> poses;
  for (const ToolTrack& t : script_.tools) poses.push_back(poseAt(t, tS));
  for (std::size_t i = 0; i < script_.tools.size(); ++i) {
    out.push_back(computeTruth(camera_, specs_[i], poses[i]));
    out.back().visibleFraction = markerVisibleFraction(camera_, specs_, poses, i, script_.scene.jaws);
  }
  return out;
}

Status Simulator::renderPinhole(double tS, cv::Mat& accumulate) {
  Gpu& g = *gpu_;
  gfx::FrameContent& f = g.content;
  f.clear();
  f.clearColor = glm::vec4(0, 0, 0, 1);
  const SceneOptions& o = script_.scene;
  double nearest = 1e9;
  for (const ToolTrack& track : script_.tools) {
    const Keyframe k = poseAt(track, tS);
    if (k.tip.z() > 5.0) nearest = std::min(nearest, k.tip.z());
  }
  // Automatic light control: unit intensity at the nearest tool tip (else the fixed reference).
  const double reference =
      o.autoExposure && nearest < 1e8 ? std::clamp(nearest, 15.0, 400.0) : o.lightReferenceMm;
  const double tissueGain =
      o.tissueExposureMm > reference ? std::min(8.0, std::pow(o.tissueExposureMm / reference, 2.0)) : 1.0;
  const glm::vec4 tissueTint(glm::vec3(static_cast<float>(tissueGain)), 1.0f);
  glm::mat4 organs(1.0f);
  if (o.breathingMm > 0) {
    const double a = o.breathingMm * std::sin(2.0 * 3.14159265358979323846 * o.breathingHz * tS);
    organs = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, static_cast<float>(a / std::sqrt(1.25)),
                                                       static_cast<float>(0.5 * a / std::sqrt(1.25))));
  }
  for (const gfx::MeshHandle m : g.organs) f.meshes.push_back({m, organs, tissueTint});
  for (std::size_t i = 0; i < script_.props.size(); ++i) {
    const Prop& p = script_.props[i];
    Eigen::Matrix3d frame = toolFrame(p.centre, p.centre + p.axis);
    const Eigen::Vector3d z = frame.col(2), x = p.xAxis - p.xAxis.dot(z) * z;
    if (x.norm() > 1e-9) {
      frame.col(0) = x.normalized();
      frame.col(1) = z.cross(frame.col(0));
    }
    f.meshes.push_back({g.props[i], toGlm(frame, p.centre), glm::vec4(1.0f)});
  }
  for (std::size_t i = 0; i < script_.tools.size(); ++i) {
    const Keyframe k = poseAt(script_.tools[i], tS);
    const tv::ToolSpec& spec = specs_[i];
    const glm::mat4 tool = toGlm(toolFrame(k.tip, k.entry), k.tip);
    const float w = static_cast<float>(spec.markerWidthMm),
                housing = static_cast<float>(g.geometry.housingMm);
    const float shaft = static_cast<float>(g.geometry.shaftLengthMm),
                jawLen = static_cast<float>(g.geometry.jawLengthMm);
    const float thick = static_cast<float>(spec.diameterMm * g.geometry.jawThicknessFrac);
    f.meshes.push_back({g.markers[i], tool, glm::vec4(1.0f)});
    f.meshes.push_back({g.shafts[i], tool * along(0.5f * w + 0.5f * shaft), glm::vec4(1.0f)});
    f.meshes.push_back({g.housings[i], tool * along(-0.5f * w - 0.5f * housing), glm::vec4(1.0f)});
    const float half = static_cast<float>(glm::radians(0.5 * k.jawDeg));
    const glm::mat4 hinge = tool * along(-0.5f * w - housing);
    for (const float side : {1.0f, -1.0f}) {
      if (!o.jaws) break;
      const glm::mat4 blade =
          hinge * glm::rotate(glm::mat4(1.0f), side * half, glm::vec3(1, 0, 0)) *
          glm::translate(glm::mat4(1.0f), glm::vec3(0, side * 0.5f * thick, -0.5f * jawLen));
      f.meshes.push_back({g.jaws[i], blade, glm::vec4(1.0f)});
    }
  }
  f.lighting.referenceMm = static_cast<float>(reference);
  f.lighting.ambient = static_cast<float>(o.ambient);
  f.lighting.specular = static_cast<float>(o.specular);
  f.lighting.shininess = static_cast<float>(o.shininess);
  const std::size_t passes = g.subpixelOffsets.size();
  for (std::size_t p = 0; p < passes; ++p) {
    // Shifting the principal point by +d moves the image by +d: the samples sit at -d.
    gfx::Intrinsics k = g.hi;
    k.cx += g.subpixelOffsets[p].x;
    k.cy += g.subpixelOffsets[p].y;
    g.renderer->setCamera(k);
    if (auto st = g.renderer->renderAndRead(f, g.hiBgr); !st) return makeError("sim: " + st.message());
    if (p == 0) {
      g.hiBgr.convertTo(g.hiSum, CV_32FC3);
    } else {
      g.hiBgr.convertTo(g.hiFloat, CV_32FC3);
      g.hiSum += g.hiFloat;
    }
  }
  if (passes > 1) g.hiSum *= 1.0 / static_cast<double>(passes);
  if (g.supersample > 1) {
    cv::resize(g.hiSum, g.lowFloat, cv::Size(g.canvasW, g.canvasH), 0, 0, cv::INTER_AREA);
  } else {
    g.hiSum.copyTo(g.lowFloat);
  }
  accumulate += g.lowFloat;
  return {};
}

Result<cv::Mat> Simulator::renderRadiance(double tS) {
  const SceneOptions& o = script_.scene;
  // Undistorted, the sum is the radiance returned (a new image); distorted, the remap writes the
  // image returned and the sum is a buffer reused frame to frame.
  cv::Mat fresh;
  cv::Mat& acc = mapX_.empty() ? fresh : accum_;
  acc.create(gpu_->canvasH, gpu_->canvasW, CV_32FC3);
  acc.setTo(cv::Scalar::all(0));
  const int n = std::max(1, o.motionBlur);
  for (int k = 0; k < n; ++k) {
    const double t = n == 1 ? tS : tS + ((k + 0.5) / n - 0.5) * o.shutter / script_.fps;
    if (auto st = renderPinhole(t, acc); !st) return st.error();
  }
  if (n > 1) acc *= 1.0 / n;
  if (mapX_.empty()) return acc;
  cv::Mat out;
  cv::remap(acc, out, mapX_, mapY_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

cv::Mat Simulator::expose(const cv::Mat& radiance, int frameIndex) {
  cv::multiply(radiance, sensorGain3_, lit_);
  const double sigma = script_.scene.noiseSigma;
  if (sigma > 0) {
    // Deterministic: the stream depends only on the seed and the frame index.
    cv::RNG rng((static_cast<std::uint64_t>(script_.scene.seed) << 32) ^
                (static_cast<std::uint64_t>(frameIndex) * 0x9E3779B97F4A7C15ull) ^ 0x5DEECE66Dull);
    noise_.create(lit_.size(), CV_32FC3);
    rng.fill(noise_, cv::RNG::NORMAL, 0.0, sigma);
    cv::add(lit_, noise_, lit_, sensorInside_);
  }
  cv::Mat out;
  lit_.convertTo(out, CV_8UC3);  // rounds and saturates
  return out;
}

void Simulator::addFlashes(cv::Mat& radiance, int frameIndex, const std::vector<ToolTruth>& truth) const {
  for (const Flash& fl : script_.flashes) {
    if (fl.frame != frameIndex) continue;
    const auto it =
        std::find_if(truth.begin(), truth.end(), [&](const ToolTruth& t) { return t.tool == fl.tool; });
    if (it == truth.end() || it->positionMm.z() <= 1.0 || it->breadthPx <= 0) continue;
    const vision::ToolSpec& spec = specs_[static_cast<std::size_t>(it - truth.begin())];
    // Across the shaft's image direction (towards the entry, rotated +90° in the image).
    Eigen::Vector2d along = camera_.project(it->positionMm + it->axis) - it->pixel;
    if (along.norm() < 1e-9) along = {1, 0};
    along.normalize();
    const Eigen::Vector2d across(-along.y(), along.x());
    const Eigen::Vector2d c = it->pixel + fl.offsetBreadths * it->breadthPx * across;
    const double sigma = std::max(0.5, fl.radiusBreadths * it->breadthPx);
    const int r = static_cast<int>(std::ceil(4 * sigma));
    for (int y = std::max(0, static_cast<int>(c.y()) - r);
         y <= std::min(radiance.rows - 1, static_cast<int>(c.y()) + r); ++y) {
      auto* row = radiance.ptr<cv::Vec3f>(y);
      for (int x = std::max(0, static_cast<int>(c.x()) - r);
           x <= std::min(radiance.cols - 1, static_cast<int>(c.x()) + r); ++x) {
        // Glare on the painted strip only (a reflection on the marker's surface, not beside it).
        const cv::Vec3f v = row[x];
        const auto level = [](float f) { return static_cast<int>(std::clamp(f, 0.0f, 255.0f)); };
        if (!spec.acceptsColour(level(v[0]), level(v[1]), level(v[2]))) continue;
        const double d2 = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
        const float add = static_cast<float>(fl.peak * std::exp(-0.5 * d2 / (sigma * sigma)));
        row[x] += cv::Vec3f(add, add, add);
      }
    }
  }
}

Result<SimFrame> Simulator::frame(int index) {
  const double t = script_.frameTime(index);
  auto radiance = renderRadiance(t);
  if (!radiance) return radiance.error();
  SimFrame f;
  f.truth = truthAt(t);
  addFlashes(*radiance, index, f.truth);
  f.image = expose(*radiance, index);
  f.index = index;
  f.timeMs = 1000.0 * t;
  return f;
}

Result<bool> SimulatorSource::next(frames::Frame& frame) {
  if (next_ >= sim_.frameCount()) {
    if (!loop_ || sim_.frameCount() == 0) return false;
    next_ = 0;
    ++loops_;
  }
  auto f = sim_.frame(next_);
  if (!f) return f.error();
  // Looped, the stream goes on: indices and times continue past the script's end.
  const std::int64_t count = sim_.frameCount();
  frame.bgr = f->image;
  frame.index = loops_ * count + f->index;
  frame.timeMs = f->timeMs + 1000.0 * static_cast<double>(loops_ * count) / sim_.script().fps;
  frame.capturedAtMs = frames::steadyNowMs();
  truth_ = std::move(f->truth);
  ++next_;
  return true;
}

}  // namespace ts::sim
