#include "app/interaction/attached_contour.hpp"

namespace ts::interaction {

bool AttachedContour::attach(const Polyline3& curveMm, const VirtualCube& cube) {
  constexpr std::size_t kMinPoints = 3;  // the fewest a closed curve has
  if (curveMm.size() < kMinPoints) return false;
  std::vector<Eigen::Vector3d> box;
  box.reserve(curveMm.size());
  for (const Eigen::Vector3d& p : curveMm) {
    if (!p.allFinite()) return false;
    box.push_back(cube.toBox(p));
  }
  box_ = std::move(box);
  return true;
}

Polyline3 AttachedContour::curveMm(const VirtualCube& cube) const {
  Polyline3 out;
  out.reserve(box_.size());
  for (const Eigen::Vector3d& u : box_) out.push_back(cube.toCamera(u));
  return out;
}

std::optional<Polyline2> AttachedContour::contourPx(const VirtualCube& cube,
                                                    const PinholeProjection& projection) const {
  if (!attached()) return std::nullopt;
  Polyline2 out;
  out.reserve(box_.size());
  for (const Eigen::Vector3d& u : box_) {
    const std::optional<Eigen::Vector2d> px = projection.project(cube.toCamera(u));
    if (!px) return std::nullopt;
    out.push_back(*px);
  }
  return out;
}

}  // namespace ts::interaction
