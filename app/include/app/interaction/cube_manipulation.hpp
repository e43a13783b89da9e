#pragma once
// The four motions of a grabbed cube (thesis §3.5.2 and fig. 5.6), each a pure
// function of the pose at grab time and where the grabbed point should be now
// (the tip plus the tip-to-point offset taken at grab time, so nothing jumps):
//   centre           -> translation along x, y, z;
//   corner 0, 1, 2   -> rotation about the camera's x, y, z axis with resize;
//   corners 3-7      -> free rotation about the centre (arcball) with uniform resize;
//   edge midpoint    -> linear deformation (shear along the edge, stretch across it).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "app/interaction/virtual_cube.hpp"

namespace ts::interaction {

// A point of the cube a tool can grab (docs/CUBE.md for the indices).
struct CubePoint {
  enum class Kind { Centre, Corner, EdgeMidpoint };
  Kind kind = Kind::Centre;
  int index = 0;  // corner 0-7 or edge 0-11; 0 for the centre

  [[nodiscard]] Eigen::Vector3d on(const VirtualCube& cube) const;
  [[nodiscard]] std::string kindName() const;    // "centre", "corner", "edge"
  [[nodiscard]] std::string motionName() const;  // "translate", "rotate_x|y|z", "arcball", "deform"
  [[nodiscard]] std::string hereLabel() const;   // "Here C", "Here 2", "Here E5"
  friend bool operator==(const CubePoint&, const CubePoint&) = default;
};

struct CubeLimits {
  double minSideMm = 5;        // smallest side (and deformed axis length) a resize may reach
  double maxSideMm = 500;      // largest: about the field of view at working depth
  double minShapeRatio = 0.2;  // det(L) / product of axis lengths: 1 for a box, 0 when sheared flat
  double minLeverMm = 1;       // grabbed point closer than this to the pivot (axis or centre): no rotation
};

// Thesis §3.5.2 for rotation about camera axis `axis` (0 x, 1 y, 2 z): the
// corner's and the target's offsets from the centre, projected on the plane
// normal to the axis, give a' = a·|Cc'|/|Cc|, the direction from the sign of
// the cross product (Cc × Cc')_axis (>= 0: positive, right-handed) and the
// angle from the dot product, cos clamped to [-1, 1].
struct AxisRotation {
  double angleRad = 0;      // right-handed about +axis
  double resizeFactor = 1;  // |Cc'| / |Cc|
  bool degenerate = false;  // |Cc| or |Cc'| below the lever limit: nothing to turn
};
[[nodiscard]] AxisRotation thesisAxisRotation(int axis, const Eigen::Vector3d& cornerFromCentre,
                                              const Eigen::Vector3d& targetFromCentre, double minLeverMm);

// Shoemake's arcball about the centre: the rotation carrying the direction of
// the corner at grab time onto the direction of the target (the arc between
// the two points on the ball; Shoemake's q = (v0·v1, v0×v1) turns by twice the
// arc, we turn by the arc so the corner stays under the tip), and the uniform
// resize |target| / |corner|.
struct ArcballRotation {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  double resizeFactor = 1;
  bool degenerate = false;
};
[[nodiscard]] ArcballRotation arcballRotation(const Eigen::Vector3d& cornerFromCentre,
                                              const Eigen::Vector3d& targetFromCentre, double minLeverMm);

// A motion's outcome: the new pose, or nullopt to keep the current one; a
// warning when the motion was limited or refused.
struct CubeMotion {
  std::optional<VirtualCube> cube;
  std::string warning;
};

[[nodiscard]] CubeMotion translateCube(const VirtualCube& atGrab, const Eigen::Vector3d& targetMm);
[[nodiscard]] CubeMotion rotateCubeAboutAxis(const VirtualCube& atGrab, int corner, int axis,
                                             const Eigen::Vector3d& targetMm, const CubeLimits& limits);
[[nodiscard]] CubeMotion arcballCube(const VirtualCube& atGrab, int corner, const Eigen::Vector3d& targetMm,
                                     const CubeLimits& limits);
// Linear deformation from edge k's midpoint m (box coordinates): the linear
// part becomes L' = L + d·mᵀ/|m|² with d the midpoint's displacement, so the
// midpoint follows the target, the centre stays, edge k keeps its direction
// and length, the component of d along the edge shears the box along it and
// the components across it stretch the box.
[[nodiscard]] CubeMotion deformCube(const VirtualCube& atGrab, int edge, const Eigen::Vector3d& targetMm,
                                    const CubeLimits& limits);

// The motion `point` drives (see the top of this header) from the pose at grab time.
[[nodiscard]] CubeMotion moveGrabbed(const VirtualCube& atGrab, const CubePoint& point,
                                     const Eigen::Vector3d& targetMm, const CubeLimits& limits);

}  // namespace ts::interaction
