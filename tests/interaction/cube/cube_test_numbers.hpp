#pragma once
// What the cube tests share: the camera they view the cube through and a
// 3-vector comparison to a tolerance in mm.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "app/interaction/pinhole_projection.hpp"

namespace ts::interaction::testing {

inline constexpr double kMm = 1e-9;  // default tolerance: the worked examples are exact
inline const PinholeProjection kCamera{800, 800, 320, 240};

inline void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol = kMm) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

}  // namespace ts::interaction::testing
