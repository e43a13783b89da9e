// `toolsight report gestures` as a library (issue 13 §2): the generator's
// gestures as numbers, then a small held-out set rendered, tracked and
// classified. The target is >= 95 % recognition for every gesture and
// no cross activation during ordinary two-handed motion.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <tuple>

#include "app/report/gesture_experiment.hpp"
#include "app/report/strip_blob_observation.hpp"
#include "app/sim/simulator.hpp"
#include "vulkan_fixture.hpp"

namespace ts::report {
namespace {

using interaction::ToolGesture;

class GestureReportTest : public ts::testing::VulkanTest {};

camera::CameraModel camera320() {
  camera::CameraModel c = camera::defaultCamera(320, 240);
  c.fov = camera::FovCircle{c.cx, c.cy, 0.48 * 240};
  return c;
}

// The generator's pair gestures put the meeting point where it says, in 3-D:
// cross 16-24 mm behind both strips, triangle at the jaw ends (13 ± 1 mm ahead),
// double triangle 6-8.5 mm ahead; the two shafts pass there one over the other,
// at most pairDepthGapMm apart along the view ray. A lone tool's partner is behind the lens.
TEST(GesturePoses, TheMeetingPointLiesWhereEachGestureSays) {
  const camera::CameraModel cam = camera320();
  const GesturePoseRanges r;
  std::mt19937 rng(5);
  for (const auto& [g, lo, hi] :
       {std::tuple{ToolGesture::Cross, 16.0, 24.0}, std::tuple{ToolGesture::Triangle, -14.0, -12.0},
        std::tuple{ToolGesture::DoubleTriangle, -8.5, -6.0}}) {
    const auto poses = generateGesturePoses(g, 20, cam, r, rng);
    ASSERT_EQ(poses.size(), 20u);
    for (const GesturePose& p : poses) {
      EXPECT_EQ(p.truth, g);
      // tip_g + a·u_g + (gap/2)·z = tip_s + b·u_s - (gap/2)·z: three equations, three unknowns.
      const Eigen::Vector3d ug = (p.grasper.entry - p.grasper.tip).normalized();
      const Eigen::Vector3d us = (p.scissors.entry - p.scissors.tip).normalized();
      Eigen::Matrix3d m;
      m << ug, -us, Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d x = m.colPivHouseholderQr().solve(p.scissors.tip - p.grasper.tip);
      const std::string name(interaction::toolGestureName(g));
      EXPECT_GE(x(0), lo - 1e-6) << name;
      EXPECT_LE(x(0), hi + 1e-6) << name;
      EXPECT_GE(x(1), lo - 1e-6) << name;
      EXPECT_LE(x(1), hi + 1e-6) << name;
      EXPECT_GE(x(2), -1e-6) << name;
      EXPECT_LE(x(2), r.pairDepthGapMm + 1e-6) << name;
    }
  }
  for (const GesturePose& p : generateGesturePoses(ToolGesture::OpenScissors, 10, cam, r, rng)) {
    EXPECT_LT(p.grasper.tip.z(), 0);
    EXPECT_GE(p.scissors.jawDeg, r.openJawMinDeg);
  }
  for (const GesturePose& p : generateGesturePoses(ToolGesture::ClosedGraspers, 10, cam, r, rng)) {
    EXPECT_LT(p.scissors.tip.z(), 0);
    EXPECT_LE(p.grasper.jawDeg, r.closedJawMaxDeg);
  }
}

// A drawn tool (tissue red, a grey shaft 14 px broad from the tip at (160, 120) towards 30°,
// closed jaws 10 px broad and 25 px long ahead of it, a blue strip 5 px along the shaft):
// the image-only observation finds the tip, the shaft's way and direction, the across
// scale (strip length / 5 mm) and closed jaws (spread = 10 / 14 by the blob's length).
TEST(StripBlobObservation, ATrackerlessToolIsSeenFromItsStripAndShaft) {
  const camera::CameraModel cam = camera320();
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(60, 60, 170));
  const cv::Point2d tip(160, 120), d(std::cos(30 * CV_PI / 180), std::sin(30 * CV_PI / 180)), n(-d.y, d.x);
  const auto band = [&](double from, double to, double halfWidth, cv::Scalar colour) {
    const auto pt = [&](double a, double c) {
      const cv::Point2d p = tip + a * d + c * n;
      return cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    };
    const std::vector<cv::Point> quad{pt(from, -halfWidth), pt(to, -halfWidth), pt(to, halfWidth),
                                      pt(from, halfWidth)};
    cv::fillConvexPoly(img, quad, colour, cv::LINE_8);
  };
  band(-5, 150, 7, cv::Scalar(150, 150, 150));  // the shaft and the housing
  band(-30, -5, 5, cv::Scalar(140, 140, 140));  // closed jaws
  band(-2.5, 2.5, 7, cv::Scalar(255, 80, 30));  // the strip (hue 227°)
  const auto o = observeStripBlob(img, gestureTools()[0], cam, vision::JawSpreadParams{});
  ASSERT_TRUE(o.has_value());
  EXPECT_TRUE(o->present);
  EXPECT_TRUE(o->imageOnly);
  EXPECT_NEAR(o->tipPx.x(), 160, 1.0);
  EXPECT_NEAR(o->tipPx.y(), 120, 1.0);
  EXPECT_GT(o->shaftDirPx.dot(Eigen::Vector2d(d.x, d.y)), std::cos(2 * CV_PI / 180));
  EXPECT_NEAR(o->pxPerMm, 14.0 / 5.0, 0.4);
  ASSERT_TRUE(o->jawSpread.has_value());
  EXPECT_LT(*o->jawSpread, 0.9);
  // No strip of the scissors' colour: nothing.
  EXPECT_FALSE(observeStripBlob(img, gestureTools()[1], cam, vision::JawSpreadParams{}).has_value());
}

GestureExperimentOptions smallSet() {
  GestureExperimentOptions o = GestureExperimentOptions::quick();
  o.trainPerGesture = 6;
  o.testPerGesture = 5;
  o.ordinaryMinutes = 0.25;
  return o;
}

TEST_F(GestureReportTest, SmallHeldOutSetIsRecognised) {
  auto r = runGestureExperiment(ctx(), smallSet());
  ASSERT_TRUE(r) << r.message();
  std::cout << formatGestureReport(*r);
  for (ToolGesture g : interaction::allToolGestures()) {
    int n = 0;
    for (int c : r->confusion[static_cast<std::size_t>(g)]) n += c;
    EXPECT_EQ(n, smallSet().testPerGesture) << interaction::toolGestureName(g);
    EXPECT_GE(r->recognitionPct(g), kTargetRecognitionPct) << interaction::toolGestureName(g);
  }
  EXPECT_EQ(r->ordinaryCrossActivations, 0);
  EXPECT_EQ(r->ordinaryCrossFrames, 0);
}

// The full report's sets (`toolsight report gestures`): every gesture >= 95 % and no
// cross during 10 minutes of ordinary motion. Disabled for its length (about 1600
// renders, minutes of CPU: beyond the suite's budget); docs/MENUS.md "Gestures" has
// its figures, SmallHeldOutSetIsRecognised asserts the same targets on a small set.
TEST_F(GestureReportTest, DISABLED_FullHeldOutSetReachesEveryTarget) {
  auto r = runGestureExperiment(ctx(), GestureExperimentOptions{});
  ASSERT_TRUE(r) << r.message();
  std::cout << formatGestureReport(*r);
  for (ToolGesture g : interaction::allToolGestures())
    EXPECT_GE(r->recognitionPct(g), kTargetRecognitionPct) << interaction::toolGestureName(g);
  EXPECT_EQ(r->ordinaryCrossActivations, 0);
}

TEST_F(GestureReportTest, SameSeedsForTrainingAndHeldOutAreRefused) {
  GestureExperimentOptions o = smallSet();
  o.testSeed = o.trainSeed;
  auto r = runGestureExperiment(ctx(), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), "report gestures: the training and held-out seeds must differ");
}

}  // namespace
}  // namespace ts::report
