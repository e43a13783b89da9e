// A still-image protocol fed as a sequence (issue 14 §1): the table 2.1 grid poses (9 per
// depth, 30-100 mm; the tool jumps 4-70 mm between frames) rendered one per frame. In video
// mode a confident measurement far from the prediction restarts the track, so the jumps do
// not lose the tool and no prediction is written as a measurement; with `stills` every frame
// is measured on its own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic_endoscope.hpp"
#include "app/report/tracking_protocol.hpp"
#include "app/vision/tool_tracker.hpp"
#include "test_camera.hpp"

namespace tv = ts::vision;

namespace {

struct Still {
  cv::Mat image;
  Eigen::Vector3d tip;
};

std::vector<Still> gridStills() {
  const ts::camera::CameraModel cam = ts::testing::scopeCamera();
  std::vector<Still> out;
  for (const int depth : {30, 40, 50, 60, 70, 80, 90, 100}) {
    const double step = std::min(10.0, 0.2 * depth);  // the corners stay in the FOV
    for (int gy = -1; gy <= 1; ++gy) {
      for (int gx = -1; gx <= 1; ++gx) {
        tv::testing::AnalyticScene sc;
        sc.camera = cam;
        sc.seed = static_cast<std::uint32_t>(7000 + depth * 10 + (gy + 1) * 3 + gx + 1);
        tv::testing::AnalyticTool t;
        t.tip = {gx * step, gy * step, static_cast<double>(depth)};
        t.towardsEntry = {-1.0, -0.6, -0.5};
        sc.tools.push_back(t);
        out.push_back({tv::testing::renderAnalytic(sc), t.tip});
      }
    }
  }
  return out;
}

struct Tally {
  int trusted = 0, gross = 0;
  double worstZ = 0, worstXy = 0;
};

Tally track(const std::vector<Still>& stills, bool stillsMode) {
  const ts::camera::CameraModel cam = ts::testing::scopeCamera();
  tv::TrackerConfig config;
  config.stills = stillsMode;
  tv::ToolTracker tracker(cam, {ts::report::protocolTool()}, config);
  Tally t;
  for (std::size_t i = 0; i < stills.size(); ++i) {
    const tv::ToolState& st =
        tracker.process(stills[i].image, static_cast<std::int64_t>(i), i * 1000.0 / 30).at(0);
    if (!st.trusted()) continue;
    ++t.trusted;
    const Eigen::Vector3d e = st.positionMm - stills[i].tip;
    t.worstZ = std::max(t.worstZ, std::abs(e.z()));
    t.worstXy = std::max({t.worstXy, std::abs(e.x()), std::abs(e.y())});
    t.gross += std::abs(e.z()) > 3.0 || std::abs(e.x()) > 1.0 || std::abs(e.y()) > 1.0 ? 1 : 0;
  }
  std::printf("%s: %d of %zu trusted, %d gross, worst |z| %.3f mm, |x|,|y| %.3f mm\n",
              stillsMode ? "stills" : "video", t.trusted, stills.size(), t.gross, t.worstZ, t.worstXy);
  return t;
}

TEST(StillSequence, VideoModeFollowsTheJumpsWithoutGrossErrors) {
  const std::vector<Still> stills = gridStills();
  const Tally t = track(stills, false);
  EXPECT_GE(t.trusted, static_cast<int>(std::ceil(0.9 * static_cast<double>(stills.size()))));
  EXPECT_EQ(t.gross, 0);
}

TEST(StillSequence, StillsModeMeasuresEveryFrameWithinTable21) {
  const std::vector<Still> stills = gridStills();
  const Tally t = track(stills, true);
  EXPECT_EQ(t.trusted, static_cast<int>(stills.size()));
  EXPECT_EQ(t.gross, 0);
}

}  // namespace
