#include "app/interaction/snake_refinement.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "app/interaction/closed_spline.hpp"

namespace ts::interaction {

namespace {

constexpr int kMinPlanePoints = 3;
// A ray within this cosine of parallel to the plane does not meet it usefully.
constexpr double kMinRayPlaneCos = 1e-6;
constexpr double kMinDepthMm = 1e-3;  // as PinholeProjection: a point must lie in front of the camera

}  // namespace

Result<SnakeRefinement> refineSeedContour(const cv::Mat& image, const Polyline2& contour,
                                          const Polyline2& seeds, const ActiveContourParams& snake,
                                          double spacingPx) {
  auto refined = refineContour(image, contour, seeds, snake);
  if (!refined) return refined.error();
  SnakeRefinement r;
  r.iterations = refined->iterations;
  // The snake's points are spacingPx apart (3 px): a spline through them gives the dense, smooth curve.
  const auto smooth = ClosedSpline2::fit(refined->contour);
  r.contour = smooth ? smooth->sampleBySpacing(spacingPx) : refined->contour;
  return r;
}

std::optional<Polyline3> liftToPlane(const Polyline2& contourPx, const Polyline3& planePoints,
                                     const PinholeProjection& projection) {
  if (projection.fx == 0 || projection.fy == 0 || static_cast<int>(planePoints.size()) < kMinPlanePoints)
    return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : planePoints) mean += p;
  mean /= static_cast<double>(planePoints.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : planePoints) scatter += (p - mean) * (p - mean).transpose();
  // Eigenvalues ascending: the smallest principal axis is the plane's normal (as planarArea).
  const Eigen::Vector3d normal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  Polyline3 out;
  out.reserve(contourPx.size());
  for (const Eigen::Vector2d& px : contourPx) {
    // The ray through the camera centre and the pixel: d = ((u − cx)/fx, (v − cy)/fy, 1).
    const Eigen::Vector3d d((px.x() - projection.cx) / projection.fx,
                            (px.y() - projection.cy) / projection.fy, 1.0);
    const double cosine = normal.dot(d);
    if (std::abs(cosine) < kMinRayPlaneCos * d.norm()) return std::nullopt;
    const double depth = normal.dot(mean) / cosine;  // the ray's z where it meets the plane
    if (!(depth > kMinDepthMm)) return std::nullopt;
    out.push_back(depth * d);
  }
  return out;
}

}  // namespace ts::interaction
