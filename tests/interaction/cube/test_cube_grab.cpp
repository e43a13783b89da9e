// The cube's grab state machine and draw data, driven frame by frame with a
// fake clock. Expected poses are worked out by hand (thesis §3.5.2).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "app/interaction/cube_grab.hpp"
#include "cube_driver.hpp"
#include "cube_test_numbers.hpp"

namespace ts::interaction {
namespace {

using testing::expectNear;
using testing::kCamera;
using testing::kMm;

struct Driver : testing::CubeDriver {
  Driver() : CubeDriver(kCamera) {}
};

const CubePoint kCorner2{CubePoint::Kind::Corner, 2};
const CubePoint kCorner3{CubePoint::Kind::Corner, 3};
const CubePoint kCentre{CubePoint::Kind::Centre, 0};

TEST(CubeGrab, HoverWithin3dRadiusShowsHereAndIndex) {
  Driver d;
  EXPECT_TRUE(d.step(Eigen::Vector3d(-47, 54, 50), false).empty());  // 5 mm from corner 3
  ASSERT_TRUE(d.grab.hovered());
  EXPECT_EQ(*d.grab.hovered(), kCorner3);
  const CubeDraw draw = d.grab.draw();
  ASSERT_TRUE(draw.hereLabel);
  EXPECT_EQ(draw.hereLabel->text, "Here 3");
  expectNear(draw.hereLabel->anchorMm, {-50, 50, 50});
  EXPECT_FALSE(draw.grabbedPointMm);

  d.step(Eigen::Vector3d(1, 0, 100), false);
  EXPECT_EQ(*d.grab.hovered(), kCentre);
  EXPECT_EQ(d.grab.draw().hereLabel->text, "Here C");
  d.step(Eigen::Vector3d(20, 20, 80), false);  // 35 mm from the centre, nothing within 20 px
  EXPECT_FALSE(d.grab.hovered());
  EXPECT_FALSE(d.grab.draw().hereLabel);
}

TEST(CubeGrab, HoverWithinImageRadiusOnTheSameRay) {
  Driver d;
  d.step(Eigen::Vector3d(60, 60, 60), false);  // 17.3 mm behind corner 2 on its ray: 0 px
  ASSERT_TRUE(d.grab.hovered());
  EXPECT_EQ(*d.grab.hovered(), kCorner2);
  d.step(Eigen::Vector3d(50, 50, 80), false);  // 30 mm, 300 px from corner 2's pixel
  EXPECT_FALSE(d.grab.hovered());
  CubeGrab noImage("pointer", PinholeProjection{});
  FrameInput in;
  in.tools.push_back({"pointer", "other", true, {0, 0}, {60, 60, 60}, {0, 0}});
  (void)noImage.update(in);
  EXPECT_FALSE(noImage.hovered());
}

TEST(CubeGrab, NoHoverWhenUntrustedOrLinkLost) {
  Driver d;
  d.step(Eigen::Vector3d(-47, 54, 50), false, /*trusted=*/false);
  EXPECT_FALSE(d.grab.hovered());
  d.step(Eigen::Vector3d(-47, 54, 50), false, true, /*linkOk=*/false);
  EXPECT_FALSE(d.grab.hovered());
}

TEST(CubeGrab, PressWhileHoveringGrabsAndReleaseLetsGo) {
  Driver d;
  const Eigen::Vector3d tip(2, -3, 104);  // 5.4 mm from the centre
  d.step(tip, false);
  const EventList grabbed = d.step(tip, true);
  ASSERT_EQ(grabbed.size(), 1u);
  EXPECT_EQ(
      grabbed[0].toJsonLine(),
      R"({"t":0.08,"type":"cube_grabbed","tool":"pointer","point":"centre","index":0,"motion":"translate"})");
  ASSERT_TRUE(d.grab.grabbed());
  EXPECT_TRUE(d.step(tip + Eigen::Vector3d(5, -7, 12), true).empty());
  expectNear(d.grab.cube().centre(), {5, -7, 112});
  expectNear(*d.grab.draw().grabbedPointMm, {5, -7, 112});
  const EventList released = d.step(tip + Eigen::Vector3d(5, -7, 12), false);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].toJsonLine(),
            R"({"t":0.16,"type":"cube_released","tool":"pointer","point":"centre","index":0,)"
            R"("reason":"button_released","centre_mm":[5.0,-7.0,112.0],"rotation_wxyz":[1.0,0.0,0.0,0.0],)"
            R"("side_mm":100.0,"axes_mm":[100.0,100.0,100.0]})");
  EXPECT_FALSE(d.grab.grabbed());
  d.step(tip + Eigen::Vector3d(30, 0, 0), false);
  expectNear(d.grab.cube().centre(), {5, -7, 112});  // let go: the cube stays
}

TEST(CubeGrab, ButtonHeldBeforeHoverDoesNotGrab) {
  Driver d;
  d.step(Eigen::Vector3d(40, 0, 100), true);  // pressed away from every point
  EXPECT_TRUE(d.step(Eigen::Vector3d(1, 0, 100), true).empty());
  EXPECT_FALSE(d.grab.grabbed());
  d.step(Eigen::Vector3d(1, 0, 100), false);
  EXPECT_EQ(d.step(Eigen::Vector3d(1, 0, 100), true).size(), 1u);
  EXPECT_TRUE(d.grab.grabbed());
}

TEST(CubeGrab, NoJumpOnGrabAndPointFollowsTipWithItsOffset) {
  Driver d;
  const Eigen::Vector3d offset(2, -3, 4);  // tip to corner 5 (50,-50,150) is -offset, 5.4 mm
  const Eigen::Vector3d tip = Eigen::Vector3d(50, -50, 150) + offset;
  const VirtualCube before = d.grab.cube();
  d.step(tip, false);
  d.step(tip, true);
  d.step(tip, true);
  for (int i = 0; i < VirtualCube::kCorners; ++i) expectNear(d.grab.cube().corner(i), before.corner(i));
  const Eigen::Vector3d moved = tip + Eigen::Vector3d(-10, 15, 5);
  d.step(moved, true);
  expectNear(d.grab.cube().corner(5), moved - offset);  // arcball: corner 5 stays under the tip
  expectNear(d.grab.cube().centre(), {0, 0, 100});
}

TEST(CubeGrab, ThesisRotationAboutZWithResize) {
  // Fig. 3.11: grab corner 2 at (50,50,50), drag it to Cc' = (-20, 140): side 200, θ = acos 0.6 = 53.13°
  // counter-clockwise; corner i goes to C + 2·Rz(θ)(corner i - C).
  Driver d;
  d.step(Eigen::Vector3d(50, 50, 50), false);
  d.step(Eigen::Vector3d(50, 50, 50), true);
  d.step(Eigen::Vector3d(-20, 140, 50), true);
  const VirtualCube& c = d.grab.cube();
  EXPECT_NEAR(c.sideMm(), 200, kMm);
  expectNear(c.centre(), {0, 0, 100});
  expectNear(c.corner(2), {-20, 140, 0});
  expectNear(c.corner(0), {20, -140, 0});
  expectNear(c.corner(4), {20, -140, 200});
  const EventList released = d.step(Eigen::Vector3d(-20, 140, 50), false);
  ASSERT_EQ(released.size(), 1u);
  // q = (cos θ/2, 0, 0, sin θ/2) = (2/√5, 0, 0, 1/√5).
  EXPECT_EQ(released[0].fields["rotation_wxyz"].dump(), "[0.894427,0.0,0.0,0.447214]");
  EXPECT_EQ(released[0].fields["side_mm"].get<double>(), 200.0);
}

TEST(CubeGrab, ResizeAlongTheDiagonalAndClampWarnsOnce) {
  Driver d;
  d.step(Eigen::Vector3d(50, 50, 50), false);
  d.step(Eigen::Vector3d(50, 50, 50), true);
  EXPECT_TRUE(d.step(Eigen::Vector3d(75, 75, 50), true).empty());  // |Cc'| / |Cc| = 1.5
  // The thesis's angle from acos of the dot product: at cos ≈ 1 acos resolves only ~1.5e-8 rad
  // (√ of the double epsilon), ~1e-6 mm at this lever.
  constexpr double kAcosMm = 1e-5;
  EXPECT_NEAR(d.grab.cube().sideMm(), 150, kMm);
  expectNear(d.grab.cube().corner(2), {75, 75, 25}, kAcosMm);
  const EventList warned = d.step(Eigen::Vector3d(1.5, 1.5, 50), true);  // ratio 0.03: side 3 mm
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_EQ(
      warned[0].toJsonLine(),
      R"({"t":0.16,"type":"warning","source":"cube","message":"cube: side clamped to [5.0, 500.0] mm"})");
  EXPECT_EQ(d.grab.cube().sideMm(), 5);
  EXPECT_TRUE(d.step(Eigen::Vector3d(1.2, 1.2, 50), true).empty());  // same warning: not repeated
}

// A gap in the pointer of at most lostTimeoutS (0.1 s: two frames at 25 fps)
// keeps the grab with the cube still; the frame past it releases (tool_lost).
TEST(CubeGrab, ToolLostForAtMostTheTimeoutHoldsTheCubeStill) {
  Driver d;
  d.step(Eigen::Vector3d(1, 0, 100), false);
  d.step(Eigen::Vector3d(1, 0, 100), true);
  d.step(Eigen::Vector3d(11, 0, 100), true);
  EXPECT_TRUE(d.step(Eigen::Vector3d(31, 0, 100), true, /*trusted=*/false).empty());  // gap 0
  EXPECT_TRUE(d.step(std::nullopt, true).empty());                                    // 0.04 s
  EXPECT_TRUE(d.step(Eigen::Vector3d(31, 0, 100), true, /*trusted=*/false).empty());  // 0.08 s
  ASSERT_TRUE(d.grab.grabbed());
  expectNear(d.grab.cube().centre(), {10, 0, 100});                // the untrusted samples did not move it
  EXPECT_TRUE(d.step(Eigen::Vector3d(21, 0, 100), true).empty());  // back: follows the tip again
  expectNear(d.grab.cube().centre(), {20, 0, 100});
}

TEST(CubeGrab, ToolLostForLongerThanTheTimeoutReleases) {
  Driver d;
  d.step(Eigen::Vector3d(1, 0, 100), false);
  d.step(Eigen::Vector3d(1, 0, 100), true);
  d.step(Eigen::Vector3d(11, 0, 100), true);
  for (int gapFrame = 0; gapFrame < 3; ++gapFrame)  // 0, 0.04, 0.08 s into the gap
    EXPECT_TRUE(d.step(Eigen::Vector3d(31, 0, 100), true, /*trusted=*/false).empty());
  const EventList lost = d.step(Eigen::Vector3d(31, 0, 100), true, /*trusted=*/false);  // 0.12 s
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].type, "cube_released");
  EXPECT_EQ(lost[0].fields["reason"], "tool_lost");
  expectNear(d.grab.cube().centre(), {10, 0, 100});
  EXPECT_FALSE(d.grab.grabbed());

  d.step(Eigen::Vector3d(11, 0, 100), false);
  d.step(Eigen::Vector3d(11, 0, 100), true);
  ASSERT_TRUE(d.grab.grabbed());
  for (int gapFrame = 0; gapFrame < 3; ++gapFrame) EXPECT_TRUE(d.step(std::nullopt, true).empty());
  const EventList absent = d.step(std::nullopt, true);
  ASSERT_EQ(absent.size(), 1u);
  EXPECT_EQ(absent[0].fields["reason"], "tool_lost");
}

// Releasing the button during a gap lets go at once: the switch is not the tracker.
TEST(CubeGrab, ButtonReleasedDuringAGapReleasesAtOnce) {
  Driver d;
  d.step(Eigen::Vector3d(1, 0, 100), false);
  d.step(Eigen::Vector3d(1, 0, 100), true);
  EXPECT_TRUE(d.step(Eigen::Vector3d(5, 0, 100), true, /*trusted=*/false).empty());
  const EventList released = d.step(Eigen::Vector3d(5, 0, 100), false, /*trusted=*/false);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].fields["reason"], "button_released");
}

TEST(CubeGrab, LinkLostReleases) {
  Driver d;
  d.step(Eigen::Vector3d(1, 0, 100), false);
  d.step(Eigen::Vector3d(1, 0, 100), true);
  const EventList lost = d.step(Eigen::Vector3d(5, 0, 100), true, true, /*linkOk=*/false);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].fields["reason"], "link_lost");
  EXPECT_FALSE(d.grab.grabbed());
  expectNear(d.grab.cube().centre(), {0, 0, 100});
}

TEST(CubeGrab, EdgeMidpointGrabDeformsAndSetCubeReleases) {
  Driver d;
  d.step(Eigen::Vector3d(0, -50, 50), false);
  EXPECT_EQ(d.grab.draw().hereLabel->text, "Here E0");
  const EventList grabbed = d.step(Eigen::Vector3d(0, -50, 50), true);
  ASSERT_EQ(grabbed.size(), 1u);
  EXPECT_EQ(grabbed[0].fields["motion"], "deform");
  d.step(Eigen::Vector3d(20, -50, 50), true);
  expectNear(d.grab.cube().corner(0), {-30, -50, 50});
  EXPECT_EQ(d.grab.draw().sideLabel.text, "100.0 x 102.0 x 102.0 mm");
  const EventList replaced = d.grab.setCube(VirtualCube(), 1.0);
  ASSERT_EQ(replaced.size(), 1u);
  EXPECT_EQ(replaced[0].fields["reason"], "replaced");
  EXPECT_FALSE(d.grab.grabbed());
  EXPECT_FALSE(d.grab.cube().isDeformed());
}

TEST(CubeDraw, DepthCueSideLabelAndFacesFarToNear) {
  CubeDrawParams p;
  p.translucentFaces = true;
  const CubeDraw draw = cubeDraw(VirtualCube(), std::nullopt, std::nullopt, p);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(draw.edges[static_cast<std::size_t>(k)].alpha, 1.0, 1e-12) << k;
  for (int k = 4; k < 8; ++k) EXPECT_NEAR(draw.edges[static_cast<std::size_t>(k)].alpha, 0.3, 1e-12) << k;
  for (int k = 8; k < 12; ++k) EXPECT_NEAR(draw.edges[static_cast<std::size_t>(k)].alpha, 0.65, 1e-12) << k;
  expectNear(draw.edges[8].aMm, {-50, -50, 50});
  expectNear(draw.edges[8].bMm, {-50, -50, 150});
  EXPECT_EQ(draw.sideLabel.text, "100.0 mm");
  expectNear(draw.sideLabel.anchorMm, {0, -50, 50});
  ASSERT_EQ(draw.faces.size(), 6u);
  for (const Eigen::Vector3d& c : draw.faces.front().cornersMm) EXPECT_EQ(c.z(), 150);
  for (const Eigen::Vector3d& c : draw.faces.back().cornersMm) EXPECT_EQ(c.z(), 50);
  EXPECT_NEAR(draw.faces.front().alpha, 0.15, 1e-12);
  EXPECT_TRUE(cubeDraw(VirtualCube(), std::nullopt, std::nullopt, CubeDrawParams{}).faces.empty());
}

}  // namespace
}  // namespace ts::interaction
