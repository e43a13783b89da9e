#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "engine/camera.hpp"

namespace {

using ts::gfx::Intrinsics;

// Pixel from the engine's clip-space projection, through the Vulkan viewport
// transform (framebuffer coordinate = NDC mapped to [0, W], pixel centre at +0.5).
glm::dvec2 pixelThroughClip(const Intrinsics& k, const glm::dvec3& p) {
  const glm::dvec4 c = glm::dmat4(ts::gfx::projectionMatrix(k)) * glm::dvec4(p, 1.0);
  const double xn = c.x / c.w, yn = c.y / c.w;
  return {(xn + 1.0) * 0.5 * k.width - 0.5, (yn + 1.0) * 0.5 * k.height - 0.5};
}

TEST(Camera, ProjectionMatchesOpenCVProjectPoints) {
  Intrinsics k;
  k.fx = 512.3;
  k.fy = 498.7;
  k.cx = 321.4;
  k.cy = 236.9;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-60.0, 60.0), z(20.0, 400.0);
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 500; ++i) pts.emplace_back(xy(rng), xy(rng), z(rng));
  std::vector<cv::Point2d> cvPx;
  const cv::Matx33d cameraMatrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cameraMatrix, cv::noArray(), cvPx);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const glm::dvec3 p(pts[i].x, pts[i].y, pts[i].z);
    const glm::dvec2 a = pixelThroughClip(k, p);
    EXPECT_NEAR(a.x, cvPx[i].x, 0.01) << i;
    EXPECT_NEAR(a.y, cvPx[i].y, 0.01) << i;
    const glm::dvec2 b = ts::gfx::projectToPixel(k, p);
    EXPECT_NEAR(b.x, cvPx[i].x, 1e-9);
    EXPECT_NEAR(b.y, cvPx[i].y, 1e-9);
  }
}

TEST(Camera, DepthRangeIsNearToFar) {
  Intrinsics k;
  k.nearMm = 1.0;
  k.farMm = 2000.0;
  const glm::dmat4 proj(ts::gfx::projectionMatrix(k));
  auto depth = [&](double z) {
    const glm::dvec4 c = proj * glm::dvec4(0, 0, z, 1);
    return c.z / c.w;
  };
  EXPECT_NEAR(depth(1.0), 0.0, 1e-6);
  EXPECT_NEAR(depth(2000.0), 1.0, 1e-6);
  EXPECT_NEAR(depth(100.0), ts::gfx::ndcDepth(k, 100.0), 1e-6);
  EXPECT_LT(depth(50.0), depth(60.0));
}

TEST(Camera, PoseAppliesRxThenRyThenRz) {
  // Rx(90) takes +y to +z; then Ry(90) takes +z to +x.
  const glm::dmat4 m = ts::gfx::poseMatrix({1, 2, 3}, {90, 90, 0});
  const glm::dvec4 p = m * glm::dvec4(0, 1, 0, 1);
  EXPECT_NEAR(p.x, 1.0 + 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.z, 3.0, 1e-12);
  // Rz(90) alone takes +x to +y (y down: clockwise on screen).
  const glm::dvec4 q = ts::gfx::poseMatrix({0, 0, 0}, {0, 0, 90}) * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
}

}  // namespace
