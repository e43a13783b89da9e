#include "app/interaction/cube_manipulation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "mm_text.hpp"

namespace ts::interaction {
namespace {

// The resized side within the limits; a warning when it had to be clamped.
double clampedSide(double side, const CubeLimits& limits, std::string& warning) {
  const double clamped = std::clamp(side, limits.minSideMm, limits.maxSideMm);
  if (clamped != side)
    warning = "cube: side clamped to [" + mmText(limits.minSideMm) + ", " + mmText(limits.maxSideMm) + "] mm";
  return clamped;
}

CubeMotion rotatedAndResized(const VirtualCube& atGrab, const Eigen::Quaterniond& turn, double resizeFactor,
                             const CubeLimits& limits) {
  CubeMotion m;
  VirtualCube cube = atGrab;
  cube.setRotation(turn * atGrab.rotation());
  cube.setSideMm(clampedSide(atGrab.sideMm() * resizeFactor, limits, m.warning));
  m.cube = cube;
  return m;
}

// Corners 0, 1, 2 turn about the camera's x, y, z axis (thesis §3.5.2).
constexpr int kAxisCorners = 3;

}  // namespace

Eigen::Vector3d CubePoint::on(const VirtualCube& cube) const {
  switch (kind) {
    case Kind::Centre:
      return cube.centre();
    case Kind::Corner:
      return cube.corner(index);
    case Kind::EdgeMidpoint:
      return cube.edgeMidpoint(index);
  }
  return cube.centre();
}

std::string CubePoint::kindName() const {
  switch (kind) {
    case Kind::Centre:
      return "centre";
    case Kind::Corner:
      return "corner";
    case Kind::EdgeMidpoint:
      return "edge";
  }
  return "centre";
}

std::string CubePoint::motionName() const {
  switch (kind) {
    case Kind::Centre:
      return "translate";
    case Kind::Corner:
      return index < kAxisCorners ? std::string("rotate_") + "xyz"[index] : "arcball";
    case Kind::EdgeMidpoint:
      return "deform";
  }
  return "translate";
}

std::string CubePoint::hereLabel() const {
  switch (kind) {
    case Kind::Centre:
      return "Here C";
    case Kind::Corner:
      return "Here " + std::to_string(index);
    case Kind::EdgeMidpoint:
      return "Here E" + std::to_string(index);
  }
  return "Here C";
}

AxisRotation thesisAxisRotation(int axis, const Eigen::Vector3d& cornerFromCentre,
                                const Eigen::Vector3d& targetFromCentre, double minLeverMm) {
  // The plane normal to the axis, in cyclic order so that (a, b, axis) is right-handed.
  const int a = (axis + 1) % 3;
  const int b = (axis + 2) % 3;
  const double x = cornerFromCentre[a], y = cornerFromCentre[b];
  const double xNew = targetFromCentre[a], yNew = targetFromCentre[b];
  const double cc = std::hypot(x, y);
  const double ccNew = std::hypot(xNew, yNew);
  AxisRotation r;
  if (cc < minLeverMm || ccNew < minLeverMm) {
    r.degenerate = true;
    return r;
  }
  r.resizeFactor = ccNew / cc;                   // a' = a·Cc'/Cc
  const double rd = x * yNew - y * xNew;         // RD: cross product, the direction
  const double direction = rd < 0 ? -1.0 : 1.0;  // RD < 0: clockwise
  const double cosAngle = std::clamp((x * xNew + y * yNew) / (cc * ccNew), -1.0, 1.0);  // dot product
  r.angleRad = direction * std::acos(cosAngle);
  return r;
}

ArcballRotation arcballRotation(const Eigen::Vector3d& cornerFromCentre,
                                const Eigen::Vector3d& targetFromCentre, double minLeverMm) {
  ArcballRotation r;
  const double lever = cornerFromCentre.norm();
  const double leverNew = targetFromCentre.norm();
  if (lever < minLeverMm || leverNew < minLeverMm) {
    r.degenerate = true;
    return r;
  }
  r.rotation = Eigen::Quaterniond::FromTwoVectors(cornerFromCentre, targetFromCentre).normalized();
  r.resizeFactor = leverNew / lever;
  return r;
}

CubeMotion translateCube(const VirtualCube& atGrab, const Eigen::Vector3d& targetMm) {
  VirtualCube cube = atGrab;
  cube.setCentre(targetMm);
  return {cube, {}};
}

CubeMotion rotateCubeAboutAxis(const VirtualCube& atGrab, int corner, int axis,
                               const Eigen::Vector3d& targetMm, const CubeLimits& limits) {
  const AxisRotation r = thesisAxisRotation(axis, atGrab.corner(corner) - atGrab.centre(),
                                            targetMm - atGrab.centre(), limits.minLeverMm);
  if (r.degenerate) return {std::nullopt, "cube: grabbed corner on the rotation axis, pose kept"};
  return rotatedAndResized(atGrab,
                           Eigen::Quaterniond(Eigen::AngleAxisd(r.angleRad, Eigen::Vector3d::Unit(axis))),
                           r.resizeFactor, limits);
}

CubeMotion arcballCube(const VirtualCube& atGrab, int corner, const Eigen::Vector3d& targetMm,
                       const CubeLimits& limits) {
  const ArcballRotation r =
      arcballRotation(atGrab.corner(corner) - atGrab.centre(), targetMm - atGrab.centre(), limits.minLeverMm);
  if (r.degenerate) return {std::nullopt, "cube: grabbed corner at the centre, pose kept"};
  return rotatedAndResized(atGrab, r.rotation, r.resizeFactor, limits);
}

CubeMotion deformCube(const VirtualCube& atGrab, int edge, const Eigen::Vector3d& targetMm,
                      const CubeLimits& limits) {
  const Eigen::Vector3d m = VirtualCube::unitEdgeMidpoint(edge);
  const Eigen::Vector3d d = targetMm - atGrab.edgeMidpoint(edge);
  const Eigen::Matrix3d linear = atGrab.linear() + d * m.transpose() / m.squaredNorm();
  const Eigen::Vector3d lengths = linear.colwise().norm().transpose();
  if (lengths.minCoeff() < limits.minSideMm || lengths.maxCoeff() > limits.maxSideMm)
    return {std::nullopt, "cube: deformation would take an edge outside [" + mmText(limits.minSideMm) + ", " +
                              mmText(limits.maxSideMm) + "] mm, refused"};
  if (linear.determinant() < limits.minShapeRatio * lengths.prod())
    return {std::nullopt, "cube: deformation would shear the box flat, refused"};
  VirtualCube cube = atGrab;
  cube.setDeformation(atGrab.rotation().toRotationMatrix().transpose() * linear / atGrab.sideMm());
  return {cube, {}};
}

CubeMotion moveGrabbed(const VirtualCube& atGrab, const CubePoint& point, const Eigen::Vector3d& targetMm,
                       const CubeLimits& limits) {
  switch (point.kind) {
    case CubePoint::Kind::Centre:
      return translateCube(atGrab, targetMm);
    case CubePoint::Kind::Corner:
      if (point.index < kAxisCorners)
        return rotateCubeAboutAxis(atGrab, point.index, point.index, targetMm, limits);
      return arcballCube(atGrab, point.index, targetMm, limits);
    case CubePoint::Kind::EdgeMidpoint:
      return deformCube(atGrab, point.index, targetMm, limits);
  }
  return {std::nullopt, {}};
}

}  // namespace ts::interaction
