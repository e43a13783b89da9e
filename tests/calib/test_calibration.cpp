// OpenCV calibration on rendered boards with known intrinsics (issue 3 §1 targets:
// fx, fy within 0.5 %, cx, cy within 1 px, rms < 0.3 px), and the bad-input cases.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "app/calib/calibration.hpp"
#include "synthetic_views.hpp"

namespace ts::calib {
namespace {

using testing::truthCamera;
using testing::truthRenderer;

CalibrationViews renderViews(const BoardSpec& board, double depth_scale, const BoardRenderOptions& base = {}) {
  CalibrationViews views(board);
  const auto poses = testing::coveragePoses(board, truthCamera(), depth_scale);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    BoardRenderOptions o = base;
    o.noise_sigma = 2.0;
    o.seed = static_cast<std::uint32_t>(100 + i);
    const cv::Mat img = truthRenderer().render(board, poses[i], o);
    EXPECT_TRUE(views.add("view" + std::to_string(i) + ".png", img).ok());
  }
  return views;
}

void expectTruth(const CameraModel& m, const char* what) {
  const CameraModel t = truthCamera();
  std::cout << what << ": fx " << m.fx << " fy " << m.fy << " cx " << m.cx << " cy " << m.cy << " k1 " << m.distortion[0]
            << " k2 " << m.distortion[1] << " rms " << m.rms.value_or(-1) << " views " << m.views.value_or(-1) << '\n';
  EXPECT_NEAR(m.fx, t.fx, 0.005 * t.fx) << what;
  EXPECT_NEAR(m.fy, t.fy, 0.005 * t.fy) << what;
  EXPECT_NEAR(m.cx, t.cx, 1.0) << what;
  EXPECT_NEAR(m.cy, t.cy, 1.0) << what;
  ASSERT_TRUE(m.rms.has_value());
  EXPECT_LT(*m.rms, 0.3) << what;
}

TEST(Calibration, ChessboardRecoversTruthIntrinsics) {
  const auto views = renderViews(testing::chessboard9x6(), 1.0);
  EXPECT_EQ(views.views().size(), 12U) << "skipped: " << views.skipped().size();
  auto model = calibrateOpenCv(views);
  ASSERT_TRUE(model.ok()) << model.message();
  expectTruth(*model, "chessboard");
  EXPECT_NEAR(model->distortion[0], -0.28, 0.02);
  EXPECT_FALSE(model->fov.has_value()) << "a rectangular camera has no FOV circle";
}

TEST(Calibration, DotGridRecoversTruthIntrinsics) {
  const auto views = renderViews(testing::dotGrid7x5(), 1.0);
  EXPECT_EQ(views.views().size(), 12U) << "skipped: " << views.skipped().size();
  auto model = calibrateOpenCv(views);
  ASSERT_TRUE(model.ok()) << model.message();
  expectTruth(*model, "dot grid");
}

TEST(Calibration, AsymmetricGridRecoversTruthIntrinsics) {
  const auto views = renderViews(testing::asymmetricGrid4x11(), 1.0);
  EXPECT_GE(views.views().size(), 10U) << "skipped: " << views.skipped().size();
  auto model = calibrateOpenCv(views);
  ASSERT_TRUE(model.ok()) << model.message();
  expectTruth(*model, "asymmetric grid");
}

}  // namespace
}  // namespace ts::calib
