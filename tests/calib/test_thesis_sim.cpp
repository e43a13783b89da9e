// The thesis's calibration (§2.2) on images rendered by the engine simulator:
// the scope's bright disc on a white background for the image centre, and the
// thesis's dot grid (6x4, 5 mm, flat black discs on a white plate) held facing
// the scope at the depths of figure 2.12 (30..100 mm, tilted a few degrees as a
// hand-held grid is). Compared with the truth camera (k1 = -0.28) and with
// OpenCV's calibration of the same images; then `toolsight calibrate --method
// thesis` on the same images written as PNGs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "app/calib/thesis_calibration.hpp"
#include "cli_run.hpp"
#include "sim_boards.hpp"
#include "synthetic_views.hpp"
#include "vulkan_fixture.hpp"

namespace ts::calib {
namespace {

class SimThesisCalibration : public ts::testing::VulkanTest {};

BoardSpec thesisGrid() { return {PatternKind::Circles, 6, 4, 5.0, 0.3}; }

// What the thesis method yields on exact blob centres: the area centroid of each
// dot's image under the truth camera (a projected circle's centroid is not the
// projection of its centre under perspective and distortion; the blob detector
// finds the centroid), the same 4 adjacent pairs nearest `centre`, f = Δpx·Z/Δmm.
// Its gap to the truth is the method's own error (no distortion model, the tilt).
double methodFocal(const BoardSpec& grid, const BoardPose& pose, const camera::CameraModel& cam,
                   cv::Point2d centre, double z) {
  const auto object = testing::liftedBoardPoints(grid);
  const double r = grid.dotRadiusFraction * grid.squareMm;
  cv::Vec3d rvec;
  cv::Rodrigues(cv::Matx33d(pose.rotation), rvec);
  const cv::Matx33d k(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  std::vector<cv::Point2d> image;
  for (const auto& c : object) {
    std::vector<cv::Point3f> rim;
    for (int i = 0; i < 720; ++i) {
      const double a = 2 * CV_PI * i / 720;
      rim.emplace_back(static_cast<float>(c.x + r * std::cos(a)), static_cast<float>(c.y + r * std::sin(a)),
                       c.z);
    }
    std::vector<cv::Point2f> p;
    cv::projectPoints(rim, rvec, pose.translation, k, cam.distortion, p);
    double area = 0, cx = 0, cy = 0;  // the polygon's area centroid (shoelace)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const cv::Point2d a = p[i], b = p[(i + 1) % p.size()];
      const double w = a.x * b.y - b.x * a.y;
      area += w, cx += (a.x + b.x) * w, cy += (a.y + b.y) * w;
    }
    image.emplace_back(cx / (3 * area), cy / (3 * area));
  }
  struct Pair {
    double dist, px, mm;
  };
  std::vector<Pair> pairs;
  const auto add = [&](std::size_t a, std::size_t b) {
    const cv::Point2d mid = 0.5 * (image[a] + image[b]);
    pairs.push_back({cv::norm(mid - centre), cv::norm(image[a] - image[b]), cv::norm(object[a] - object[b])});
  };
  for (int i = 0; i < grid.rows; ++i) {
    for (int j = 0; j < grid.cols; ++j) {
      const auto a = static_cast<std::size_t>(i * grid.cols + j);
      if (j + 1 < grid.cols) add(a, a + 1);
      if (i + 1 < grid.rows) add(a, a + static_cast<std::size_t>(grid.cols));
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.dist < y.dist; });
  double px = 0, mm = 0;
  for (std::size_t k2 = 0; k2 < 4; ++k2) px += pairs[k2].px / 4, mm += pairs[k2].mm / 4;
  return px * z / mm;
}

TEST_F(SimThesisCalibration, ComparedWithTruthAndOpenCvAndTheCli) {
  const camera::CameraModel truth = testing::truthCamera();
  // The scope's disc centred on the principal point: the thesis's assumption.
  const camera::FovCircle disc{truth.cx, truth.cy, 280.0};
  const camera::CameraModel cam = testing::simCamera(truth, disc);
  const BoardSpec grid = thesisGrid();
  const auto dir = testing::scratchDir("sim_thesis");

  auto white = testing::renderProps(ctx(), cam, {testing::whiteBackground(60.0)}, 60.0, 7);
  ASSERT_TRUE(white.ok()) << white.message();
  cv::imwrite((dir / "white.png").string(), *white);

  CalibrationViews views(grid);
  std::vector<double> depths, predicted;
  std::string files;
  const double tilts[][2] = {{6, -4}, {-5, 5}, {4, 6}, {-6, -3}, {5, -5}, {-4, 4}, {6, 3}, {-5, -6}};
  for (int i = 0; i < 8; ++i) {
    const double z = 30.0 + 10.0 * i;
    const auto pose = testing::poseLookingAt(grid, truth, truth.cx, truth.cy, z, tilts[i][0], tilts[i][1], 0);
    auto image = testing::renderProps(ctx(), cam, testing::boardProps(grid, pose), z,
                                      40 + static_cast<std::uint32_t>(i));
    ASSERT_TRUE(image.ok()) << image.message();
    const std::string name = "z" + std::to_string(static_cast<int>(z)) + ".png";
    cv::imwrite((dir / name).string(), *image);
    files += " '" + (dir / name).string() + "'";
    ASSERT_TRUE(views.add(name, *image).ok());
    depths.push_back(z);
    predicted.push_back(methodFocal(grid, pose, truth, {truth.cx, truth.cy}, z));
  }
  ASSERT_EQ(views.views().size(), 8u) << "grid not found in " << views.skipped().size() << " views";

  auto thesis = calibrateThesis(views, depths, *white);
  ASSERT_TRUE(thesis.ok()) << thesis.message();
  auto opencv = calibrateOpenCv(views);
  ASSERT_TRUE(opencv.ok()) << opencv.message();
  const camera::CameraModel& m = thesis->model;

  std::printf(
      "depth_mm  spacing_px  mm_per_px  truth_mm_per_px  focal_px  method_exact_centres   error_%%\n");
  ASSERT_EQ(thesis->table.size(), 8u);
  double meanPredicted = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    const DepthScale& row = thesis->table[i];
    std::printf("%8.0f  %10.3f  %9.5f  %15.5f  %8.2f  %22.2f  %+7.3f\n", row.depthMm, row.spacingPx,
                row.mmPerPx, row.depthMm / truth.fx, row.focalPx, predicted[i],
                100 * (row.focalPx - predicted[i]) / predicted[i]);
    meanPredicted += predicted[i] / 8;
    // Detection: each dot centre to ~0.05 px here (noise 2, supersampled edges), so a
    // spacing to 0.1 px; that over the spacing is the bound on this depth's f.
    EXPECT_NEAR(row.focalPx, predicted[i], predicted[i] * 0.1 / row.spacingPx) << row.view;
  }
  std::printf("            fx        fy        cx        cy      k1      rms_px\n");
  std::printf("truth   %8.2f  %8.2f  %8.2f  %8.2f  %+.4f\n", truth.fx, truth.fy, truth.cx, truth.cy,
              truth.distortion[0]);
  std::printf("thesis  %8.2f  %8.2f  %8.2f  %8.2f  (none)  %.3f\n", m.fx, m.fy, m.cx, m.cy,
              m.rms.value_or(-1));
  std::printf("opencv  %8.2f  %8.2f  %8.2f  %8.2f  %+.4f  %.3f\n", opencv->fx, opencv->fy, opencv->cx,
              opencv->cy, opencv->distortion[0], opencv->rms.value_or(-1));
  std::printf("method on exact blob centres: f %.2f (%+.3f %% from the truth)\n", meanPredicted,
              100 * (meanPredicted - truth.fx) / truth.fx);

  // Centre: the white shot's disc, centred on the principal point; its detection
  // (an edge fit over ~1800 px of circle) is far better than the 1 px.
  EXPECT_TRUE(thesis->centreFromFov);
  EXPECT_NEAR(m.cx, truth.cx, 1.0);
  EXPECT_NEAR(m.cy, truth.cy, 1.0);
  // f: the method's own bias (barrel distortion shrinks the central spacings,
  // the tilt foreshortens them) plus the detection budget averaged over the depths.
  double budget = 0;
  for (const auto& row : thesis->table) budget += meanPredicted * 0.1 / row.spacingPx / 8;
  EXPECT_NEAR(m.fx, meanPredicted, budget);
  EXPECT_EQ(m.fx, m.fy);
  // Without a distortion model its reprojection error is above OpenCV's.
  EXPECT_LT(opencv->rms.value(), m.rms.value());

  // The CLI on the same images: the same thesis result.
  const auto out = dir / "thesis.yml";
  const CliRun r = runToolsight(dir,
                                "calibrate --pattern circles --board 6x4 --square 5 --method thesis "
                                "--depths 30,40,50,60,70,80,90,100 --white '" +
                                    (dir / "white.png").string() + "' --out '" + out.string() + "'" + files);
  ASSERT_EQ(r.status, 0) << r.err;
  std::printf("%s", r.out.c_str());
  auto written = camera::loadCameraModel(out);
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_NEAR(written->fx, m.fx, 1e-6 * m.fx);
  EXPECT_NEAR(written->cx, m.cx, 1e-6);
  EXPECT_NEAR(written->cy, m.cy, 1e-6);
}

}  // namespace
}  // namespace ts::calib
