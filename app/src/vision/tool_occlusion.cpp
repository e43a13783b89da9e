#include "app/vision/tool_occlusion.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace ts::vision {

namespace {

struct ShaftDisc {
  Eigen::Vector2d centre;
  double radiusPx = 0;
  double depthMm = 0;
};

// The image of a shaft as discs along its axis, one per extent step (the step is below the
// diameter: the discs overlap).
std::vector<ShaftDisc> shaftDiscs(const ToolState& tool, const ToolSpec& spec, const ShaftExtent& extent,
                                  const camera::CameraModel& camera) {
  std::vector<ShaftDisc> discs;
  if (tool.axis.squaredNorm() < 0.5 || !(tool.positionMm.z() > 0)) return discs;
  const Eigen::Vector3d b = tool.axis.normalized();
  for (double t = -extent.tipMm; t <= extent.lengthMm; t += extent.stepMm) {
    const Eigen::Vector3d q = tool.positionMm + t * b;
    if (!(q.z() > 1.0)) continue;  // behind the camera
    discs.push_back({camera.project(q), camera.fx * 0.5 * spec.diameterMm / q.z(), q.z()});
  }
  return discs;
}

}  // namespace

double observedOutlineFraction(const Eigen::Vector3d& positionMm, const Eigen::Vector3d& axis,
                               const ToolSpec& spec, const ShaftExtent& along, const ToolState& other,
                               const ToolSpec& otherSpec, const ShaftExtent& otherExtent, double marginPx,
                               const camera::CameraModel& camera) {
  if (axis.squaredNorm() < 0.5 || !(positionMm.z() > 0)) return 0;
  const std::vector<ShaftDisc> discs = shaftDiscs(other, otherSpec, otherExtent, camera);
  const Eigen::Vector3d a = axis.normalized();
  const double r = 0.5 * spec.diameterMm;
  int pairs = 0, observed = 0;
  for (double s = -0.5 * spec.markerWidthMm; s <= along.lengthMm; s += along.stepMm) {
    const Eigen::Vector3d c = positionMm + s * a;
    if (!(c.z() > 1.0)) break;
    ++pairs;
    // The outline of a cylinder seen from the camera centre: r off the axis, across both the
    // axis and the viewing ray (r^2 / z from the true tangent line: < 0.2 mm at 30 mm).
    const Eigen::Vector3d across = a.cross(c).normalized();
    bool seen = true;
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector2d o = camera.project(c + side * r * across);
      if (!(o.x() >= 0 && o.y() >= 0 && o.x() <= camera.width - 1 && o.y() <= camera.height - 1))
        seen = false;
      for (const ShaftDisc& d : discs) {
        if (seen && d.depthMm < c.z() && (o - d.centre).norm() <= d.radiusPx + marginPx) seen = false;
      }
    }
    observed += seen ? 1 : 0;
  }
  return pairs > 0 ? static_cast<double>(observed) / pairs : 0.0;
}

}  // namespace ts::vision
