#include "app/vision/marker_model_fit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ts::vision {

MarkerModelFit fitMarkerModel(const Blob& blob, const Eigen::Vector3d& positionMm,
                              const Eigen::Vector3d& axis, const ToolSpec& spec,
                              const camera::CameraModel& camera, const MarkerModelFitParams& params) {
  MarkerModelFit fit;
  if (blob.pixels.empty() || !(positionMm.z() > 0) || axis.squaredNorm() < 0.5) return fit;
  const Eigen::Vector3d a = axis.normalized(), e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  const double r = 0.5 * spec.diameterMm, hw = 0.5 * spec.markerWidthMm;
  // The band's camera-facing surface as quads of a (phi, s) grid; the image of a convex
  // solid's front surface is not self-occluded.
  const int ns = params.bandSteps;
  std::vector<std::vector<cv::Point2f>> quads;
  std::vector<cv::Point2f> all;
  auto point = [&](int k, int j) {
    const double phi = 2.0 * CV_PI * k / params.rimPoints, sv = -hw + 2.0 * hw * j / ns;
    const Eigen::Vector3d normal = std::cos(phi) * e1 + std::sin(phi) * e2;
    return std::make_pair(Eigen::Vector3d(positionMm + sv * a + r * normal), normal);
  };
  for (int k = 0; k < params.rimPoints; ++k) {
    for (int j = 0; j < ns; ++j) {
      std::vector<cv::Point2f> quad;
      bool facing = false;
      for (const auto& [dk, dj] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}}) {
        const auto [p, normal] = point(k + dk, j + dj);
        if (!(p.z() > 0)) return fit;
        facing = facing || normal.dot(p) < 0;
        const Eigen::Vector2d q = camera.project(p);
        if (!std::isfinite(q.x()) || !std::isfinite(q.y())) return fit;
        quad.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
      }
      if (!facing) continue;
      all.insert(all.end(), quad.begin(), quad.end());
      quads.push_back(std::move(quad));
    }
  }
  if (quads.empty()) return fit;
  // The comparison window: the blob's box and the model's, with the tolerance around; a model far
  // larger than the blob is clipped to a bounded window (it cannot be explained anyway).
  const cv::Rect modelBox = cv::boundingRect(all);
  const int pad = static_cast<int>(std::ceil(params.tolerancePx)) + 2;
  cv::Rect box = (blob.bbox | modelBox);
  box = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad);
  const int maxSide = 4 * std::max(blob.bbox.width, blob.bbox.height) + 4 * pad;
  box &= cv::Rect(blob.bbox.x - maxSide, blob.bbox.y - maxSide, blob.bbox.width + 2 * maxSide,
                  blob.bbox.height + 2 * maxSide);
  if (box.width <= 0 || box.height <= 0) return fit;

  // The model mask at 4x resolution (sub-pixel quads), then the distance to its outline.
  constexpr int kScale = 4;
  cv::Mat fine = cv::Mat::zeros(box.height * kScale, box.width * kScale, CV_8U);
  for (const auto& quad : quads) {
    std::vector<cv::Point> q;
    for (const cv::Point2f& p : quad) {
      q.emplace_back(static_cast<int>(std::lround((p.x - static_cast<float>(box.x) + 0.5f) * kScale - 0.5f)),
                     static_cast<int>(std::lround((p.y - static_cast<float>(box.y) + 0.5f) * kScale - 0.5f)));
    }
    cv::fillConvexPoly(fine, q, 255);
  }
  cv::Mat model;
  cv::resize(fine, model, box.size(), 0, 0, cv::INTER_AREA);
  cv::threshold(model, model, 127, 255, cv::THRESH_BINARY);
  cv::Mat inside, outside;
  cv::distanceTransform(model, inside, cv::DIST_L2, 3);
  cv::Mat inverted = 255 - model;
  cv::distanceTransform(inverted, outside, cv::DIST_L2, 3);
  cv::Mat blobMask = cv::Mat::zeros(box.size(), CV_8U);
  for (const cv::Point& p : blob.pixels) {
    if (box.contains(p)) blobMask.at<std::uint8_t>(p.y - box.y, p.x - box.x) = 1;
  }
  int modelCore = 0, modelCoreInBlob = 0, blobInModel = 0;
  for (int y = 0; y < box.height; ++y) {
    for (int x = 0; x < box.width; ++x) {
      const bool inBlob = blobMask.at<std::uint8_t>(y, x) != 0;
      if (inside.at<float>(y, x) > params.tolerancePx) {
        ++modelCore;
        modelCoreInBlob += inBlob ? 1 : 0;
      }
      if (inBlob && outside.at<float>(y, x) <= params.tolerancePx) ++blobInModel;
    }
  }
  fit.coverage = modelCore > 0 ? static_cast<double>(modelCoreInBlob) / modelCore : 0.0;
  fit.explained = static_cast<double>(blobInModel) / static_cast<double>(blob.pixels.size());
  // The strip centre is on the axis, up to r behind the band's front surface: its image lies
  // within the shaft's image radius of the blob.
  const Eigen::Vector2d tip = camera.project(positionMm);
  const double reach = camera.fx * r / positionMm.z() + params.tolerancePx;
  for (const cv::Point& p : blob.pixels) {
    if (std::hypot(p.x - tip.x(), p.y - tip.y()) <= reach) {
      fit.tipInBlob = true;
      break;
    }
  }
  return fit;
}

}  // namespace ts::vision
