#include "app/interaction/contour_metrics.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace ts::interaction {

cv::Mat rasterizeContour(const Polyline2& contour, cv::Size size) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  const std::size_t n = contour.size();
  if (n < 3) return mask;
  std::vector<double> crossings;
  for (int y = 0; y < size.height; ++y) {
    crossings.clear();
    const double yc = y;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = contour[i];
      const Eigen::Vector2d& b = contour[(i + 1) % n];
      // Half-open in y, so a vertex on the scanline is counted once.
      if ((a.y() <= yc) == (b.y() <= yc)) continue;
      crossings.push_back(a.x() + (yc - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(crossings.begin(), crossings.end());
    auto* row = mask.ptr<std::uint8_t>(y);
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const int x0 = std::max(0, static_cast<int>(std::ceil(crossings[k])));
      const int x1 = std::min(size.width, static_cast<int>(std::ceil(crossings[k + 1])));
      for (int x = x0; x < x1; ++x) row[x] = 255;
    }
  }
  return mask;
}

double polygonArea(const Polyline2& contour) {
  double twice = 0;
  const std::size_t n = contour.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = contour[i];
    const Eigen::Vector2d& b = contour[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(twice) / 2.0;
}

double planarArea(const Polyline3& curve, const Polyline3& planePoints) {
  if (curve.size() < 3 || planePoints.size() < 3) return 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : planePoints) mean += p;
  mean /= static_cast<double>(planePoints.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : planePoints) scatter += (p - mean) * (p - mean).transpose();
  // Eigenvalues ascending: columns 1 and 2 span the plane.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(scatter);
  const Eigen::Vector3d e1 = pca.eigenvectors().col(2), e2 = pca.eigenvectors().col(1);
  Polyline2 inPlane;
  inPlane.reserve(curve.size());
  for (const Eigen::Vector3d& p : curve) inPlane.emplace_back((p - mean).dot(e1), (p - mean).dot(e2));
  return polygonArea(inPlane);
}

Eigen::Vector2d centroid(const Polyline2& contour) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : contour) sum += p;
  return contour.empty() ? sum : Eigen::Vector2d(sum / static_cast<double>(contour.size()));
}

namespace {

cv::Mat boundaryOf(const cv::Mat& inside) {
  cv::Mat eroded;
  const cv::Mat cross = cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3));
  cv::erode(inside, eroded, cross, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return inside & ~eroded;
}

// Distances from each pixel of `from` to the nearest pixel of `to`.
void directedDistances(const cv::Mat& from, const cv::Mat& to, double& sum, double& count, double& maxDist) {
  if (cv::countNonZero(to) == 0) {
    if (cv::countNonZero(from) > 0) maxDist = std::numeric_limits<double>::infinity();
    return;
  }
  cv::Mat dist;
  cv::distanceTransform(~to, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  for (int y = 0; y < from.rows; ++y) {
    const auto* f = from.ptr<std::uint8_t>(y);
    const auto* d = dist.ptr<float>(y);
    for (int x = 0; x < from.cols; ++x) {
      if (f[x] == 0) continue;
      sum += d[x];
      count += 1;
      maxDist = std::max(maxDist, static_cast<double>(d[x]));
    }
  }
}

}  // namespace

RegionComparison compareRegions(const cv::Mat& mask, const cv::Mat& truth) {
  const cv::Mat a = mask != 0, b = truth != 0;
  RegionComparison c;
  c.areaPx = cv::countNonZero(a);
  c.truthAreaPx = cv::countNonZero(b);
  const double both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
  c.areaErrorPct = c.truthAreaPx > 0 ? 100.0 * std::abs(c.areaPx - c.truthAreaPx) / c.truthAreaPx : 0;
  c.iou = either > 0 ? both / either : 1.0;
  c.dice = (c.areaPx + c.truthAreaPx) > 0 ? 2.0 * both / (c.areaPx + c.truthAreaPx) : 1.0;
  const cv::Mat ea = boundaryOf(a), eb = boundaryOf(b);
  double sum = 0, count = 0, maxDist = 0;
  directedDistances(ea, eb, sum, count, maxDist);
  directedDistances(eb, ea, sum, count, maxDist);
  c.meanDistancePx = count > 0 ? sum / count : 0;
  c.hausdorffPx = maxDist;
  return c;
}

}  // namespace ts::interaction
