#include "app/interaction/snake_refinement.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <opencv2/imgproc.hpp>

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
                                          double spacingPx, const cv::Mat& blind) {
  auto refined = refineContour(image, contour, seeds, snake, blind);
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

cv::Mat instrumentMask(const FrameInput& frame, cv::Size size, const PinholeProjection& projection,
                       double diameterMm) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  if (diameterMm <= 0 || projection.fx == 0) return mask;
  const double reach = std::hypot(size.width, size.height);  // from any tip past the image's edge
  for (const ToolSample& t : frame.tools) {
    if (!t.trusted || !(t.tipMm.z() > kMinDepthMm)) continue;
    const int width = std::max(1, static_cast<int>(std::lround(diameterMm * projection.fx / t.tipMm.z())));
    const Eigen::Vector2d end =
        t.tipPx + reach * t.shaftDirPx;  // the tip itself when the direction is unknown
    cv::line(
        mask,
        cv::Point(static_cast<int>(std::lround(t.tipPx.x())), static_cast<int>(std::lround(t.tipPx.y()))),
        cv::Point(static_cast<int>(std::lround(end.x())), static_cast<int>(std::lround(end.y()))),
        cv::Scalar(255), width);  // round caps: the tip's end is covered too
  }
  return mask;
}

}  // namespace ts::interaction
