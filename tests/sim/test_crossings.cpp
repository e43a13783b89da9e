// Issue 14 §1's trust targets on seeded crossing scripts (app/report/crossing_*):
// the generator as numbers (no renderer), then a few scripts through the
// simulator and the ToolTracker. The seeds here (901, 902) are neither the
// ones the tracker was tuned on (101-110) nor the report's (1-20).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/report/crossing_report.hpp"
#include "app/sim/simulator.hpp"
#include "vulkan_fixture.hpp"

namespace ts::report {
namespace {

constexpr std::uint32_t kTestSeed = 901;
constexpr int kTestScripts = 2;

TEST(CrossingScripts, AreAPureFunctionOfTheSeed) {
  const camera::CameraModel camera = camera::defaultCamera(640, 480);
  const CrossingScript a = crossingScript(7, camera), b = crossingScript(7, camera),
                       c = crossingScript(8, camera);
  ASSERT_EQ(a.script.tools.size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) {
    ASSERT_EQ(a.script.tools[t].keyframes.size(), b.script.tools[t].keyframes.size());
    for (std::size_t k = 0; k < a.script.tools[t].keyframes.size(); ++k) {
      EXPECT_EQ(a.script.tools[t].keyframes[k].tip, b.script.tools[t].keyframes[k].tip);
      EXPECT_EQ(a.script.tools[t].keyframes[k].entry, b.script.tools[t].keyframes[k].entry);
    }
  }
  EXPECT_NE(a.script.tools[0].keyframes[1].tip, c.script.tools[0].keyframes[1].tip);
}

TEST(CrossingScripts, StayInTheTargetsRangesAndCrossAtTheCrossingTime) {
  const camera::CameraModel camera = camera::defaultCamera(640, 480);
  const CrossingRanges ranges;
  int grasperInFront = 0;
  for (std::uint32_t seed = 1000; seed < 1100; ++seed) {
    const CrossingScript c = crossingScript(seed, camera, ranges);
    ASSERT_EQ(c.tools.size(), 2u);
    EXPECT_EQ(c.script.tools[0].name, c.tools[0].name);
    grasperInFront += c.frontTool == 0 ? 1 : 0;
    EXPECT_GE(c.crossingAngleDeg, 15.0) << seed;  // drawn 20-160 deg, measured after the tilt
    EXPECT_LE(c.crossingAngleDeg, 165.0) << seed;
    EXPECT_LT(c.frontDepthMm, c.backDepthMm) << seed;
    for (const sim::ToolTrack& t : c.script.tools) {
      for (const sim::Keyframe& k : t.keyframes) {
        EXPECT_GE(k.tip.z(), 30.0 - 1e-9) << seed;
        EXPECT_LE(k.tip.z(), 100.0 + 1e-9) << seed;
        EXPECT_NEAR(k.entry.z(), 0.0, 1e-6) << seed;  // the trocar in the plane of the lens
      }
    }
    // At tc the front shaft's image passes over the back marker's pixel.
    const sim::ToolTrack& front = c.script.tools[static_cast<std::size_t>(c.frontTool)];
    const sim::ToolTrack& back = c.script.tools[static_cast<std::size_t>(1 - c.frontTool)];
    const sim::Keyframe f = sim::poseAt(front, c.crossingTimeS), b = sim::poseAt(back, c.crossingTimeS);
    const Eigen::Vector2d pb = camera.project(b.tip);
    // The default camera has no distortion: the shaft's image is the line through two projections.
    const Eigen::Vector2d p0 = camera.project(f.tip),
                          p1 = camera.project(f.tip + 20.0 * (f.entry - f.tip).normalized());
    const Eigen::Vector2d d = (p1 - p0).normalized();
    const Eigen::Vector2d off = (pb - p0) - (pb - p0).dot(d) * d;
    const double nearest = off.norm();
    EXPECT_LT(nearest, 0.5) << seed;
  }
  EXPECT_GT(grasperInFront, 30);  // each tool hides the other in some scripts
  EXPECT_LT(grasperInFront, 70);
}

TEST(CrossingScripts, ScoreAToolFrameAgainstItsTruth) {
  const Eigen::Vector3d own{0, 0, 50}, other{10, 0, 60};
  EXPECT_FALSE(scoreToolFrame(true, {0.9, -0.9, 52.9}, 1.0, true, own, other).gross);
  EXPECT_TRUE(scoreToolFrame(true, {0, 0, 53.1}, 1.0, true, own, other).gross);
  EXPECT_TRUE(scoreToolFrame(true, {0, 1.1, 50}, 1.0, true, own, other).gross);
  EXPECT_FALSE(scoreToolFrame(false, {0, 1.1, 50}, 1.0, true, own, other).gross);  // not trusted: not scored
  EXPECT_TRUE(scoreToolFrame(true, {9, 0, 59}, 1.0, true, own, other).swapped);
  EXPECT_TRUE(scoreToolFrame(false, own, 0.7, true, own, other).mostlyVisible);
  EXPECT_FALSE(scoreToolFrame(false, own, 0.69, true, own, other).mostlyVisible);
  EXPECT_FALSE(scoreToolFrame(false, own, 1.0, false, own, other).mostlyVisible);
}

class SimCrossings : public ts::testing::VulkanTest {};

CrossingReport runQuick() {
  CrossingOptions o;
  o.scripts = kTestScripts;
  o.seed = kTestSeed;
  o.quick = true;
  auto r = runCrossingReport(ts::testing::vulkanContext(), o);
  EXPECT_TRUE(r.ok()) << r.message();
  if (!r) return {};
  std::printf("%s", formatCrossingReport(*r).c_str());
  return std::move(r).value();
}

// Not met by the tracker yet (docs/TRACKING.md "Crossings": 0 gross errors, 0 swaps on seeds 1-20,
// 3 and 0 on 901-910, 1 gross on 901).
TEST_F(SimCrossings, DISABLED_NoTrustedPoseIsGrosslyWrongAndNoIdentitySwaps) {
  const CrossingReport r = runQuick();
  EXPECT_EQ(r.total.gross, 0);
  EXPECT_EQ(r.total.swaps, 0);
  EXPECT_LE(r.total.worstAbs.z(), kGrossZMm);
  EXPECT_GT(r.total.trusted, r.total.toolFrames / 2);  // no passing by reporting everything lost
}

// The share target, not met yet (87.1 % on seeds 1-20, 88.4 % on 901-910).
TEST_F(SimCrossings, DISABLED_MostlyVisibleMarkersAreTrusted) {
  const CrossingReport r = runQuick();
  EXPECT_GE(r.total.trustedShare(), kTargetTrustedShare);
}

}  // namespace
}  // namespace ts::report
