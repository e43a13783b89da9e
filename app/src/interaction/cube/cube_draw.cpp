#include "app/interaction/cube_draw.hpp"

#include <algorithm>

#include "mm_text.hpp"

namespace ts::interaction {
namespace {

// The six faces by corner index, each in order around it.
constexpr std::array<std::array<int, 4>, 6> kFaces{
    {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 2, 6, 7}, {1, 2, 6, 5}, {0, 3, 7, 4}}};

std::string sideText(const VirtualCube& cube) {
  if (!cube.isDeformed()) return mmText(cube.sideMm()) + " mm";
  const Eigen::Vector3d l = cube.axisLengthsMm();
  return mmText(l.x()) + " x " + mmText(l.y()) + " x " + mmText(l.z()) + " mm";
}

}  // namespace

CubeDraw cubeDraw(const VirtualCube& cube, const std::optional<CubePoint>& hovered,
                  const std::optional<CubePoint>& grabbed, const CubeDrawParams& params) {
  std::array<Eigen::Vector3d, VirtualCube::kCorners> corners;
  for (int i = 0; i < VirtualCube::kCorners; ++i) corners[static_cast<std::size_t>(i)] = cube.corner(i);
  const auto [nearIt, farIt] =
      std::minmax_element(corners.begin(), corners.end(),
                          [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() < b.z(); });
  const double zNear = nearIt->z();
  const double depthRange = farIt->z() - zNear;
  const auto depthAlpha = [&](double z) {
    const double f = depthRange > 0 ? (z - zNear) / depthRange : 0.0;
    return params.nearAlpha + f * (params.farAlpha - params.nearAlpha);
  };

  CubeDraw d;
  for (int k = 0; k < VirtualCube::kEdges; ++k) {
    const auto [a, b] = VirtualCube::edgeCorners(k);
    CubeSegment& s = d.edges[static_cast<std::size_t>(k)];
    s.aMm = corners[static_cast<std::size_t>(a)];
    s.bMm = corners[static_cast<std::size_t>(b)];
    s.alpha = depthAlpha(0.5 * (s.aMm.z() + s.bMm.z()));
  }
  if (params.translucentFaces) {
    for (const auto& f : kFaces) {
      CubeFace face;
      for (std::size_t j = 0; j < 4; ++j) face.cornersMm[j] = corners[static_cast<std::size_t>(f[j])];
      face.alpha = params.faceAlpha;
      d.faces.push_back(face);
    }
    const auto depth = [](const CubeFace& f) {
      double z = 0;
      for (const Eigen::Vector3d& c : f.cornersMm) z += c.z();
      return z;
    };
    std::sort(d.faces.begin(), d.faces.end(),
              [&](const CubeFace& a, const CubeFace& b) { return depth(a) > depth(b); });
  }
  const std::optional<CubePoint>& here = grabbed ? grabbed : hovered;
  if (here) d.hereLabel = CubeLabel{here->hereLabel(), here->on(cube)};
  d.sideLabel = CubeLabel{sideText(cube), cube.edgeMidpoint(0)};
  if (grabbed) d.grabbedPointMm = grabbed->on(cube);
  return d;
}

}  // namespace ts::interaction
