#include "app/sim/marker_visibility.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace ts::sim {

namespace {

// A finite cylinder: axis from `start` along unit `dir` for `length`, radius `radius`.
struct Occluder {
  Eigen::Vector3d start, dir;
  double length = 0, radius = 0;
};

// Whether the segment from the lens (origin) to just before `p` passes through the cylinder's side.
bool hides(const Occluder& o, const Eigen::Vector3d& p) {
  constexpr double kBefore = 1.0 - 1e-6;  // the point's own surface is not an occluder
  const Eigen::Vector3d dp = p - p.dot(o.dir) * o.dir, c = -o.start + o.start.dot(o.dir) * o.dir;
  const double qa = dp.squaredNorm(), qb = 2 * dp.dot(c), qc = c.squaredNorm() - o.radius * o.radius;
  if (qa < 1e-18) return false;
  const double disc = qb * qb - 4 * qa * qc;
  if (disc < 0) return false;
  const double sq = std::sqrt(disc);
  for (const double t : {(-qb - sq) / (2 * qa), (-qb + sq) / (2 * qa)}) {
    if (t <= 0 || t >= kBefore) continue;
    const double s = (t * p - o.start).dot(o.dir);
    if (s >= 0 && s <= o.length) return true;
  }
  return false;
}

}  // namespace

double markerVisibleFraction(const camera::CameraModel& camera, const std::vector<vision::ToolSpec>& specs,
                             const std::vector<Keyframe>& poses, std::size_t tool, bool jaws,
                             const ToolGeometry& geometry, const MarkerVisibilityParams& params) {
  std::vector<Occluder> occluders;
  for (std::size_t j = 0; j < poses.size() && j < specs.size(); ++j) {
    const Eigen::Matrix3d frame = toolFrame(poses[j].tip, poses[j].entry);
    const Eigen::Vector3d z = frame.col(2);
    const double d = specs[j].diameterMm, hingeS = -(0.5 * specs[j].markerWidthMm + geometry.housingMm);
    const Eigen::Vector3d hinge = poses[j].tip + hingeS * z;
    if (j != tool) occluders.push_back({hinge, z, geometry.shaftLengthMm - hingeS, 0.5 * d});
    if (!jaws) continue;
    // The blades open about the tool frame's x axis (the hinge), as the simulator draws them.
    const double half = 0.5 * poses[j].jawDeg * std::numbers::pi / 180.0,
                 thick = d * geometry.jawThicknessFrac;
    for (const double side : {-1.0, 1.0}) {
      const double a = side * half;
      const Eigen::Vector3d blade = frame * Eigen::Vector3d(0, std::sin(a), -std::cos(a));
      const Eigen::Vector3d offset =
          frame * Eigen::Vector3d(0, side * 0.5 * thick * std::cos(a), side * 0.5 * thick * std::sin(a));
      occluders.push_back({hinge + offset, blade, geometry.jawLengthMm, 0.5 * d * geometry.jawWidthFrac});
    }
  }
  const Eigen::Matrix3d frame = toolFrame(poses[tool].tip, poses[tool].entry);
  const double r = 0.5 * specs[tool].diameterMm, w = specs[tool].markerWidthMm;
  const camera::FovCircle fov = camera.fovOrFrame();
  double facing = 0, seen = 0;
  for (int k = 0; k < params.aroundSteps; ++k) {
    const double phi = 2.0 * std::numbers::pi * (k + 0.5) / params.aroundSteps;
    const Eigen::Vector3d normal = frame * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    for (int j = 0; j < params.acrossSteps; ++j) {
      const double s = -0.5 * w + w * (j + 0.5) / params.acrossSteps;
      const Eigen::Vector3d p = poses[tool].tip + frame.col(2) * s + r * normal;
      if (p.z() <= 1.0) continue;
      const double cosine = -normal.dot(p.normalized());
      if (cosine <= 0) continue;
      const double weight = cosine / p.squaredNorm();  // the sample's image area
      facing += weight;
      const Eigen::Vector2d q = camera.project(p);
      if (std::hypot(q.x() - fov.cx, q.y() - fov.cy) > fov.radius) continue;
      bool hidden = false;
      for (const Occluder& o : occluders) hidden = hidden || hides(o, p);
      if (!hidden) seen += weight;
    }
  }
  return facing > 0 ? seen / facing : 0.0;
}

}  // namespace ts::sim
