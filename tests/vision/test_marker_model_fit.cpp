// fitMarkerModel (analysis by synthesis of one measurement) against blobs made
// by ray casting the strip band pixel by pixel: an independent rasterisation
// (no projection of rims, no convex hull).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "app/vision/marker_model_fit.hpp"

namespace ts::vision {
namespace {

// Pixels whose viewing ray first meets the cylinder (radius r about the axis
// through `centre`) within w/2 of `centre` along the axis; `keep` filters pixels.
template <class Keep>
Blob castStrip(const camera::CameraModel& cam, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
               const ToolSpec& spec, Keep keep) {
  const Eigen::Vector3d a = axis.normalized();
  const double r = 0.5 * spec.diameterMm, hw = 0.5 * spec.markerWidthMm;
  Blob blob;
  blob.tool = 0;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const Eigen::Vector3d d = cam.ray({x, y});
      // |(t d - c) x a|^2 = r^2, solved for the nearer t.
      const Eigen::Vector3d dp = d - d.dot(a) * a, cp = -centre + centre.dot(a) * a;
      const double qa = dp.squaredNorm(), qb = 2 * dp.dot(cp), qc = cp.squaredNorm() - r * r;
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0 || qa < 1e-12) continue;
      const double t = (-qb - std::sqrt(disc)) / (2 * qa);
      if (t <= 0 || std::abs((t * d - centre).dot(a)) > hw || !keep(x, y)) continue;
      blob.pixels.emplace_back(x, y);
    }
  }
  computeBlobFeatures(blob);
  return blob;
}

struct Fixture {
  camera::CameraModel cam;
  ToolSpec spec;
  Eigen::Vector3d centre{4, -3, 60}, axis = Eigen::Vector3d(-1, -0.6, -0.5).normalized();
};

TEST(MarkerModelFit, TruePoseExplainsTheWholeBlob) {
  const Fixture f;
  const Blob blob = castStrip(f.cam, f.centre, f.axis, f.spec, [](int, int) { return true; });
  ASSERT_GT(blob.area, 100);
  const MarkerModelFit fit = fitMarkerModel(blob, f.centre, f.axis, f.spec, f.cam);
  EXPECT_TRUE(fit.tipInBlob);
  EXPECT_GT(fit.coverage, 0.97);
  EXPECT_GT(fit.explained, 0.97);
}

TEST(MarkerModelFit, PoseAtTwiceTheDepthDoesNotExplainTheBlob) {
  const Fixture f;
  const Blob blob = castStrip(f.cam, f.centre, f.axis, f.spec, [](int, int) { return true; });
  // Same image position, twice as far: the model is half the blob's size.
  const MarkerModelFit fit = fitMarkerModel(blob, 2.0 * f.centre, f.axis, f.spec, f.cam);
  EXPECT_LT(fit.explained, 0.5);
}

TEST(MarkerModelFit, BlobCutInHalfAcrossTheShaftLeavesTheModelHalfCovered) {
  const Fixture f;
  const Eigen::Vector2d c = f.cam.project(f.centre);
  const Eigen::Vector2d along = (f.cam.project(f.centre + f.axis) - c).normalized();
  const Eigen::Vector2d across{-along.y(), along.x()};
  // An occluder covers one side of the shaft's image (everything beyond the axis line).
  const Blob blob = castStrip(f.cam, f.centre, f.axis, f.spec,
                              [&](int x, int y) { return (Eigen::Vector2d(x, y) - c).dot(across) < -1.0; });
  const MarkerModelFit fit = fitMarkerModel(blob, f.centre, f.axis, f.spec, f.cam);
  EXPECT_GT(fit.explained, 0.97);
  EXPECT_GT(fit.coverage, 0.3);
  EXPECT_LT(fit.coverage, 0.6);
}

TEST(MarkerModelFit, TipOutsideTheBlobScoresZero) {
  const Fixture f;
  const Blob blob = castStrip(f.cam, f.centre, f.axis, f.spec, [](int, int) { return true; });
  const MarkerModelFit fit = fitMarkerModel(blob, f.centre + Eigen::Vector3d(8, 0, 0), f.axis, f.spec, f.cam);
  EXPECT_FALSE(fit.tipInBlob);
  EXPECT_EQ(fit.score(), 0.0);
}

}  // namespace
}  // namespace ts::vision
