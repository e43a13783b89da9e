// Calibration on board images rendered by the engine simulator (issue 3 §1):
// a chessboard (black boxes on a white plate), a symmetric and an asymmetric dot
// grid (flat black discs on the plate) in the poses of tests/calib's coverage set,
// seen by the truth camera (fx = fy = 500, cx = 322.3, cy = 237.8, k1 = -0.28,
// k2 = 0.08) with noise, vignetting and inverse-square light; OpenCV's
// calibration must find fx, fy within 0.5 %, cx, cy within 1 px, with an RMS
// reprojection error below 0.3 px.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "app/calib/calibration.hpp"
#include "sim_boards.hpp"
#include "synthetic_views.hpp"
#include "vulkan_fixture.hpp"

namespace ts::calib {
namespace {

class SimCalibration : public ts::testing::VulkanTest {
 protected:
  // OpenCV's calibration of `board` in the coverage poses at `depthScale` of their depth.
  void calibrateBoard(const BoardSpec& board, double depthScale, const char* name) {
    const camera::CameraModel truth = testing::truthCamera();
    const camera::CameraModel cam = testing::simCamera(truth);
    CalibrationViews views(board);
    const auto poses = testing::coveragePoses(board, truth, depthScale);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      auto image = testing::renderProps(ctx(), cam, testing::boardProps(board, poses[i]),
                                        poses[i].translation[2], 100 + static_cast<std::uint32_t>(i));
      ASSERT_TRUE(image.ok()) << image.message();
      ASSERT_TRUE(views.add("view" + std::to_string(i), *image).ok());
    }
    std::printf("%s: board found in %zu of %zu simulated views\n", name, views.views().size(), poses.size());
    ASSERT_GE(views.views().size(), 8u);
    // The simulator's image geometry, independent of the calibration's conditioning:
    // the detected points against the truth camera's projection of the board.
    double su = 0, sv = 0, ss = 0;
    std::size_t n = 0;
    std::vector<std::vector<cv::Point3f>> obj;
    std::vector<std::vector<cv::Point2f>> img;
    for (const auto& v : views.views()) {
      const BoardPose& pose = poses[static_cast<std::size_t>(v.frameIndex)];
      std::vector<cv::Point2f> expected;
      cv::Vec3d rvec;
      cv::Rodrigues(cv::Matx33d(pose.rotation), rvec);
      cv::projectPoints(testing::liftedBoardPoints(board), rvec, pose.translation,
                        cv::Matx33d(truth.fx, 0, truth.cx, 0, truth.fy, truth.cy, 0, 0, 1), truth.distortion,
                        expected);
      for (std::size_t k = 0; k < expected.size(); ++k) {
        const double du = v.imagePoints[k].x - expected[k].x, dv = v.imagePoints[k].y - expected[k].y;
        su += du, sv += dv, ss += du * du + dv * dv, ++n;
      }
      obj.push_back(boardPoints(board));
      img.push_back(v.imagePoints);
    }
    std::printf("%s: detected - truth projection: mean (%+.4f, %+.4f) px, rms %.4f px over %zu points\n",
                name, su / n, sv / n, std::sqrt(ss / n), n);
    // No half-pixel (or any) shift: a convention error would move every point alike.
    // Bound: the mean of >= 400 points with ~0.1 px error each, plus the detectors'
    // own sub-pixel biases (~0.03 px, docs/CALIBRATION.md), well below 0.5 px.
    EXPECT_LT(std::abs(su / n), 0.05);
    EXPECT_LT(std::abs(sv / n), 0.05);
    {
      // How well these views pin the intrinsics down: OpenCV's standard deviations
      // (from the residuals), printed to tell conditioning from bias.
      cv::Mat k, d, sigma, unused;
      std::vector<cv::Mat> r, t;
      cv::calibrateCamera(obj, img, cv::Size(cam.width, cam.height), k, d, r, t, sigma, unused, unused);
      std::printf("%s: OpenCV's sigma: fx %.3f fy %.3f cx %.3f cy %.3f px\n", name, sigma.at<double>(0),
                  sigma.at<double>(1), sigma.at<double>(2), sigma.at<double>(3));
    }
    OpenCvCalibrationOptions o;
    o.detectFov = false;
    auto model = calibrateOpenCv(views, o);
    ASSERT_TRUE(model.ok()) << model.message();
    std::printf(
        "%s: fx %.3f (%+.3f %%) fy %.3f (%+.3f %%) cx %.3f (%+.3f) cy %.3f (%+.3f) k1 %.4f k2 %.4f rms %.4f "
        "px\n",
        name, model->fx, 100 * (model->fx - truth.fx) / truth.fx, model->fy,
        100 * (model->fy - truth.fy) / truth.fy, model->cx, model->cx - truth.cx, model->cy,
        model->cy - truth.cy, model->distortion.at(0), model->distortion.at(1), model->rms.value_or(-1));
    EXPECT_NEAR(model->fx, truth.fx, 0.005 * truth.fx);
    EXPECT_NEAR(model->fy, truth.fy, 0.005 * truth.fy);
    EXPECT_NEAR(model->cx, truth.cx, 1.0);
    EXPECT_NEAR(model->cy, truth.cy, 1.0);
    ASSERT_TRUE(model->rms.has_value());
    EXPECT_LT(*model->rms, 0.3);
  }
};

TEST_F(SimCalibration, ChessboardRenderedByTheSimulator) {
  // The coverage poses at 0.8 of their depth (170-240 mm): the board spans ~40 % of the
  // frame's width, as a calibration should. At 1.0 (~1/3 of the frame) the principal
  // point is less well conditioned: OpenCV's own sigma of cx is 1.17 px there (0.80 px
  // at 0.8) with these corners' 0.08 px error (plain 3x3 supersampling quantises
  // edges), and cx came out +0.56 px (1.3 px with the earlier 0.2 mm thick squares)
  // while the corners themselves sit within 0.002 px on average of the truth.
  calibrateBoard(testing::chessboard9x6(), 0.8, "chessboard");
}

TEST_F(SimCalibration, DotGridRenderedByTheSimulator) {
  calibrateBoard(testing::dotGrid7x5(), 0.8, "circles");
}

TEST_F(SimCalibration, AsymmetricDotGridRenderedByTheSimulator) {
  calibrateBoard(testing::asymmetricGrid4x11(), 0.8, "asymmetric");
}

}  // namespace
}  // namespace ts::calib
