#pragma once
// The z component of the cross product of two image-plane vectors, u × v:
// |u||v| sin(angle from u to v); zero for parallel vectors.
#include <Eigen/Core>

namespace ts::interaction {

inline double crossZ(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

}  // namespace ts::interaction
