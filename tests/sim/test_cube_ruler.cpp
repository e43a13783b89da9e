// Thesis table 3.4 (app/report/cube_ruler): the protocol's geometry as numbers
// (no renderer), then a short run through the simulator, the ToolTracker and
// CubeGrab asserting the 0.2 mm target.
#include <gtest/gtest.h>

#include <cmath>

#include "app/interaction/cube_grab.hpp"
#include "app/report/cube_ruler.hpp"
#include "vulkan_fixture.hpp"

namespace ts::report {
namespace {

camera::CameraModel pinhole() { return camera::defaultCamera(640, 480); }

TEST(CubeRuler, LayoutPutsTheFarFaceInTheRulersPlane) {
  const CubeRulerOptions o;
  for (int depth : {50, 75, 100}) {
    const CubeRulerLayout l = cubeRulerLayout(o, depth);
    EXPECT_DOUBLE_EQ(l.placedCentre.z() + 15.0, depth);
    EXPECT_NEAR((l.placedCentre - l.startCentre - o.bringMm).norm(), 0.0, 1e-12);
    // The grab tip on the start centre's viewing ray, on its far face.
    EXPECT_NEAR(l.grabTip.normalized().cross(l.startCentre.normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(l.grabTip.z(), l.startCentre.z() + 15.0, 1e-12);
    EXPECT_NEAR(l.placeTip.z(), depth, 1e-12);
  }
}

TEST(CubeRuler, TheRulerReadsCameraMillimetresInItsPlane) {
  const CubeRulerLayout l = cubeRulerLayout({}, 80);
  const camera::CameraModel cam = pinhole();
  // The cube's corner sits at the 10 mm mark of both rulers.
  EXPECT_NEAR(rulerReading(cam, l, {-15, -15, 80}, 0), 10.0, 1e-9);
  EXPECT_NEAR(rulerReading(cam, l, {-15, -15, 80}, 1), 10.0, 1e-9);
  EXPECT_NEAR(rulerReading(cam, l, {12.5, 3, 80}, 0), 37.5, 1e-9);
  // Thesis §3.5.3 (u = f·x / z): a 30 mm edge at depth zc covers 30·Z / zc of a ruler at Z.
  for (double zc : {76.0, 80.0, 85.0}) {
    const double len = rulerReading(cam, l, {15, -15, zc}, 0) - rulerReading(cam, l, {-15, -15, zc}, 0);
    EXPECT_NEAR(len, 30.0 * 80.0 / zc, 1e-9) << zc;
  }
}

TEST(CubeRuler, ScriptPressesOnTheCubeAndReleasesOnTheRuler) {
  const CubeRulerOptions o;
  const CubeRulerLayout l = cubeRulerLayout(o, 60);
  const sim::MotionScript s = cubeRulerScript(o, l, 1);
  ASSERT_EQ(s.tools.size(), 1u);
  const CubeRulerTimeline tl;
  const sim::ToolTrack& track = s.tools.front();
  EXPECT_FALSE(sim::poseAt(track, tl.pressS - 0.01).switches[0]);
  EXPECT_TRUE(sim::poseAt(track, tl.pressS).switches[0]);
  EXPECT_NEAR((sim::poseAt(track, tl.pressS).tip - l.grabTip).norm(), 0.0, 1e-12);
  EXPECT_TRUE(sim::poseAt(track, tl.releaseS - 0.01).switches[0]);
  EXPECT_NEAR((sim::poseAt(track, tl.releaseS - 0.01).tip - l.placeTip).norm(), 0.0, 1e-12);
  EXPECT_FALSE(sim::poseAt(track, tl.releaseS).switches[0]);
  EXPECT_GT(s.frameCount() / s.fps, tl.releaseS);
  EXPECT_GT(rulerProps(l).size(), 80u);  // two bodies and their millimetre ticks
}

TEST(CubeRuler, TheTipOnTheFarFaceHoversTheCentreThroughTheImageRadius) {
  const CubeRulerOptions o;
  const camera::CameraModel cam = pinhole();
  for (int depth : {50, 100}) {
    const CubeRulerLayout l = cubeRulerLayout(o, depth);
    interaction::CubeGrab grab("grasper", {cam.fx, cam.fy, cam.cx, cam.cy}, {},
                               interaction::VirtualCube(l.startCentre, Eigen::Quaterniond::Identity(), 30));
    interaction::FrameInput in;
    interaction::ToolSample t;
    t.name = "grasper";
    t.trusted = true;
    t.tipMm = l.grabTip;
    in.tools.push_back(t);
    (void)grab.update(in);
    ASSERT_TRUE(grab.hovered().has_value()) << depth;
    EXPECT_EQ(grab.hovered()->kind, interaction::CubePoint::Kind::Centre) << depth;
  }
}

class CubeRulerSim : public ts::testing::VulkanTest {};

// Two depths, one render pass, 15 fps: the full protocol is `toolsight report cube`.
TEST_F(CubeRulerSim, TheCubeMatches30MmOfRulerWithinTolerance) {
  CubeRulerOptions o = CubeRulerOptions::quick();
  o.subpixelPasses = 1;
  o.fps = 15;
  auto r = runCubeRulerReport(ctx(), o);
  ASSERT_TRUE(r) << r.message();
  ASSERT_EQ(r->rows.size(), 2u);
  for (const CubeRulerRow& row : r->rows) {
    EXPECT_TRUE(row.grabbedCentre) << row.depthMm;
    EXPECT_EQ(row.releaseReason, "button_released") << row.depthMm;
    EXPECT_NEAR(row.farFaceDepthMm, row.depthMm, 0.6) << row.depthMm;
    EXPECT_NEAR(row.lengthXMm, 30.0, kCubeRulerToleranceMm) << row.depthMm;
    EXPECT_NEAR(row.lengthYMm, 30.0, kCubeRulerToleranceMm) << row.depthMm;
  }
  std::printf("%s", formatCubeRulerReport(*r).c_str());
}

}  // namespace
}  // namespace ts::report
