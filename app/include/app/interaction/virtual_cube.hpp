#pragma once
// The virtual cube of thesis §3.5 as an affine map from the unit box
// [-0.5, 0.5]^3 to the camera frame (mm, x right, y down, z forward):
//   p = centre + side · R · D · u
// R a rotation, side the uniform side length, D the linear deformation of
// fig. 5.6 (shear and stretch; identity for the rigid cube). The scan volume
// and attached contours are drawn through the same map (boxToCamera()).
//
// Indices (docs/CUBE.md), box coordinates u = (ux, uy, uz):
//   corners 0-3: near face uz = -0.5, 4-7: far face uz = +0.5, each face in
//   the order (-,-) (+,-) (+,+) (-,+) of (ux, uy); unrotated and seen from the
//   camera: 0 top-left, 1 top-right, 2 bottom-right, 3 bottom-left.
//   edges 0-3: near face 0-1 1-2 2-3 3-0, 4-7: far face 4-5 5-6 6-7 7-4,
//   8-11: near to far 0-4 1-5 2-6 3-7.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace ts::interaction {

class VirtualCube {
 public:
  static constexpr int kCorners = 8;
  static constexpr int kEdges = 12;
  // Thesis §3.5.1: centred on the optical axis 100 mm from the camera, side 100 mm, unrotated.
  static constexpr double kInitialDepthMm = 100;
  static constexpr double kInitialSideMm = 100;

  VirtualCube();
  VirtualCube(const Eigen::Vector3d& centreMm, const Eigen::Quaterniond& rotation, double sideMm,
              const Eigen::Matrix3d& deformation = Eigen::Matrix3d::Identity());

  // A box of the given extent (mm along its own x, y, z) to carry a scan of that
  // size: side the largest extent, D = diag(extent / side).
  [[nodiscard]] static VirtualCube boxOfExtent(const Eigen::Vector3d& centreMm,
                                               const Eigen::Quaterniond& rotation,
                                               const Eigen::Vector3d& extentMm);

  [[nodiscard]] const Eigen::Vector3d& centre() const { return centre_; }
  [[nodiscard]] const Eigen::Quaterniond& rotation() const { return rotation_; }
  [[nodiscard]] double sideMm() const { return side_; }
  [[nodiscard]] const Eigen::Matrix3d& deformation() const { return deformation_; }
  // Lengths of the box's three edge directions (x, y, z of the box), mm; all sideMm() when rigid.
  [[nodiscard]] Eigen::Vector3d axisLengthsMm() const;
  [[nodiscard]] bool isDeformed() const;

  // side · R · D: the linear part of boxToCamera().
  [[nodiscard]] Eigen::Matrix3d linear() const;
  // The 4x4 affine (column-major) taking unit-box coordinates to camera mm.
  [[nodiscard]] Eigen::Matrix4d boxToCamera() const;
  [[nodiscard]] Eigen::Vector3d toCamera(const Eigen::Vector3d& boxU) const;
  [[nodiscard]] Eigen::Vector3d toBox(const Eigen::Vector3d& cameraMm) const;

  [[nodiscard]] Eigen::Vector3d corner(int i) const { return toCamera(unitCorner(i)); }
  [[nodiscard]] Eigen::Vector3d edgeMidpoint(int k) const { return toCamera(unitEdgeMidpoint(k)); }

  [[nodiscard]] static Eigen::Vector3d unitCorner(int i);
  [[nodiscard]] static Eigen::Vector3d unitEdgeMidpoint(int k);
  [[nodiscard]] static std::array<int, 2> edgeCorners(int k);
  // Box axis (0 x, 1 y, 2 z) that edge k runs along.
  [[nodiscard]] static int edgeAxis(int k);

  void setCentre(const Eigen::Vector3d& centreMm) { centre_ = centreMm; }
  void setRotation(const Eigen::Quaterniond& rotation) { rotation_ = rotation.normalized(); }
  void setSideMm(double sideMm) { side_ = sideMm; }
  void setDeformation(const Eigen::Matrix3d& deformation) { deformation_ = deformation; }

  // Carries points attached to the cube (a closed 3D contour, fig. 5.4) from
  // the cube's pose `before` to `after`: same box coordinates, new camera mm.
  [[nodiscard]] static std::vector<Eigen::Vector3d> transformAttached(
      const std::vector<Eigen::Vector3d>& points, const VirtualCube& before, const VirtualCube& after);

 private:
  Eigen::Vector3d centre_;
  Eigen::Quaterniond rotation_;
  double side_;
  Eigen::Matrix3d deformation_;
};

}  // namespace ts::interaction
