// The gesture generator of `toolsight report gestures` (thesis fig. 4.2 as
// app/interaction/tool_gesture.hpp defines the gestures).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/report/gesture_experiment.hpp"
#include "app/sim/scene_meshes.hpp"

namespace ts::report {

namespace {

using interaction::ToolGesture;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMaxTriesPerPose = 400;  // rejection sampling: poses outside the FOV are drawn again
// A tool out of the gesture: behind the lens (not rendered, not tracked).
const Eigen::Vector3d kRetractedTip{0, 0, -80}, kRetractedEntry{60, 0, -220};

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Unit shaft direction, tip towards the entry: image azimuth phi, tilt tau from the view ray.
Eigen::Vector3d shaftDirection(double phi, double tau) {
  return {std::sin(tau) * std::cos(phi), std::sin(tau) * std::sin(phi), -std::cos(tau)};
}

// Strip centre to jaw end along the shaft, mm (half the strip, the housing, a jaw).
double jawReachMm(const vision::ToolSpec& tool) {
  const sim::ToolGeometry g;
  return 0.5 * tool.markerWidthMm + g.housingMm + g.jawLengthMm;
}

sim::Keyframe toolPose(const Eigen::Vector3d& tip, const Eigen::Vector3d& towardsEntry, double jawDeg,
                       const GesturePoseRanges& r) {
  sim::Keyframe k;
  k.tip = tip;
  k.entry = tip + r.entryDistanceMm * towardsEntry;
  k.jawDeg = jawDeg;
  return k;
}

sim::Keyframe retracted() {
  sim::Keyframe k;
  k.tip = kRetractedTip;
  k.entry = kRetractedEntry;
  return k;
}

bool retractedPose(const sim::Keyframe& k) { return k.tip.z() < 0; }

double jawFor(bool open, const GesturePoseRanges& r, std::mt19937& rng) {
  return open ? uniform(rng, r.openJawMinDeg, r.openJawMaxDeg) : uniform(rng, 0, r.closedJawMaxDeg);
}

Eigen::Vector2d jawEndPx(const camera::CameraModel& cam, const vision::ToolSpec& tool,
                         const sim::Keyframe& k) {
  return cam.project(k.tip - jawReachMm(tool) * (k.entry - k.tip).normalized());
}

// Strip and jaw end inside fovMarginFrac of the FOV.
bool inView(const camera::CameraModel& cam, const vision::ToolSpec& tool, const sim::Keyframe& k,
            const GesturePoseRanges& r) {
  const camera::FovCircle fov = cam.fovOrFrame();
  const auto inside = [&](const Eigen::Vector2d& p) {
    return std::hypot(p.x() - fov.cx, p.y() - fov.cy) <= r.fovMarginFrac * fov.radius;
  };
  return k.tip.z() > 0 && inside(cam.project(k.tip)) && inside(jawEndPx(cam, tool, k));
}

double crossZ(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// Image segments p0-p1 and q0-q1 intersect.
bool segmentsIntersect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                       const Eigen::Vector2d& q1) {
  const Eigen::Vector2d d = p1 - p0, e = q1 - q0;
  const double den = crossZ(d, e);
  if (std::abs(den) < 1e-12) return false;
  const double s = crossZ(q0 - p0, e) / den, t = crossZ(q0 - p0, d) / den;
  return s >= 0 && s <= 1 && t >= 0 && t <= 1;
}

// A point at `offsetFrac` x radius at most from the FOV centre, at `depth`, in the camera frame.
Eigen::Vector3d pointInView(const camera::CameraModel& cam, double offsetFrac, double depth,
                            std::mt19937& rng) {
  const camera::FovCircle fov = cam.fovOrFrame();
  const double rPx = offsetFrac * fov.radius * std::sqrt(uniform(rng, 0, 1)),
               a = uniform(rng, 0, 2 * std::numbers::pi);
  const Eigen::Vector2d px(fov.cx + rPx * std::cos(a), fov.cy + rPx * std::sin(a));
  const Eigen::Vector3d ray = cam.ray(px);
  return ray * (depth / ray.z());
}

GesturePose singleTool(ToolGesture g, const camera::CameraModel& cam, const GesturePoseRanges& r,
                       std::mt19937& rng) {
  GesturePose p;
  p.truth = g;
  const bool open = g == ToolGesture::OpenGraspers || g == ToolGesture::OpenScissors;
  const Eigen::Vector3d tip =
      pointInView(cam, r.singleTipFrac, uniform(rng, r.minDepthMm, r.maxDepthMm), rng);
  const sim::Keyframe k = toolPose(
      tip,
      shaftDirection(uniform(rng, 0, 2 * std::numbers::pi), uniform(rng, r.minTiltDeg, r.maxTiltDeg) * kDeg),
      jawFor(open, r, rng), r);
  const bool grasper = g == ToolGesture::OpenGraspers || g == ToolGesture::ClosedGraspers;
  p.grasper = grasper ? k : retracted();
  p.scissors = grasper ? retracted() : k;
  return p;
}

// Cross, triangle, double triangle: both shafts through a meeting point C.
GesturePose pairGesture(ToolGesture g, const camera::CameraModel& cam,
                        const std::vector<vision::ToolSpec>& tools, const GesturePoseRanges& r,
                        std::mt19937& rng) {
  GesturePose p;
  p.truth = g;
  const Eigen::Vector3d c =
      pointInView(cam, r.centreOffsetFrac, uniform(rng, r.minDepthMm, r.maxDepthMm), rng);
  const double theta = uniform(rng, 0, 2 * std::numbers::pi),
               psi = uniform(rng, r.minPairDeg, r.maxPairDeg) * kDeg;
  const double side = uniform(rng, 0, 1) < 0.5 ? 1.0 : -1.0;  // which tool comes from which side
  const double gap = g == ToolGesture::Triangle ? uniform(rng, 0, 0.5 * r.pairDepthGapMm) : r.pairDepthGapMm;
  std::array<sim::Keyframe, 2> k;
  for (int i = 0; i < 2; ++i) {
    const double sign = i == 0 ? side : -side;
    const Eigen::Vector3d u =
        shaftDirection(theta + sign * 0.5 * psi, uniform(rng, r.minTiltDeg, r.maxTiltDeg) * kDeg);
    double along = 0;  // C = strip centre + along·u
    if (g == ToolGesture::Cross) along = uniform(rng, r.crossAlongMinMm, r.crossAlongMaxMm);
    if (g == ToolGesture::DoubleTriangle) along = -uniform(rng, r.doubleAheadMinMm, r.doubleAheadMaxMm);
    if (g == ToolGesture::Triangle)
      along = -jawReachMm(tools[static_cast<std::size_t>(i)]) +
              uniform(rng, -r.triangleJitterMm, r.triangleJitterMm);
    const Eigen::Vector3d ci = c + Eigen::Vector3d(0, 0, (i == 0 ? -0.5 : 0.5) * gap);
    k[static_cast<std::size_t>(i)] = toolPose(ci - along * u, u, jawFor(uniform(rng, 0, 1) < 0.5, r, rng), r);
  }
  p.grasper = k[0];
  p.scissors = k[1];
  return p;
}

// Two tools anywhere that neither cross nor meet: their image segments (jaw end to
// 60 mm behind the strip) do not intersect and the jaw ends are far apart.
GesturePose noGesture(const camera::CameraModel& cam, const std::vector<vision::ToolSpec>& tools,
                      const GesturePoseRanges& r, std::mt19937& rng, bool& ok) {
  constexpr double kSegmentBehindMm = 60;
  GesturePose p;
  std::array<sim::Keyframe, 2> k;
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector3d tip =
        pointInView(cam, r.singleTipFrac + r.centreOffsetFrac, uniform(rng, r.minDepthMm, r.maxDepthMm), rng);
    k[i] = toolPose(tip,
                    shaftDirection(uniform(rng, 0, 2 * std::numbers::pi),
                                   uniform(rng, r.minTiltDeg, r.maxTiltDeg) * kDeg),
                    jawFor(uniform(rng, 0, 1) < 0.5, r, rng), r);
  }
  const auto behind = [&](const sim::Keyframe& key) {
    return cam.project(key.tip + kSegmentBehindMm * (key.entry - key.tip).normalized());
  };
  const Eigen::Vector2d e0 = jawEndPx(cam, tools[0], k[0]), e1 = jawEndPx(cam, tools[1], k[1]);
  const double breadth = cam.fx * tools[0].diameterMm / std::min(k[0].tip.z(), k[1].tip.z());
  ok = !segmentsIntersect(e0, behind(k[0]), e1, behind(k[1])) &&
       (e0 - e1).norm() >= r.minNoneJawGapBreadths * breadth;
  p.grasper = k[0];
  p.scissors = k[1];
  return p;
}

}  // namespace

std::vector<vision::ToolSpec> gestureTools() {
  vision::ToolSpec g;
  g.name = "grasper";
  g.role = vision::ToolRole::Grasper;
  g.hueLoDeg = 200;
  g.hueHiDeg = 250;
  vision::ToolSpec s = g;
  s.name = "scissors";
  s.role = vision::ToolRole::Scissors;
  s.hueLoDeg = 90;
  s.hueHiDeg = 150;
  return {g, s};
}

std::vector<GesturePose> generateGesturePoses(ToolGesture g, int count, const camera::CameraModel& camera,
                                              const GesturePoseRanges& ranges, std::mt19937& rng) {
  const std::vector<vision::ToolSpec> tools = gestureTools();
  std::vector<GesturePose> out;
  for (int n = 0; n < count; ++n) {
    for (int attempt = 0; attempt < kMaxTriesPerPose; ++attempt) {
      bool ok = true;
      GesturePose p;
      if (g == ToolGesture::None)
        p = noGesture(camera, tools, ranges, rng, ok);
      else if (g == ToolGesture::Cross || g == ToolGesture::Triangle || g == ToolGesture::DoubleTriangle)
        p = pairGesture(g, camera, tools, ranges, rng);
      else
        p = singleTool(g, camera, ranges, rng);
      ok = ok && (retractedPose(p.grasper) || inView(camera, tools[0], p.grasper, ranges)) &&
           (retractedPose(p.scissors) || inView(camera, tools[1], p.scissors, ranges));
      if (!ok) continue;
      out.push_back(p);
      break;
    }
  }
  return out;
}

}  // namespace ts::report
