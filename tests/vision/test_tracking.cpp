// Tracking over time on the analytic renderer (issue 3 §4 robustness).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "analytic_endoscope.hpp"
#include "app/vision/tool_tracker.hpp"
#include "app/vision/tracking_thread.hpp"
#include "test_camera.hpp"

namespace tv = ts::vision;
namespace tt = ts::vision::testing;

namespace {

ts::camera::CameraModel camera(int w, int h) { return ts::testing::scopeCamera(w, h); }

std::vector<tv::ToolSpec> specs() {
  tv::ToolSpec blue;
  blue.name = "grasper";
  blue.role = tv::ToolRole::Grasper;
  blue.hueLoDeg = 200;
  blue.hueHiDeg = 250;
  tv::ToolSpec green = blue;
  green.name = "scissors";
  green.role = tv::ToolRole::Scissors;
  green.hueLoDeg = 90;
  green.hueHiDeg = 150;
  return {blue, green};
}

tt::AnalyticTool blueTool(Eigen::Vector3d tip) {
  tt::AnalyticTool t;
  t.tip = tip;
  t.towardsEntry = {-1, -0.6, -0.5};
  return t;
}

tt::AnalyticTool greenTool(Eigen::Vector3d tip) {
  tt::AnalyticTool t;
  t.tip = tip;
  t.towardsEntry = {1, -0.7, -0.5};
  t.markerBgr = {0.2, 0.85, 0.25};
  return t;
}

}  // namespace

TEST(Tracking, TwoToolsCrossWithoutIdentitySwap) {
  const ts::camera::CameraModel cam = camera(640, 480);
  tv::ToolTracker tracker(cam, specs());
  int bothVisible = 0;
  for (int f = 0; f < 14; ++f) {
    const double s = -12.0 + 24.0 * f / 13.0;
    tt::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = 100u + static_cast<std::uint32_t>(f);
    // The markers pass each other (same image x at f ~ 6.5) with the shafts
    // leaving in opposite directions, so neither marker is hidden.
    tt::AnalyticTool blue = blueTool({s, 5.0, 60.0});
    blue.towardsEntry = {-1, 0.6, -0.5};
    sc.tools = {blue, greenTool({-s, -5.0, 70.0})};
    const cv::Mat img = tt::renderAnalytic(sc);
    const auto& st = tracker.process(img, f, f * 33.3);
    ASSERT_EQ(st.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      if (!st[static_cast<std::size_t>(k)].visible) continue;
      const Eigen::Vector2d truth = cam.project(sc.tools[static_cast<std::size_t>(k)].tip);
      const Eigen::Vector2d other = cam.project(sc.tools[static_cast<std::size_t>(1 - k)].tip);
      const Eigen::Vector2d got = st[static_cast<std::size_t>(k)].pixel;
      // Closer to its own tool than to the other one, and near it.
      EXPECT_LT((got - truth).norm(), 12.0) << "frame " << f << " tool " << k;
      if ((truth - other).norm() > 30) {
        EXPECT_LT((got - truth).norm(), (got - other).norm()) << "frame " << f;
      }
    }
    if (st[0].visible && st[1].visible) ++bothVisible;
  }
  EXPECT_EQ(bothVisible, 14);  // every frame: a strong, tight acquisition is visible at once
}

TEST(Tracking, SpecularFlashDoesNotMoveEstimate) {
  const ts::camera::CameraModel cam = camera(640, 480);
  tv::ToolTracker tracker(cam, specs());
  Eigen::Vector3d before{0, 0, 0};
  for (int f = 0; f < 7; ++f) {
    tt::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = 7;
    tt::AnalyticTool t = blueTool({3.0, 1.0, 65.0});
    t.flash = (f == 5);
    sc.tools = {t};
    const cv::Mat img = tt::renderAnalytic(sc);
    const auto& st = tracker.process(img, f, f * 33.3);
    if (f == 4) {
      ASSERT_TRUE(st[0].visible);
      before = st[0].positionMm;
    }
    if (f == 5) {
      EXPECT_TRUE(st[0].visible);
      EXPECT_LT((st[0].positionMm - before).norm(), 0.5) << "the flash moved the estimate";
    }
  }
}

// A confident measurement far outside the innovation gate is a fast move, not a reason to lose
// the tool: the track restarts there at once (flag Restarted) and follows it back.
TEST(Tracking, ConfidentJumpRestartsTheTrackAtOnce) {
  const ts::camera::CameraModel cam = camera(640, 480);
  tv::ToolTracker tracker(cam, specs());
  Eigen::Vector3d before{0, 0, 0};
  for (int f = 0; f < 8; ++f) {
    tt::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = 300u + static_cast<std::uint32_t>(f);
    sc.tools = {blueTool(f == 5 ? Eigen::Vector3d(15.0, 1.0, 65.0) : Eigen::Vector3d(3.0, 1.0, 65.0))};
    const cv::Mat img = tt::renderAnalytic(sc);
    const auto& st = tracker.process(img, f, f * 33.3);
    if (f == 4) {
      ASSERT_TRUE(st[0].visible);
      before = st[0].positionMm;
    }
    if (f == 5) {
      EXPECT_TRUE(st[0].trusted());
      EXPECT_TRUE(st[0].has(tv::TrackFlag::Restarted));
      EXPECT_GT(st[0].confidence, 0.8);
      EXPECT_LT((st[0].positionMm - Eigen::Vector3d(15.0, 1.0, 65.0)).norm(), 1.0);
      EXPECT_GT((st[0].positionMm - before).norm(), 10.0);
    }
    if (f >= 6) {
      EXPECT_TRUE(st[0].trusted());
      EXPECT_LT((st[0].positionMm - Eigen::Vector3d(3.0, 1.0, 65.0)).norm(), 1.0);
    }
  }
}

// track.csv's flags column names every flag, and Uncertain is a doubt: a measured, visible state
// carrying it is not trusted.
TEST(Tracking, UncertainIsNamedAndNotTrusted) {
  EXPECT_EQ(tv::flagNames(0x3fu), "occluded|partial|glare|predicted|restarted|uncertain");
  tv::ToolState st;
  st.visible = st.measured = true;
  EXPECT_TRUE(st.trusted());
  st.flags = tv::flagBit(tv::TrackFlag::Uncertain);
  EXPECT_FALSE(st.trusted());
}

// A whole marker on a clean shaft is measured at full edge support: its covariance is the
// nominal one, and a steady track of it stays trusted (not Uncertain) frame after frame.
TEST(Tracking, WholeMarkerHasFullEdgeSupportAndStaysTrusted) {
  const ts::camera::CameraModel cam = camera(640, 480);
  const tv::TrackerConfig config;
  tv::ToolTracker tracker(cam, specs(), config);
  for (int f = 0; f < 6; ++f) {
    tt::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = 400u + static_cast<std::uint32_t>(f);
    sc.tools = {blueTool(Eigen::Vector3d(3.0, 1.0, 80.0))};
    const cv::Mat img = tt::renderAnalytic(sc);
    const auto& st = tracker.process(img, f, f * 33.3);
    EXPECT_FALSE(st[0].has(tv::TrackFlag::Uncertain)) << f;
    if (f >= 1) {
      EXPECT_TRUE(st[0].trusted()) << f;
    }
  }
}

TEST(Tracking, LostWithinOneFrameReacquiredWithinTwo) {
  const ts::camera::CameraModel cam = camera(640, 480);
  tv::ToolTracker tracker(cam, specs());
  constexpr int kLeave = 4, kBack = 8;
  for (int f = 0; f < 12; ++f) {
    tt::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = 200u + static_cast<std::uint32_t>(f);
    const bool inside = f < kLeave || f >= kBack;
    // Outside: the tip beyond the FOV edge (upper left), along the shaft.
    sc.tools = {blueTool(inside ? Eigen::Vector3d(2.0, 1.0, 60.0) : Eigen::Vector3d(-40.0, -26.0, 55.0))};
    const cv::Mat img = tt::renderAnalytic(sc);
    const auto& st = tracker.process(img, f, f * 33.3);
    if (f == kLeave - 1) {
      EXPECT_TRUE(st[0].visible);
    }
    if (f >= kLeave + 1 && f < kBack) {
      EXPECT_FALSE(st[0].visible) << "frame " << f;
    }
    if (f >= kBack + 1) {
      EXPECT_TRUE(st[0].visible) << "frame " << f;
    }
    EXPECT_FALSE(st[1].visible);
  }
}

// 100 frames of tissue at 320x240 (fewer and smaller than the 300 at
// 640x480, to keep the suite fast): bluish veins and white highlights, no tool.
TEST(Tracking, NoFalseDetectionOnTissue) {
  const ts::camera::CameraModel cam = camera(320, 240);
  tv::ToolTracker tracker(cam, specs());
  for (int f = 0; f < 100; ++f) {
    tt::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = 1000u + static_cast<std::uint32_t>(f) * 13u;
    sc.tissueDepthMm = 60.0 + (f % 10) * 8.0;
    const cv::Mat img = tt::renderAnalytic(sc);
    for (const auto& s : tracker.process(img, f, f * 33.3)) {
      EXPECT_FALSE(s.visible) << "frame " << f;
      EXPECT_FALSE(s.measured) << "frame " << f;
    }
  }
}

TEST(Tracking, ThreadDeliversLatestStates) {
  const ts::camera::CameraModel cam = camera(640, 480);
  tv::TrackingThread thread(std::make_unique<tv::ToolTracker>(cam, specs()));
  tt::AnalyticScene sc;
  sc.camera = cam;
  sc.tools = {blueTool({0.0, 0.0, 60.0})};
  const cv::Mat img = tt::renderAnalytic(sc);
  for (int f = 0; f < 3; ++f) {
    thread.submit(img, f, f * 33.3);
    ASSERT_TRUE(thread.waitFor(f, 10000));
  }
  const auto st = thread.latest();
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].frameIndex, 2);
  EXPECT_TRUE(st[0].visible);
  EXPECT_NEAR(st[0].positionMm.z(), 60.0, 6.0);
}

// view --predict: a state measured at t = 1.0 s moving at (10, 0, -20) mm/s is
// drawn on the frame of t = 1.1 s at +1 mm in x, -2 mm in z, its pixel the
// projection of that point; an invisible state and the frame's own stamps stay.
TEST(TrackingThread, ExtrapolateToCarriesTheStatesToTheNewerFrame) {
  const ts::camera::CameraModel cam = ts::testing::scopeCamera();
  tv::TrackedFrame measured;
  measured.index = 30;
  measured.timeMs = 1000;
  measured.trackedAtMs = 5;
  tv::ToolState moving;
  moving.visible = true;
  moving.positionMm = {4, -2, 60};
  moving.velocityMmPerS = {10, 0, -20};
  moving.pixel = cam.project(moving.positionMm);
  tv::ToolState lost;
  lost.positionMm = {1, 1, 50};
  lost.velocityMmPerS = {100, 0, 0};
  measured.states = {moving, lost};
  tv::TrackedFrame newer;
  newer.index = 33;
  newer.timeMs = 1100;
  newer.capturedAtMs = 77;
  newer.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3));
  tv::TrackedFrame out;
  tv::extrapolateTo(measured, newer, cam, out);
  EXPECT_EQ(out.index, 33);
  EXPECT_EQ(out.capturedAtMs, 77);
  EXPECT_EQ(out.trackedAtMs, 5);
  EXPECT_EQ(out.bgr.data, newer.bgr.data);
  ASSERT_EQ(out.states.size(), 2u);
  EXPECT_NEAR((out.states[0].positionMm - Eigen::Vector3d(5, -2, 58)).norm(), 0, 1e-12);
  const Eigen::Vector2d expected{319.5 + 500 * 5 / 58.0, 239.5 + 500 * -2 / 58.0};  // pinhole, fx 500
  EXPECT_NEAR((out.states[0].pixel - expected).norm(), 0, 1e-9);
  EXPECT_EQ(out.states[1].positionMm, lost.positionMm);
  // Δt <= 0: nothing moves.
  tv::TrackedFrame same;
  tv::extrapolateTo(measured, measured, cam, same);
  EXPECT_EQ(same.states[0].positionMm, moving.positionMm);
}
