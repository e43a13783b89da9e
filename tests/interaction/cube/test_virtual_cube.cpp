// The cube's geometry and motions as numbers. Expected values are worked out
// by hand from the thesis (§3.5.1-3.5.2) and written as literals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/interaction/cube_manipulation.hpp"
#include "app/interaction/virtual_cube.hpp"
#include "cube_test_numbers.hpp"

namespace ts::interaction {
namespace {

using testing::expectNear;
using testing::kMm;
const double kAcos06 = std::acos(0.6);  // 53.130°: the angle of the worked examples (cos 0.6, sin 0.8)

TEST(VirtualCube, InitialPoseIsThesisCubeWithDocumentedIndices) {
  const VirtualCube c;
  expectNear(c.centre(), {0, 0, 100});
  EXPECT_EQ(c.sideMm(), 100);
  EXPECT_FALSE(c.isDeformed());
  expectNear(c.corner(0), {-50, -50, 50});
  expectNear(c.corner(1), {50, -50, 50});
  expectNear(c.corner(2), {50, 50, 50});
  expectNear(c.corner(3), {-50, 50, 50});
  expectNear(c.corner(4), {-50, -50, 150});
  expectNear(c.corner(6), {50, 50, 150});
  expectNear(c.edgeMidpoint(0), {0, -50, 50});
  expectNear(c.edgeMidpoint(5), {50, 0, 150});
  expectNear(c.edgeMidpoint(8), {-50, -50, 100});
  EXPECT_EQ(VirtualCube::edgeAxis(0), 0);
  EXPECT_EQ(VirtualCube::edgeAxis(1), 1);
  EXPECT_EQ(VirtualCube::edgeAxis(11), 2);
  expectNear(c.axisLengthsMm(), {100, 100, 100});
}

TEST(VirtualCube, BoxToCameraIsColumnMajorAffineFromUnitBox) {
  const Eigen::Matrix4d m = VirtualCube().boxToCamera();
  Eigen::Matrix4d expected;
  expected << 100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 100, 0, 0, 0, 1;
  EXPECT_TRUE(m.isApprox(expected));
  EXPECT_EQ(m.data()[14], 100);  // column-major: translation z at column 3, row 2
  const VirtualCube c;
  expectNear(c.toBox({10, 0, 150}), {0.1, 0, 0.5});
}

TEST(VirtualCube, BoxOfExtentCarriesAScanOfThatSize) {
  const VirtualCube box =
      VirtualCube::boxOfExtent({0, 0, 120}, Eigen::Quaterniond::Identity(), {80, 60, 120});
  EXPECT_EQ(box.sideMm(), 120);
  EXPECT_TRUE(box.isDeformed());
  expectNear(box.axisLengthsMm(), {80, 60, 120});
  expectNear(box.corner(2), {40, 30, 60});
}

TEST(ThesisAxisRotation, RotationAboutZCounterClockwiseKeepsSide) {
  // Fig. 3.11: Cc = (50, 50), Cc' = (-10, 70): |Cc'| = |Cc|, RD = 50·70 - 50·(-10) = 4000 >= 0,
  // cos θ = (-500 + 3500) / 5000 = 0.6.
  const AxisRotation r = thesisAxisRotation(2, {50, 50, -50}, {-10, 70, 12}, 1);
  EXPECT_FALSE(r.degenerate);
  EXPECT_NEAR(r.resizeFactor, 1, 1e-12);
  EXPECT_NEAR(r.angleRad, kAcos06, 1e-12);
}

TEST(ThesisAxisRotation, RotationAboutZClockwiseWhenCrossProductNegative) {
  // Cc' = (70, -10): RD = 50·(-10) - 50·70 = -4000 < 0.
  const AxisRotation r = thesisAxisRotation(2, {50, 50, -50}, {70, -10, 0}, 1);
  EXPECT_NEAR(r.angleRad, -kAcos06, 1e-12);
}

TEST(ThesisAxisRotation, ResizeIsDistanceRatioInThePlane) {
  // Cc' = (-20, 140): |Cc'| = 141.42 = 2·|Cc|, a' = 2a; cos θ = 6000 / 10000.
  const AxisRotation r = thesisAxisRotation(2, {50, 50, -50}, {-20, 140, -90}, 1);
  EXPECT_NEAR(r.resizeFactor, 2, 1e-12);
  EXPECT_NEAR(r.angleRad, kAcos06, 1e-12);
}

TEST(ThesisAxisRotation, CosineClampedForCollinearAndOpposite) {
  for (double k : {1.0 / 3.0, 0.7, 3.0, 1e6}) {
    const AxisRotation r = thesisAxisRotation(2, {0.1, 0.7, 0}, {0.1 * k * 10, 0.7 * k * 10, 0}, 0.01);
    EXPECT_FALSE(std::isnan(r.angleRad)) << k;
    EXPECT_NEAR(r.angleRad, 0, 1e-7) << k;
  }
  // Opposite: cos = -1, RD = 0 counts as counter-clockwise.
  EXPECT_NEAR(thesisAxisRotation(2, {50, 50, 0}, {-50, -50, 0}, 1).angleRad, std::numbers::pi, 1e-12);
}

TEST(ThesisAxisRotation, DegenerateWhenCornerOnTheAxis) {
  EXPECT_TRUE(thesisAxisRotation(2, {50, 50, 0}, {0.2, 0.1, 40}, 1).degenerate);
}

TEST(CubeMotion, CornerZeroTurnsAboutCameraX) {
  // Corner 0 (rel -50,-50,-50) to rel (-50, 50, -50): +90° about x, Rx: (y, z) -> (-z, y).
  const CubeMotion m = rotateCubeAboutAxis(VirtualCube(), 0, 0, {-50, 50, 50}, CubeLimits{});
  ASSERT_TRUE(m.cube);
  EXPECT_TRUE(m.warning.empty());
  expectNear(m.cube->corner(0), {-50, 50, 50});
  expectNear(m.cube->corner(6), {50, -50, 150});
  EXPECT_NEAR(m.cube->sideMm(), 100, kMm);
}

TEST(CubeMotion, CornerOneTurnsAboutCameraY) {
  // Corner 1 (rel 50,-50,-50) to rel (-50,-50,-50): +90° about y, Ry: (x, z) -> (z, -x).
  const CubeMotion m = rotateCubeAboutAxis(VirtualCube(), 1, 1, {-50, -50, 50}, CubeLimits{});
  ASSERT_TRUE(m.cube);
  expectNear(m.cube->corner(1), {-50, -50, 50});
  expectNear(m.cube->corner(7), {50, 50, 150});
}

TEST(CubeMotion, ArcballCarriesCornerOntoTargetDirection) {
  // Corner 6 (rel 50,50,50) onto the +z direction at the same distance 86.60 mm: the turn is
  // acos(1/√3) = 54.7356° about (1,-1,0)/√2, no resize.
  const double lever = 50 * std::sqrt(3.0);
  const CubeMotion m = arcballCube(VirtualCube(), 6, {0, 0, 100 + lever}, CubeLimits{});
  ASSERT_TRUE(m.cube);
  expectNear(m.cube->corner(6), {0, 0, 100 + lever});
  expectNear(m.cube->corner(0), {0, 0, 100 - lever});
  EXPECT_NEAR(m.cube->sideMm(), 100, kMm);
  const Eigen::AngleAxisd turn(m.cube->rotation());
  EXPECT_NEAR(turn.angle(), 0.9553166181245093, 1e-12);
  expectNear(turn.axis(), {std::sqrt(0.5), -std::sqrt(0.5), 0}, 1e-12);
  // Twice as far: uniform resize to 200 mm.
  EXPECT_NEAR(arcballCube(VirtualCube(), 6, {0, 0, 100 + 2 * lever}, CubeLimits{}).cube->sideMm(), 200, kMm);
}

TEST(CubeMotion, EdgeAlongItsAxisShearsTheBox) {
  // Edge 0 (x axis, m = (0,-0.5,-0.5)) moved 20 mm along x: L' = 100·I + (20,0,0)·(0,-1,-1).
  const CubeMotion m = deformCube(VirtualCube(), 0, {20, -50, 50}, CubeLimits{});
  ASSERT_TRUE(m.cube);
  expectNear(m.cube->corner(0), {-30, -50, 50});
  expectNear(m.cube->corner(1), {70, -50, 50});
  expectNear(m.cube->corner(6), {30, 50, 150});
  expectNear(m.cube->edgeMidpoint(6), {-20, 50, 150});  // the opposite edge slides the other way
  expectNear(m.cube->centre(), {0, 0, 100});
  EXPECT_TRUE(m.cube->isDeformed());
  expectNear(m.cube->axisLengthsMm(), {100, std::sqrt(10400.0), std::sqrt(10400.0)});
  expectNear(m.cube->corner(1) - m.cube->corner(0), {100, 0, 0});  // the grabbed edge keeps its length
}

TEST(CubeMotion, EdgeAcrossItsAxisStretchesTheBox) {
  // Edge 0 pulled 10 mm outward (-y): its corners follow, edges 2 and 4 (m·u = 0) stay, edge 6 moves +10 mm.
  const CubeMotion m = deformCube(VirtualCube(), 0, {0, -60, 50}, CubeLimits{});
  ASSERT_TRUE(m.cube);
  expectNear(m.cube->corner(0), {-50, -60, 50});
  expectNear(m.cube->corner(1), {50, -60, 50});
  expectNear(m.cube->edgeMidpoint(2), {0, 50, 50});
  expectNear(m.cube->edgeMidpoint(4), {0, -50, 150});
  expectNear(m.cube->edgeMidpoint(6), {0, 60, 150});
}

TEST(CubeMotion, DeformationThatShearsFlatIsRefused) {
  // d = (0, 48, 48): det factor 1 + m·d/50 = 0.04, shape ratio 0.08 < 0.2.
  const CubeMotion m = deformCube(VirtualCube(), 0, {0, -2, 98}, CubeLimits{});
  EXPECT_FALSE(m.cube);
  EXPECT_EQ(m.warning, "cube: deformation would shear the box flat, refused");
}

TEST(CubeMotion, ResizeClampedToLimits) {
  const CubeMotion m = rotateCubeAboutAxis(VirtualCube(), 2, 2, {1.5, 1.5, 50}, CubeLimits{});
  ASSERT_TRUE(m.cube);
  EXPECT_EQ(m.cube->sideMm(), 5);
  EXPECT_EQ(m.warning, "cube: side clamped to [5.0, 500.0] mm");
}

TEST(TransformAttached, ContourFollowsRotationResizeAndShear) {
  const VirtualCube before;
  // The thesis example's result: side 200, +53.13° about z (cos 0.6, sin 0.8), same centre.
  const VirtualCube after({0, 0, 100},
                          Eigen::Quaterniond(Eigen::AngleAxisd(kAcos06, Eigen::Vector3d::UnitZ())), 200);
  const auto moved = VirtualCube::transformAttached({{10, 0, 100}, {0, 0, 150}}, before, after);
  ASSERT_EQ(moved.size(), 2u);
  expectNear(moved[0], {12, 16, 100});
  expectNear(moved[1], {0, 0, 200});
  const VirtualCube sheared = *deformCube(before, 0, {20, -50, 50}, CubeLimits{}).cube;
  expectNear(VirtualCube::transformAttached({{0, -50, 50}}, before, sheared)[0], {20, -50, 50});
}

}  // namespace
}  // namespace ts::interaction
