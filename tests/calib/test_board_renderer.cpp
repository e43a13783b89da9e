// The board renderer as numbers: detected board points land where the camera
// model projects them (so the renderer and camera::CameraModel agree on distortion and
// on the pixel-centre convention), and the FOV circle is found where it was drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "app/calib/calibration.hpp"
#include "app/calib/fov_circle.hpp"
#include "synthetic_views.hpp"

namespace ts::calib {
namespace {

using testing::truthCamera;
using testing::truthRenderer;

struct Agreement {
  double rms = 0.0;
  double max = 0.0;
};

// Detected vs projected board points; a grid detected in reverse order (OpenCV
// may start at either end of a symmetric board) is compared reversed.
Agreement compareWithProjection(const BoardSpec& board, const BoardPose& pose, const cv::Mat& img) {
  const auto found = detectBoard(img, board);
  EXPECT_EQ(found.size(), static_cast<std::size_t>(board.cols * board.rows));
  if (found.empty()) return {1e9, 1e9};
  std::vector<cv::Point3d> cam;
  for (const auto& p : boardPoints(board)) {
    const cv::Vec3d c = pose.rotation * cv::Vec3d(p.x, p.y, p.z) + pose.translation;
    cam.emplace_back(c[0], c[1], c[2]);
  }
  std::vector<cv::Point2d> proj;
  const camera::CameraModel truth = truthCamera();
  cv::projectPoints(cam, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera::cameraMatrix(truth),
                    camera::distortionCoefficients(truth), proj);
  const bool reversed = cv::norm(cv::Point2d(found.front()) - proj.front()) >
                        cv::norm(cv::Point2d(found.back()) - proj.front());
  Agreement a;
  for (std::size_t i = 0; i < proj.size(); ++i) {
    const cv::Point2d d = cv::Point2d(found[reversed ? proj.size() - 1 - i : i]) - proj[i];
    a.rms += d.dot(d);
    a.max = std::max(a.max, std::hypot(d.x, d.y));
  }
  a.rms = std::sqrt(a.rms / static_cast<double>(proj.size()));
  return a;
}

TEST(BoardRenderer, ChessboardCornersLandOnTheirProjection) {
  const auto board = testing::chessboard9x6();
  const auto pose = testing::poseLookingAt(board, truthCamera(), 420, 170, 230, 20, -25, 12);
  const auto a = compareWithProjection(board, pose, truthRenderer().render(board, pose, {}));
  EXPECT_LT(a.rms, 0.1);
  EXPECT_LT(a.max, 0.25);
}

TEST(BoardRenderer, DotCentresLandOnTheirProjection) {
  const auto board = testing::dotGrid7x5();
  const auto pose = testing::poseLookingAt(board, truthCamera(), 230, 300, 250, -15, 20, -8);
  const auto a = compareWithProjection(board, pose, truthRenderer().render(board, pose, {}));
  EXPECT_LT(a.rms, 0.1);
  EXPECT_LT(a.max, 0.25);
}

TEST(BoardRenderer, PixelZeroIsTheCentreOfTheTopLeftPixel) {
  // A camera without distortion looking at a white plane with one black square
  // [0, s]² of the chessboard's top-left square: its edges fall at known pixels.
  camera::CameraModel cam;
  cam.width = 64;
  cam.height = 48;
  cam.fx = cam.fy = 100.0;
  cam.cx = 10.0;
  cam.cy = 20.0;
  auto r = BoardRenderer::create(cam, 4);
  ASSERT_TRUE(r.ok()) << r.message();
  BoardSpec board{PatternKind::Chessboard, 2, 2, 10.0, 0.3};
  BoardPose pose;
  pose.translation = {10.0, 0.0, 100.0};  // board square (-1,-1) spans x in [0, 10] mm → u in [10, 20] px
  const cv::Mat img = r->render(board, pose, {});
  // Top-left square: x in [-10, 0] mm on the board = [0, 10] mm in the camera → u in [10, 20] px,
  // y in [-10, 0] mm → v in [10, 20] px. Pixel 10 straddles the edge at u = 10 → half black.
  const double black = 30.0;
  const double white = 220.0;
  EXPECT_NEAR(img.at<uchar>(15, 10), (black + white) / 2.0, 1.0);
  EXPECT_NEAR(img.at<uchar>(15, 20), (black + white) / 2.0, 1.0);
  EXPECT_NEAR(img.at<uchar>(15, 15), black, 0.5);
  EXPECT_NEAR(img.at<uchar>(15, 9), white, 0.5);
  EXPECT_NEAR(img.at<uchar>(10, 15), (black + white) / 2.0, 1.0);
}

TEST(BoardRenderer, NoiseIsSeededAndBgrIsThreeChannels) {
  const auto board = testing::chessboard9x6();
  const auto pose = testing::poseLookingAt(board, truthCamera(), 320, 240, 250, 0, 0, 0);
  const cv::Mat a = truthRenderer().render(board, pose, testing::noisyOptions(7));
  const cv::Mat b = truthRenderer().render(board, pose, testing::noisyOptions(7));
  const cv::Mat c = truthRenderer().render(board, pose, testing::noisyOptions(8));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
  auto o = testing::noisyOptions(7);
  o.bgr = true;
  const cv::Mat bgr = truthRenderer().render(board, pose, o);
  EXPECT_EQ(bgr.type(), CV_8UC3);
}

TEST(BoardRenderer, RejectsCameraWithoutImageSize) {
  camera::CameraModel cam = truthCamera();
  cam.width = 0;
  EXPECT_FALSE(BoardRenderer::create(cam, 4).ok());
}

void expectCircle(const std::optional<camera::FovCircle>& got, const camera::FovCircle& truth,
                  const char* what) {
  ASSERT_TRUE(got.has_value()) << what;
  EXPECT_NEAR(got->cx, truth.cx, 1.0) << what;
  EXPECT_NEAR(got->cy, truth.cy, 1.0) << what;
  EXPECT_NEAR(got->radius, truth.radius, 1.0) << what;
  std::cout << what << ": centre error (" << got->cx - truth.cx << ", " << got->cy - truth.cy
            << ") px, radius error " << got->radius - truth.radius << " px\n";
}

TEST(FovCircle, FoundInsideTheImage) {
  const camera::FovCircle truth{318.4, 243.7, 205.3};
  BoardRenderOptions o = testing::noisyOptions(3);
  o.fov = truth;
  o.vignetting = 0.3;
  expectCircle(detectFovCircle(truthRenderer().renderWhite(o)), truth, "inside");
}

TEST(FovCircle, FoundWhenCutByTheTopAndBottomEdges) {
  const camera::FovCircle truth{322.3, 237.8, 290.6};
  BoardRenderOptions o = testing::noisyOptions(4);
  o.fov = truth;
  o.vignetting = 0.4;
  expectCircle(detectFovCircle(truthRenderer().renderWhite(o)), truth, "clipped");
}

TEST(FovCircle, FoundInTheMeanOfBoardViews) {
  const camera::FovCircle truth{325.1, 236.2, 260.4};
  const auto board = testing::dotGrid7x5();
  CalibrationViews views(board);
  int i = 0;
  for (const auto& pose : testing::coveragePoses(board, truthCamera(), 1.1)) {
    BoardRenderOptions o = testing::noisyOptions(static_cast<std::uint32_t>(20 + i++));
    o.fov = truth;
    o.vignetting = 0.3;
    ASSERT_TRUE(views.add("v" + std::to_string(i), truthRenderer().render(board, pose, o)).ok());
  }
  expectCircle(detectFovCircle(views.meanImage()), truth, "mean of views");
}

TEST(FovCircle, AbsentForARectangularCamera) {
  BoardRenderOptions o = testing::noisyOptions(5);
  o.vignetting = 0.5;  // dark corners are not a field-of-view border
  EXPECT_FALSE(detectFovCircle(truthRenderer().renderWhite(o)).has_value());
  const auto board = testing::chessboard9x6();
  const auto pose = testing::poseLookingAt(board, truthCamera(), 320, 240, 200, 10, 10, 0);
  EXPECT_FALSE(detectFovCircle(truthRenderer().render(board, pose, testing::noisyOptions(6))).has_value());
}

TEST(FovCircle, FitCircleIsExactOnExactPoints) {
  std::vector<cv::Point2d> pts;
  for (int k = 0; k < 40; ++k) {
    const double th = 0.1 + 0.05 * k;  // a 2-radian arc only
    pts.emplace_back(100.0 + 50.0 * std::cos(th), -20.0 + 50.0 * std::sin(th));
  }
  const auto c = fitCircle(pts);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->cx, 100.0, 1e-9);
  EXPECT_NEAR(c->cy, -20.0, 1e-9);
  EXPECT_NEAR(c->radius, 50.0, 1e-9);
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 1}}).has_value());
}

}  // namespace
}  // namespace ts::calib

namespace ts::calib {
namespace {

TEST(FovCircle, AbsentForARectangularDarkBorder) {
  // A letterboxed frame: bright rectangle inside a dark border is not a scope's disc.
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(8));
  img(cv::Rect(80, 60, 480, 360)).setTo(200);
  EXPECT_FALSE(detectFovCircle(img).has_value());
}

}  // namespace
}  // namespace ts::calib
