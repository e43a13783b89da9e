// Table 2.1 protocol on the analytic renderer (issue 3 §4): marker at 9 grid
// points per depth 30..100 mm, 640x480, fx = fy = 500, noise on.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "analytic_endoscope.hpp"
#include "app/vision/blob_detector.hpp"
#include "app/vision/marker_measurement.hpp"
#include "position_errors.hpp"
#include "test_camera.hpp"

namespace tv = ts::vision;

namespace {

ts::camera::CameraModel camera640() { return ts::testing::scopeCamera(); }

tv::ToolSpec blueTool() {
  tv::ToolSpec s;
  s.name = "grasper";
  s.hueLoDeg = 200;
  s.hueHiDeg = 250;
  s.minSaturation = 0.5;
  s.minValue = 0.12;
  return s;
}

struct DepthRow {
  int depth = 0;
  double meanZ = 0, rmsX = 0, rmsY = 0, rmsZ = 0;
  int n = 0, failed = 0;
};

// 9 grid points per depth (spacing min(10 mm, 0.2·Z) so the corners stay in
// the FOV), the shaft 67 deg from the view ray, noise sigma 2 levels.
std::vector<DepthRow> runTable(const ts::camera::CameraModel& cam, const std::vector<int>& depths) {
  const tv::ToolSpec spec = blueTool();
  tv::ColourClassifier cls({spec});
  tv::BlobDetector det(cls, *cam.fov);
  std::vector<DepthRow> rows;
  std::printf("depth  n  mean_z   rms_x  rms_y  rms_z  (mm)   thesis: z 2-3, x/y 1-1.5\n");
  for (int depth : depths) {
    ts::testing::PositionErrors e;
    int failed = 0;
    const double step = std::min(10.0, 0.2 * depth);
    for (int gy = -1; gy <= 1; ++gy) {
      for (int gx = -1; gx <= 1; ++gx) {
        tv::testing::AnalyticScene sc;
        sc.camera = cam;
        sc.seed = static_cast<std::uint32_t>(depth * 10 + (gy + 1) * 3 + gx + 1);
        tv::testing::AnalyticTool t;
        t.tip = {gx * step, gy * step, double(depth)};
        t.towardsEntry = {-1.0, -0.6, -0.5};
        sc.tools.push_back(t);
        const cv::Mat img = tv::testing::renderAnalytic(sc);
        std::vector<tv::Blob> blobs;
        det.detect(img, cv::Rect(0, 0, img.cols, img.rows), 1, blobs);
        if (blobs.empty()) {
          ++failed;
          continue;
        }
        const tv::Blob* best = &blobs[0];
        for (const auto& b : blobs)
          if (b.area > best->area) best = &b;
        const tv::MarkerMeasurement m = tv::measureMarker(img, *best, spec, cam);
        if (!m.ok) {
          ++failed;
          continue;
        }
        const Eigen::Vector3d d = m.positionMm - t.tip;
        e.add(d);
      }
    }
    DepthRow r;
    r.depth = depth;
    r.n = e.count();
    r.failed = failed;
    r.meanZ = e.mean().z();
    r.rmsX = e.rms().x();
    r.rmsY = e.rms().y();
    r.rmsZ = e.rms().z();
    std::printf("%5d %2d %7.3f %6.3f %6.3f %6.3f\n", depth, r.n, r.meanZ, r.rmsX, r.rmsY, r.rmsZ);
    rows.push_back(r);
  }
  return rows;
}

const std::vector<int> kDepths{30, 40, 50, 60, 70, 80, 90, 100};

}  // namespace

// The targets: RMS z <= 0.5 mm, RMS x, y <= 0.25 mm at every depth
// (reached: z <= 0.32 mm, x, y <= 0.09 mm; docs/TRACKING.md).
TEST(Accuracy, Table21IssueTargets) {
  for (const DepthRow& r : runTable(camera640(), kDepths)) {
    EXPECT_EQ(r.n, 9) << r.depth;
    EXPECT_LE(r.rmsZ, 0.5) << "depth " << r.depth;
    EXPECT_LE(r.rmsX, 0.25) << "depth " << r.depth;
    EXPECT_LE(r.rmsY, 0.25) << "depth " << r.depth;
  }
}

// Wide-scope distortion k1 = -0.28: rendered distorted, measured with the
// model (edge points undistorted). Printed; see the report for figures.
TEST(Accuracy, DistortedScopeK1) {
  ts::camera::CameraModel cam = camera640();
  cam.distortion = {-0.28, 0.0, 0.0, 0.0, 0.0};
  const auto rows = runTable(cam, {50, 100});
  // The targets (reached: RMS z 0.43 / 0.36 mm at 50 / 100 mm, x, y <= 0.19 mm).
  for (const DepthRow& r : rows) {
    EXPECT_EQ(r.n, 9) << r.depth;
    EXPECT_LE(r.rmsZ, 0.5) << "depth " << r.depth;
    EXPECT_LE(r.rmsX, 0.25) << "depth " << r.depth;
    EXPECT_LE(r.rmsY, 0.25) << "depth " << r.depth;
  }
}

// Issue 3 §4: random positions over 80 % of the FOV (the tip's image within
// 0.8 of the FOV radius from its centre), depth 30-100 mm, the shaft 50-90 deg
// from the view ray (towards the entry it comes nearer the camera), random
// azimuth about the ray; seeded. Pinhole and k1 = -0.28.
namespace {

struct RandomResult {
  double rmsX = 0, rmsY = 0, rmsZ = 0, rmsZNear = 0, rmsZFar = 0;
  int n = 0, failed = 0;
};

RandomResult runRandom(const ts::camera::CameraModel& cam, int count, std::uint32_t seed) {
  const tv::ToolSpec spec = blueTool();
  tv::ColourClassifier cls({spec});
  tv::BlobDetector det(cls, *cam.fov);
  cv::RNG rng(seed);
  RandomResult out;
  ts::testing::PositionErrors all, near, far;  // near: 30-65 mm, far: 65-100 mm
  for (int i = 0; i < count; ++i) {
    const double depth = rng.uniform(30.0, 100.0);
    const double rad = 0.8 * cam.fov->radius * std::sqrt(rng.uniform(0.0, 1.0));
    const double phi = rng.uniform(0.0, 2 * CV_PI);
    const Eigen::Vector2d px{cam.fov->cx + rad * std::cos(phi), cam.fov->cy + rad * std::sin(phi)};
    const Eigen::Vector3d ray = cam.ray(px);
    tv::testing::AnalyticTool t;
    t.tip = ray * (depth / ray.z());
    const double theta = rng.uniform(50.0, 90.0) * CV_PI / 180.0, az = rng.uniform(0.0, 2 * CV_PI);
    const Eigen::Vector3d e1 = ray.cross(Eigen::Vector3d(0, 1, 0)).normalized(),
                          e2 = ray.cross(e1).normalized();
    t.towardsEntry = -std::cos(theta) * ray + std::sin(theta) * (std::cos(az) * e1 + std::sin(az) * e2);
    tv::testing::AnalyticScene sc;
    sc.camera = cam;
    sc.seed = seed + static_cast<std::uint32_t>(i);
    sc.tools.push_back(t);
    const cv::Mat img = tv::testing::renderAnalytic(sc);
    std::vector<tv::Blob> blobs;
    det.detect(img, cv::Rect(0, 0, img.cols, img.rows), 1, blobs);
    const tv::Blob* best = nullptr;
    for (const auto& b : blobs) {
      if (!b.touchesFovEdge && (!best || b.area > best->area)) best = &b;
    }
    const tv::MarkerMeasurement m = best ? tv::measureMarker(img, *best, spec, cam) : tv::MarkerMeasurement{};
    if (!m.ok) {
      ++out.failed;
      continue;
    }
    const Eigen::Vector3d d = m.positionMm - t.tip;
    all.add(d);
    (depth < 65 ? near : far).add(d);
  }
  out.n = all.count();
  out.rmsX = all.rms().x();
  out.rmsY = all.rms().y();
  out.rmsZ = all.rms().z();
  out.rmsZNear = near.rms().z();
  out.rmsZFar = far.rms().z();
  std::printf("random poses: n %d failed %d  RMS x %.3f y %.3f z %.3f (z 30-65 mm %.3f, 65-100 mm %.3f)\n",
              out.n, out.failed, out.rmsX, out.rmsY, out.rmsZ, out.rmsZNear, out.rmsZFar);
  return out;
}

}  // namespace

// The targets over all poses (reached: RMS x 0.07, y 0.10, z 0.42 mm;
// z 0.16 mm at 30-65 mm, 0.53 mm at 65-100 mm).
TEST(Accuracy, RandomPosesOverFov) {
  const RandomResult r = runRandom(camera640(), 32, 2026);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LE(r.rmsX, 0.25);
  EXPECT_LE(r.rmsY, 0.25);
  EXPECT_LE(r.rmsZ, 0.5);
}

// Reached (2026-12-16): every pose measured (one near the FOV edge failed until
// failed, weakly supported measurements were re-measured from other start
// directions); RMS x 0.10, y 0.07, z 0.44 mm (0.16 mm at 30-65 mm, 0.56 mm at
// 65-100 mm).
TEST(Accuracy, RandomPosesOverFovDistorted) {
  ts::camera::CameraModel cam = camera640();
  cam.distortion = {-0.28, 0.0, 0.0, 0.0, 0.0};
  const RandomResult r = runRandom(cam, 32, 2027);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LE(r.rmsX, 0.25);
  EXPECT_LE(r.rmsY, 0.25);
  EXPECT_LE(r.rmsZ, 0.5);
}
