// Calibration on chessboard images rendered by the engine simulator (issue 3 §1):
// the board built of boxes (a white plate, black squares) in the poses of
// tests/calib's coverage set, seen by the truth camera (fx = fy = 500,
// cx = 322.3, cy = 237.8, k1 = -0.28, k2 = 0.08) with noise, vignetting and
// inverse-square light; OpenCV's calibration must find fx, fy within 0.5 %,
// cx, cy within 1 px, with an RMS reprojection error below 0.3 px.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "app/calib/calibration.hpp"
#include "app/sim/simulator.hpp"
#include "synthetic_views.hpp"
#include "vulkan_fixture.hpp"

namespace ts::calib {
namespace {

class SimCalibration : public ts::testing::VulkanTest {};

Eigen::Vector3d toEigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

// The board of `spec` in `pose` as simulator props.
std::vector<sim::Prop> boardProps(const BoardSpec& spec, const BoardPose& pose) {
  const double s = spec.square_mm;
  const auto at = [&](double x, double y, double z) { return toEigen(pose.rotation * cv::Vec3d(x, y, z) + pose.translation); };
  const Eigen::Vector3d normal = toEigen(pose.rotation * cv::Vec3d(0, 0, 1));
  const Eigen::Vector3d xAxis = toEigen(pose.rotation * cv::Vec3d(1, 0, 0));
  std::vector<sim::Prop> props;
  sim::Prop plate;
  plate.shape = sim::Prop::Shape::Box;
  // Squares span (-s .. cols*s) x (-s .. rows*s); one square of white margin around them.
  plate.centre = at(0.5 * (spec.cols - 1) * s, 0.5 * (spec.rows - 1) * s, 1.0);
  plate.axis = normal;
  plate.xAxis = xAxis;
  plate.size = {(spec.cols + 3) * s, (spec.rows + 3) * s, 2.0};
  plate.rgb = {0.92, 0.92, 0.92};
  props.push_back(plate);
  for (int b = 0; b <= spec.rows; ++b) {
    for (int a = 0; a <= spec.cols; ++a) {
      if ((a + b) % 2 != 0) continue;
      sim::Prop sq;
      sq.shape = sim::Prop::Shape::Box;
      sq.centre = at((a - 0.5) * s, (b - 0.5) * s, -0.1);  // just in front of the plate's face at z = 0
      sq.axis = normal;
      sq.xAxis = xAxis;
      sq.size = {s, s, 0.2};
      sq.rgb = {0.05, 0.05, 0.05};
      props.push_back(sq);
    }
  }
  return props;
}

TEST_F(SimCalibration, ChessboardRenderedByTheSimulator) {
  const CameraModel truth = testing::truthCamera();
  const BoardSpec board = testing::chessboard9x6();
  vision::CameraIntrinsics cam;
  cam.width = truth.image_width;
  cam.height = truth.image_height;
  cam.fx = truth.fx;
  cam.fy = truth.fy;
  cam.cx = truth.cx;
  cam.cy = truth.cy;
  cam.distortion = truth.distortion;
  CalibrationViews views(board);
  // The coverage poses at 0.8 of their depth (170-240 mm): the board spans ~40 % of the
  // frame's width, as a calibration should. At 1.0 (~1/3 of the frame) cx came out 1.3 px
  // off (fx 0.17 %, rms 0.08 px): the principal point is less well conditioned there.
  const auto poses = testing::coveragePoses(board, truth, 0.8);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    sim::MotionScript s;
    s.source = "board";
    s.width = cam.width;
    s.height = cam.height;
    s.scene.tissue = false;
    s.scene.fovRadiusFrac = 2.0;  // a rectangular camera: the whole frame
    s.scene.autoExposure = false;
    s.scene.lightReferenceMm = poses[i].translation[2];
    s.scene.seed = 100 + static_cast<std::uint32_t>(i);
    s.props = boardProps(board, poses[i]);
    auto simulator = sim::Simulator::create(ctx(), s, {}, cam);
    ASSERT_TRUE(simulator.ok()) << simulator.message();
    auto frame = (*simulator)->frame(0);
    ASSERT_TRUE(frame.ok());
    if (std::getenv("TS_DUMP")) cv::imwrite("/tmp/simboard_" + std::to_string(i) + ".png", frame->image);
    ASSERT_TRUE(views.add("view" + std::to_string(i), frame->image).ok());
  }
  std::printf("board found in %zu of %zu simulated views\n", views.views().size(), poses.size());
  ASSERT_GE(views.views().size(), 8u);
  OpenCvCalibrationOptions o;
  o.detect_fov = false;
  auto model = calibrateOpenCv(views, o);
  ASSERT_TRUE(model.ok()) << model.message();
  std::printf("fx %.3f fy %.3f cx %.3f cy %.3f k1 %.4f k2 %.4f rms %.4f px\n", model->fx, model->fy, model->cx,
              model->cy, model->distortion.at(0), model->distortion.at(1), model->rms.value_or(-1));
  EXPECT_NEAR(model->fx, truth.fx, 0.005 * truth.fx);
  EXPECT_NEAR(model->fy, truth.fy, 0.005 * truth.fy);
  EXPECT_NEAR(model->cx, truth.cx, 1.0);
  EXPECT_NEAR(model->cy, truth.cy, 1.0);
  ASSERT_TRUE(model->rms.has_value());
  EXPECT_LT(*model->rms, 0.3);
}

}  // namespace
}  // namespace ts::calib
