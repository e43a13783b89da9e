// A closed 3D contour attached to the cube follows it (thesis fig. 5.4): moved,
// turned, resized and sheared with the cube as the pointer tool grabs it.
// Expected points worked out by hand from the motions of docs/CUBE.md.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/interaction/attached_contour.hpp"
#include "cube_driver.hpp"
#include "cube_test_numbers.hpp"

namespace ts::interaction {
namespace {

using testing::kCamera;

// A closed square in the plane z = 100 around the initial cube's centre (0, 0, 100).
const Polyline3 kSquare{{10, 0, 100}, {0, 10, 100}, {-10, 0, 100}, {0, -10, 100}};

void expectCurve(const Polyline3& actual, const Polyline3& expected, double tol = 1e-9) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_NEAR((actual[i] - expected[i]).norm(), 0.0, tol)
        << "point " << i << ": (" << actual[i].transpose() << ") vs (" << expected[i].transpose() << ")";
}

TEST(AttachedContour, AttachedItStaysWhereItWasUntilTheCubeMoves) {
  AttachedContour a;
  EXPECT_FALSE(a.attached());
  ASSERT_TRUE(a.attach(kSquare, VirtualCube()));
  EXPECT_TRUE(a.attached());
  expectCurve(a.curveMm(VirtualCube()), kSquare);
  EXPECT_NEAR((a.boxPoints()[0] - Eigen::Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-12);  // side 100
}

TEST(AttachedContour, FollowsTheCubesTranslation) {
  testing::CubeDriver d(kCamera);
  AttachedContour a;
  ASSERT_TRUE(a.attach(kSquare, d.grab.cube()));
  d.drag({0, 0, 100}, {10, -5, 120});
  expectCurve(a.curveMm(d.grab.cube()), {{20, -5, 120}, {10, 5, 120}, {0, -5, 120}, {10, -15, 120}});
}

TEST(AttachedContour, FollowsTheThesisRotationAboutZWithResize) {
  // Fig. 3.11: corner 2 dragged to Cc' = (-20, 140): side 200, θ = acos 0.6 counter-clockwise,
  // so p -> C + 2·Rz(θ)(p - C): (10, 0) -> 2·(6, 8) = (12, 16); (0, 10) -> 2·(-8, 6) = (-16, 12).
  testing::CubeDriver d(kCamera);
  AttachedContour a;
  ASSERT_TRUE(a.attach(kSquare, d.grab.cube()));
  d.drag({50, 50, 50}, {-20, 140, 50});
  const Polyline3 moved = a.curveMm(d.grab.cube());
  expectCurve(moved, {{12, 16, 100}, {-16, 12, 100}, {-12, -16, 100}, {16, -12, 100}});
  // The image contour is the moved curve through the pinhole: (12, 16, 100) -> (320 + 96, 240 + 128).
  const auto px = a.contourPx(d.grab.cube(), kCamera);
  ASSERT_TRUE(px);
  ASSERT_EQ(px->size(), 4u);
  EXPECT_NEAR(((*px)[0] - Eigen::Vector2d(416, 368)).norm(), 0.0, 1e-9);
}

TEST(AttachedContour, FollowsTheLinearDeformation) {
  // Edge 0's midpoint (0, -50, 50) dragged 20 mm along the edge: L' = 100·I + d·mᵀ/|m|² with
  // m = (0, -0.5, -0.5), d = (20, 0, 0): x' = x - 20·(u_y + u_z) for box coordinates u.
  testing::CubeDriver d(kCamera);
  AttachedContour a;
  const Polyline3 curve{{10, 30, 100}, {0, -50, 50}, {-10, 20, 140}};
  ASSERT_TRUE(a.attach(curve, d.grab.cube()));
  d.drag({0, -50, 50}, {20, -50, 50});
  ASSERT_TRUE(d.grab.cube().isDeformed());
  expectCurve(a.curveMm(d.grab.cube()), {{4, 30, 100}, {20, -50, 50}, {-22, 20, 140}});
}

TEST(AttachedContour, ALongManipulationBackToTheStartGivesTheCurveBack) {
  testing::CubeDriver d(kCamera);
  AttachedContour a;
  ASSERT_TRUE(a.attach(kSquare, d.grab.cube()));
  (void)d.step(Eigen::Vector3d(-50, -50, 150), false);  // corner 4: arcball with resize
  (void)d.step(Eigen::Vector3d(-50, -50, 150), true);
  for (int i = 0; i < 500; ++i) {
    const double t = 0.05 * i;
    (void)d.step(
        Eigen::Vector3d(-50 + 20 * std::sin(t), -50 + 15 * std::sin(1.3 * t), 150 + 10 * std::cos(t) - 10),
        true);
  }
  (void)d.step(Eigen::Vector3d(-50, -50, 150), true);
  expectCurve(a.curveMm(d.grab.cube()), kSquare, 1e-6);  // acos near 1 resolves ~1e-8 rad
}

TEST(AttachedContour, RefusesTooFewOrNonFinitePointsAndDetaches) {
  AttachedContour a;
  EXPECT_FALSE(a.attach({{0, 0, 100}, {1, 0, 100}}, VirtualCube()));
  EXPECT_FALSE(a.attach({{0, 0, 100}, {1, 0, 100}, {0, std::numeric_limits<double>::quiet_NaN(), 100}},
                        VirtualCube()));
  EXPECT_FALSE(a.attached());
  ASSERT_TRUE(a.attach(kSquare, VirtualCube()));
  EXPECT_FALSE(a.attach({{0, 0, 100}}, VirtualCube()));  // a refused attach keeps the one attached
  EXPECT_TRUE(a.attached());
  a.detach();
  EXPECT_FALSE(a.attached());
  EXPECT_TRUE(a.curveMm(VirtualCube()).empty());
  EXPECT_FALSE(a.contourPx(VirtualCube(), kCamera));
}

TEST(AttachedContour, NoImageBehindTheCameraOrWithoutAProjection) {
  AttachedContour a;
  ASSERT_TRUE(a.attach(kSquare, VirtualCube()));
  EXPECT_FALSE(a.contourPx(VirtualCube(), PinholeProjection{}));
  const VirtualCube behind({0, 0, -100}, Eigen::Quaterniond::Identity(), 100);
  EXPECT_FALSE(a.contourPx(behind, kCamera));
}

}  // namespace
}  // namespace ts::interaction
