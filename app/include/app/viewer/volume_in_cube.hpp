#pragma once
// The cube carries the scan (thesis §5.3.4, issue 12 §3): the open volume is
// drawn in the cube's box, so the engine's model matrix for it
// (gfx::VolumeDraw::boxToCamera: the unit box [-0.5, 0.5]³ to camera mm) is
// the cube's boxToCamera(), in single precision and glm's column-major layout.
// Moving, turning, resizing or deforming the cube moves the volume with it.
#include <glm/glm.hpp>

#include "app/interaction/virtual_cube.hpp"

namespace ts::viewer {

[[nodiscard]] inline glm::mat4 volumeBoxToCamera(const interaction::VirtualCube& cube) {
  const Eigen::Matrix4d m = cube.boxToCamera();
  glm::mat4 g(1.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) g[c][r] = static_cast<float>(m(r, c));
  return g;
}

}  // namespace ts::viewer
