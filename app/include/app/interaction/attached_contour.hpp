#pragma once
// A closed 3D contour carried by the cube (thesis §5.3.4, fig. 5.4): once
// attached, its points are kept in the cube's unit-box coordinates, and each
// frame they are drawn from the cube's current pose, so grabbing the cube
// moves, turns, resizes and deforms the contour with it (the contour the seeds
// gave, fitted closer to the organ). Kept in box coordinates rather than moved
// frame by frame, so no rounding accumulates over a long manipulation.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "app/interaction/contour_metrics.hpp"
#include "app/interaction/pinhole_projection.hpp"
#include "app/interaction/virtual_cube.hpp"

namespace ts::interaction {

class AttachedContour {
 public:
  // Attaches the closed curve (camera mm; e.g. SeedContour::drawing().curveMm) to the
  // cube in its present pose, replacing any attached before. False, and nothing
  // attached, for fewer than 3 points or a non-finite point.
  bool attach(const Polyline3& curveMm, const VirtualCube& cube);
  void detach() { box_.clear(); }
  [[nodiscard]] bool attached() const { return !box_.empty(); }
  // The attached points in the cube's box coordinates (the unit box is [-0.5, 0.5]³).
  [[nodiscard]] const std::vector<Eigen::Vector3d>& boxPoints() const { return box_; }

  // The curve at the cube's current pose, camera mm (closed: last joins first); empty when detached.
  [[nodiscard]] Polyline3 curveMm(const VirtualCube& cube) const;
  // Its image (closed), through the pinhole; nullopt when detached, the projection is
  // unset, or a point is not in front of the camera.
  [[nodiscard]] std::optional<Polyline2> contourPx(const VirtualCube& cube,
                                                   const PinholeProjection& projection) const;

 private:
  std::vector<Eigen::Vector3d> box_;
};

}  // namespace ts::interaction
