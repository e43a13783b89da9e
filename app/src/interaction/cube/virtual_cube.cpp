#include "app/interaction/virtual_cube.hpp"

#include <Eigen/LU>

namespace ts::interaction {
namespace {

// Corner order on each face as (ux, uy) signs, see the header.
constexpr std::array<std::array<int, 2>, 4> kFaceOrder{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
constexpr std::array<std::array<int, 2>, VirtualCube::kEdges> kEdgeCorners{
    {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
// Tolerance on |D - I| below which the cube counts as rigid.
constexpr double kRigidTolerance = 1e-9;

}  // namespace

VirtualCube::VirtualCube()
    : VirtualCube(Eigen::Vector3d(0, 0, kInitialDepthMm), Eigen::Quaterniond::Identity(), kInitialSideMm) {}

VirtualCube::VirtualCube(const Eigen::Vector3d& centreMm, const Eigen::Quaterniond& rotation, double sideMm,
                         const Eigen::Matrix3d& deformation)
    : centre_(centreMm), rotation_(rotation.normalized()), side_(sideMm), deformation_(deformation) {}

VirtualCube VirtualCube::boxOfExtent(const Eigen::Vector3d& centreMm, const Eigen::Quaterniond& rotation,
                                     const Eigen::Vector3d& extentMm) {
  const double side = extentMm.maxCoeff();
  return {centreMm, rotation, side, (extentMm / side).asDiagonal()};
}

Eigen::Vector3d VirtualCube::axisLengthsMm() const {
  return side_ * deformation_.colwise().norm().transpose();
}

bool VirtualCube::isDeformed() const {
  return (deformation_ - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kRigidTolerance;
}

Eigen::Matrix3d VirtualCube::linear() const { return side_ * rotation_.toRotationMatrix() * deformation_; }

Eigen::Matrix4d VirtualCube::boxToCamera() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = linear();
  m.topRightCorner<3, 1>() = centre_;
  return m;
}

Eigen::Vector3d VirtualCube::toCamera(const Eigen::Vector3d& boxU) const { return centre_ + linear() * boxU; }

Eigen::Vector3d VirtualCube::toBox(const Eigen::Vector3d& cameraMm) const {
  return linear().partialPivLu().solve(cameraMm - centre_);
}

Eigen::Vector3d VirtualCube::unitCorner(int i) {
  const auto& xy = kFaceOrder.at(static_cast<std::size_t>(i % 4));
  const double z = i < 4 ? -0.5 : 0.5;
  return {0.5 * xy[0], 0.5 * xy[1], z};
}

Eigen::Vector3d VirtualCube::unitEdgeMidpoint(int k) {
  const auto [a, b] = edgeCorners(k);
  return 0.5 * (unitCorner(a) + unitCorner(b));
}

std::array<int, 2> VirtualCube::edgeCorners(int k) {
  const auto& e = kEdgeCorners.at(static_cast<std::size_t>(k));
  return {e[0], e[1]};
}

int VirtualCube::edgeAxis(int k) {
  const auto [a, b] = edgeCorners(k);
  Eigen::Index axis = 0;
  (unitCorner(b) - unitCorner(a)).cwiseAbs().maxCoeff(&axis);
  return static_cast<int>(axis);
}

std::vector<Eigen::Vector3d> VirtualCube::transformAttached(const std::vector<Eigen::Vector3d>& points,
                                                            const VirtualCube& before,
                                                            const VirtualCube& after) {
  // One affine for all points: after ∘ before⁻¹.
  const Eigen::Matrix4d m = after.boxToCamera() * before.boxToCamera().inverse();
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    out.emplace_back(m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>());
  return out;
}

}  // namespace ts::interaction
