#pragma once
// The undistorted pinhole model the interaction state machines use to measure
// image-space distances (thesis §3.5.3: u = f·x/z, v = f·y/z), so that they
// need neither the vision module nor the engine. The viewer fills it from the
// calibrated camera (fx, fy, cx, cy in px; pixel (0,0) is the centre of the
// top-left pixel). fx == 0 turns image-space tests off.
#include <Eigen/Core>
#include <optional>

namespace ts::interaction {

struct PinholeProjection {
  double fx = 0;  // px
  double fy = 0;  // px
  double cx = 0;  // px
  double cy = 0;  // px

  // The pixel of a camera-frame point in mm; nullopt when the model is unset
  // or the point is not in front of the camera (z <= minDepthMm).
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& pMm) const {
    constexpr double minDepthMm = 1e-3;
    if (fx == 0 || fy == 0 || pMm.z() <= minDepthMm) return std::nullopt;
    return Eigen::Vector2d(fx * pMm.x() / pMm.z() + cx, fy * pMm.y() / pMm.z() + cy);
  }
};

}  // namespace ts::interaction
