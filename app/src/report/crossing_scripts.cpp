// Seeded random two-tool crossing scripts (construction in the header).
#include "app/report/crossing_scripts.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "app/report/tracking_protocol.hpp"

namespace ts::report {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Uniform draws from the engine's raw output (std::uniform_real_distribution is not the
// same on every standard library; the scripts must be).
class Draw {
 public:
  explicit Draw(std::uint32_t seed) : rng_(seed) {}
  double unit() { return static_cast<double>(rng_()) / 4294967296.0; }
  double in(const Range& r) { return r.lo + (r.hi - r.lo) * unit(); }
  bool coin() { return unit() < 0.5; }
  Eigen::Vector3d direction() {  // uniform on the sphere
    const double z = 2 * unit() - 1, phi = 2 * std::numbers::pi * unit();
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    return {s * std::cos(phi), s * std::sin(phi), z};
  }

 private:
  std::mt19937 rng_;
};

// The shaft direction (tip towards the entry) at P whose image runs along `imageDir`,
// tilted `tilt` from the view ray and rising towards the lens.
Eigen::Vector3d shaftAxis(const Eigen::Vector3d& p, const Eigen::Vector2d& imageDir, double tilt) {
  const Eigen::Vector3d v = p.normalized();
  Eigen::Vector3d w(imageDir.x(), imageDir.y(), 0);
  w = (w - w.dot(v) * v).normalized();
  return (-std::cos(tilt) * v + std::sin(tilt) * w).normalized();
}

// Where the shaft from `tip` along `axis` meets the plane z = 0 (the trocar).
Eigen::Vector3d entryAt(const Eigen::Vector3d& tip, const Eigen::Vector3d& axis) {
  return tip + (tip.z() / -axis.z()) * axis;
}

Eigen::Vector2d imageDirection(const camera::CameraModel& camera, const Eigen::Vector3d& tip,
                               const Eigen::Vector3d& axis) {
  return (camera.project(tip + 5.0 * axis) - camera.project(tip)).normalized();
}

sim::Keyframe keyAt(double t, const Eigen::Vector3d& tip, const Eigen::Vector3d& entry, double jawDeg) {
  sim::Keyframe k;
  k.t = t;
  k.tip = tip;
  k.entry = entry;
  k.jawDeg = jawDeg;
  return k;
}

}  // namespace

std::vector<vision::ToolSpec> crossingTools() {
  vision::ToolSpec grasper = protocolTool();
  vision::ToolSpec scissors = grasper;
  scissors.name = "scissors";
  scissors.role = vision::ToolRole::Scissors;
  scissors.hueLoDeg = 90;
  scissors.hueHiDeg = 150;
  return {grasper, scissors};
}

CrossingScript crossingScript(std::uint32_t seed, const camera::CameraModel& camera,
                              const CrossingRanges& ranges) {
  Draw draw(seed);
  CrossingScript out;
  out.seed = seed;
  out.tools = crossingTools();
  sim::MotionScript& s = out.script;
  s.source = "crossing seed " + std::to_string(seed);
  s.width = camera.width;
  s.height = camera.height;
  s.fps = ranges.fps;
  s.durationS = ranges.durationS;
  s.scene.seed = seed;
  s.scene.breathingMm = draw.in(ranges.breathingMm);
  const double duration = ranges.durationS;
  const double tc = duration * draw.in(ranges.crossingTimeFrac);
  out.crossingTimeS = tc;
  out.frontTool = draw.coin() ? 0 : 1;

  // The hidden marker B at tc.
  // The simulator's FOV circle where the camera has none (sim::SceneOptions::fovRadiusFrac).
  camera::FovCircle fov = camera.fovOrFrame();
  if (!camera.fov) fov.radius = s.scene.fovRadiusFrac * std::min(camera.width, camera.height);
  const double rad = ranges.centreFrac * fov.radius * std::sqrt(draw.unit()),
               ang = 2 * std::numbers::pi * draw.unit();
  const Eigen::Vector2d pixelB(fov.cx + rad * std::cos(ang), fov.cy + rad * std::sin(ang));
  const double backZ = draw.in(ranges.backDepthMm);
  const Eigen::Vector3d rayB = camera.ray(pixelB);
  const Eigen::Vector3d tipB = rayB * (backZ / rayB.z());
  const double azimuthB = 2 * std::numbers::pi * draw.unit();
  const Eigen::Vector2d dirB(std::cos(azimuthB), std::sin(azimuthB));
  const Eigen::Vector3d axisB = shaftAxis(tipB, dirB, draw.in(ranges.tiltDeg) * kRadPerDeg);

  // The front tool: its shaft over B's image, aheadMm from its tip.
  const double crossing = draw.in(ranges.crossingAngleDeg) * kRadPerDeg * (draw.coin() ? 1 : -1);
  const Eigen::Vector2d dirF = Eigen::Rotation2Dd(crossing) * dirB;
  const double frontZ = std::max(ranges.minFrontDepthMm, backZ - draw.in(ranges.depthGapMm));
  const Eigen::Vector3d axisF = shaftAxis(tipB, dirF, draw.in(ranges.tiltDeg) * kRadPerDeg);
  const double tiltF = std::acos(std::clamp(-axisF.dot(tipB.normalized()), -1.0, 1.0));
  const double aheadCap =
      ranges.frontInFovFrac * fov.radius * frontZ / (camera.fx * std::max(0.1, std::sin(tiltF)));
  const double ahead = std::min(draw.in(ranges.aheadMm), aheadCap);
  const double coverZ = frontZ + ahead * axisF.z();  // the covering point is nearer than the tip
  const Eigen::Vector3d tipF = rayB * (coverZ / rayB.z()) - ahead * axisF;
  const Eigen::Vector3d entryF = entryAt(tipF, axisF), entryB = entryAt(tipB, axisB);

  // Motion about tc: the front tip sweeps across its shaft, the back tip drifts.
  const Eigen::Vector3d across = axisF.cross(tipF.normalized()).normalized();
  const double r = 0.5 * out.tools[0].diameterMm;
  const double clearPx = camera.fx * r / tipB.z() + camera.fx * r / (tipF + ahead * axisF).z();
  const double sweep = draw.in(ranges.sweepClear) * clearPx * frontZ / camera.fx * (draw.coin() ? 1 : -1);
  const Eigen::Vector3d depth(0, 0, 1);
  const Eigen::Vector3d driftBefore = draw.direction() * ranges.driftMm * draw.unit();
  const Eigen::Vector3d driftAfter = draw.direction() * ranges.driftMm * draw.unit();
  auto depthDrift = [&] { return depth * ranges.depthDriftMm * (2 * draw.unit() - 1); };
  const Eigen::Vector3d fBefore = -sweep * across + depthDrift(), fAfter = sweep * across + depthDrift();
  auto jaws = [&] { return draw.in(ranges.jawDeg); };

  // Depths kept in the targets' range (the drifts may not take a tip out of it).
  auto inDepth = [&](Eigen::Vector3d p) {
    p.z() = std::clamp(p.z(), ranges.minFrontDepthMm, ranges.backDepthMm.hi);
    return p;
  };
  sim::ToolTrack front, back;
  front.name = out.tools[static_cast<std::size_t>(out.frontTool)].name;
  back.name = out.tools[static_cast<std::size_t>(1 - out.frontTool)].name;
  front.keyframes = {keyAt(0, inDepth(tipF + fBefore), entryF, jaws()), keyAt(tc, tipF, entryF, jaws()),
                     keyAt(duration, inDepth(tipF + fAfter), entryF, jaws())};
  back.keyframes = {keyAt(0, inDepth(tipB + driftBefore), entryB, jaws()), keyAt(tc, tipB, entryB, jaws()),
                    keyAt(duration, inDepth(tipB + driftAfter), entryB, jaws())};
  // Script order = the tools' order (grasper first).
  if (out.frontTool == 0) {
    s.tools = {front, back};
  } else {
    s.tools = {back, front};
  }
  const Eigen::Vector2d seenB = imageDirection(camera, tipB, axisB),
                        seenF = imageDirection(camera, tipF, axisF);
  out.crossingAngleDeg = std::acos(std::clamp(seenB.dot(seenF), -1.0, 1.0)) / kRadPerDeg;
  out.frontDepthMm = tipF.z();
  out.backDepthMm = tipB.z();
  return out;
}

}  // namespace ts::report
