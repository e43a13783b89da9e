#pragma once
// What the viewer draws for the cube (thesis §3.5.3), as plain 3D data in the
// camera frame (mm): the viewer projects it through its camera model, so the
// cube is seen in perspective, and turns it into overlay calls.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/interaction/cube_manipulation.hpp"
#include "app/interaction/virtual_cube.hpp"

namespace ts::interaction {

struct CubeDrawParams {
  double nearAlpha = 1.0;         // edge opacity at the cube's nearest depth (depth cueing)
  double farAlpha = 0.3;          // at its farthest; linear in depth between the two
  bool translucentFaces = false;  // also give the six faces
  double faceAlpha = 0.15;        // opacity of each face when drawn
};

struct CubeSegment {
  Eigen::Vector3d aMm{0, 0, 0};
  Eigen::Vector3d bMm{0, 0, 0};
  double alpha = 1;  // from the depth of the segment's midpoint: nearer, brighter
};

struct CubeFace {
  std::array<Eigen::Vector3d, 4> cornersMm;  // in order around the face
  double alpha = 0;
};

struct CubeLabel {
  std::string text;
  Eigen::Vector3d anchorMm{0, 0, 0};
};

struct CubeDraw {
  std::array<CubeSegment, VirtualCube::kEdges> edges;  // indexed by edge (docs/CUBE.md)
  std::vector<CubeFace> faces;         // far to near, for blending; empty unless translucentFaces
  std::optional<CubeLabel> hereLabel;  // "Here 2" on the hovered (or grabbed) point
  CubeLabel sideLabel;                 // "100.0 mm" ("100.0 x 80.0 x 100.0 mm" deformed), on edge 0
  std::optional<Eigen::Vector3d> grabbedPointMm;  // highlight while grabbed
};

[[nodiscard]] CubeDraw cubeDraw(const VirtualCube& cube, const std::optional<CubePoint>& hovered,
                                const std::optional<CubePoint>& grabbed, const CubeDrawParams& params);

}  // namespace ts::interaction
