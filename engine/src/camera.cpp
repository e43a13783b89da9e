#include "engine/camera.hpp"

#include <cmath>

namespace ts::gfx {

glm::mat4 projectionMatrix(const Intrinsics& k) {
  const double w = k.width, h = k.height, n = k.nearMm, f = k.farMm;
  glm::dmat4 m(0.0);  // m[col][row]
  // x_clip = 2fx/W·x + (2(cx+0.5)/W − 1)·z ; pixel u = fx·x/z + cx maps to NDC 2(u+0.5)/W − 1.
  m[0][0] = 2.0 * k.fx / w;
  m[2][0] = 2.0 * (k.cx + 0.5) / w - 1.0;
  m[1][1] = 2.0 * k.fy / h;
  m[2][1] = 2.0 * (k.cy + 0.5) / h - 1.0;
  // z_ndc = f(z − n) / (z (f − n)): 0 at near, 1 at far.
  m[2][2] = f / (f - n);
  m[3][2] = -f * n / (f - n);
  m[2][3] = 1.0;  // w_clip = z
  return glm::mat4(m);
}

glm::dvec2 projectToPixel(const Intrinsics& k, const glm::dvec3& p) {
  return {k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy};
}

double ndcDepth(const Intrinsics& k, double z) {
  return k.farMm * (z - k.nearMm) / (z * (k.farMm - k.nearMm));
}

glm::dmat4 poseMatrix(const glm::dvec3& translation, const glm::dvec3& rotationDeg) {
  const glm::dvec3 r = glm::radians(rotationDeg);
  const double cx = std::cos(r.x), sx = std::sin(r.x);
  const double cy = std::cos(r.y), sy = std::sin(r.y);
  const double cz = std::cos(r.z), sz = std::sin(r.z);
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);  // columns
  const glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  const glm::dmat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  const glm::dmat3 rot = rz * ry * rx;
  glm::dmat4 m(rot);
  m[3] = glm::dvec4(translation, 1.0);
  return m;
}

}  // namespace ts::gfx
