// Table 2.1 protocol on the analytic renderer (issue 3 §4): marker at 9 grid
// points per depth 30..100 mm, 640x480, fx = fy = 500, noise on.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "app/vision/blob_detector.hpp"
#include "app/vision/marker_measurement.hpp"
#include "app/vision/testing/analytic_endoscope.hpp"

namespace tv = ts::vision;

namespace {

tv::CameraIntrinsics camera640() {
  tv::CameraIntrinsics c;
  c.fx = c.fy = 500;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  c.fov = tv::FovCircle{319.5, 239.5, 236};
  return c;
}

tv::ToolSpec blueTool() {
  tv::ToolSpec s;
  s.name = "grasper";
  s.hueLoDeg = 200;
  s.hueHiDeg = 250;
  s.minSaturation = 0.5;
  s.minValue = 0.12;
  return s;
}

struct Errors {
  double sx = 0, sy = 0, sz = 0, mz = 0;
  int n = 0, failed = 0;
};

}  // namespace

TEST(Accuracy, Table21DepthsOnAxisGrid) {
  const tv::CameraIntrinsics cam = camera640();
  const tv::ToolSpec spec = blueTool();
  tv::ColourClassifier cls({spec});
  tv::BlobDetector det(cls, *cam.fov);
  std::printf("depth  n  mean_z   rms_x  rms_y  rms_z  (mm)\n");
  for (int depth = 30; depth <= 100; depth += 10) {
    Errors e;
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
        if (std::getenv("TS_DUMP")) cv::imwrite("/tmp/acc_" + std::to_string(depth) + "_" + std::to_string(gx) + std::to_string(gy) + ".png", img);
        std::vector<tv::Blob> blobs;
        det.detect(img, cv::Rect(0, 0, img.cols, img.rows), 1, blobs);
        ASSERT_FALSE(blobs.empty()) << depth << " " << gx << " " << gy;
        const tv::Blob* best = &blobs[0];
        for (const auto& b : blobs) if (b.area > best->area) best = &b;
        const tv::MarkerMeasurement m = tv::measureMarker(img, *best, spec, cam);
        if (!m.ok) {
          ++e.failed;
          std::printf("fail %s\n", m.failure.c_str());
          continue;
        }
        const Eigen::Vector3d d = m.positionMm - t.tip;
        if (std::getenv("TS_DEBUG")) std::fprintf(stderr, "R %d %d %d err %.3f %.3f %.3f w=%.3f conf=%.2f\n", depth, gx, gy, d.x(), d.y(), d.z(), m.stripWidthMm, m.confidence);
        e.sx += d.x() * d.x();
        e.sy += d.y() * d.y();
        e.sz += d.z() * d.z();
        e.mz += d.z();
        ++e.n;
      }
    }
    std::printf("%5d %2d %7.3f %6.3f %6.3f %6.3f\n", depth, e.n, e.mz / e.n, std::sqrt(e.sx / e.n),
                std::sqrt(e.sy / e.n), std::sqrt(e.sz / e.n));
  }
}
