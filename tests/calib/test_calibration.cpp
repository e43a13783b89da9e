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

CalibrationViews renderViews(const BoardSpec& board, double depthScale, const BoardRenderOptions& base = {}) {
  CalibrationViews views(board);
  const auto poses = testing::coveragePoses(board, truthCamera(), depthScale);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    BoardRenderOptions o = base;
    o.noiseSigma = 2.0;
    o.seed = static_cast<std::uint32_t>(100 + i);
    const cv::Mat img = truthRenderer().render(board, poses[i], o);
    EXPECT_TRUE(views.add("view" + std::to_string(i) + ".png", img).ok());
  }
  return views;
}

void expectTruth(const camera::CameraModel& m, const char* what) {
  const camera::CameraModel t = truthCamera();
  std::cout << what << ": fx " << m.fx << " fy " << m.fy << " cx " << m.cx << " cy " << m.cy << " k1 "
            << m.distortion[0] << " k2 " << m.distortion[1] << " rms " << m.rms.value_or(-1) << " views "
            << m.views.value_or(-1) << '\n';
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

namespace ts::calib {
namespace {

cv::Mat blankImage() {
  BoardRenderOptions o = testing::noisyOptions(77);
  return truthRenderer().renderWhite(o);
}

TEST(CalibrationInput, PatternNotFoundIsListedAndSkipped) {
  const auto board = testing::chessboard9x6();
  CalibrationViews views(board);
  const auto poses = testing::coveragePoses(board, truthCamera(), 1.0);
  for (std::size_t i = 0; i < 6; ++i)
    ASSERT_TRUE(views
                    .add("good" + std::to_string(i),
                         truthRenderer().render(board, poses[i], testing::noisyOptions(1)))
                    .ok());
  ASSERT_TRUE(views.add("white.png", blankImage()).ok());
  ASSERT_TRUE(views.add("dots.png", truthRenderer().render(testing::dotGrid7x5(), poses[0], {})).ok());
  EXPECT_EQ(views.views().size(), 6U);
  EXPECT_EQ(views.skipped(), (std::vector<std::string>{"white.png", "dots.png"}));
  EXPECT_EQ(views.frameCount(), 8);
  auto model = calibrateOpenCv(views);
  ASSERT_TRUE(model.ok()) << model.message();
  EXPECT_EQ(model->views.value(), 6);
}

TEST(CalibrationInput, FewerThanFiveViewsIsAnError) {
  const auto board = testing::chessboard9x6();
  CalibrationViews views(board);
  const auto poses = testing::coveragePoses(board, truthCamera(), 1.0);
  for (std::size_t i = 0; i < 4; ++i)
    ASSERT_TRUE(views.add("good" + std::to_string(i), truthRenderer().render(board, poses[i], {})).ok());
  ASSERT_TRUE(views.add("white.png", blankImage()).ok());
  auto model = calibrateOpenCv(views);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.message(), "only 4 of 5 images show the chessboard 9x6; calibration needs at least 5");
}

TEST(CalibrationInput, ImagesOfDifferentSizesAreAnError) {
  CalibrationViews views(testing::chessboard9x6());
  ASSERT_TRUE(views.add("a.png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))).ok());
  auto s = views.add("b.png", cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "b.png: image is 320x240 but a.png is 640x480 (all images must have one size)");
}

}  // namespace
}  // namespace ts::calib
