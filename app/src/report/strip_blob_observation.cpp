#include "app/report/strip_blob_observation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "app/vision/colour_classifier.hpp"

namespace ts::report {

namespace {

constexpr double kStepPx = 0.5;  // sampling step along a line

using V2 = Eigen::Vector2d;

bool inFov(const camera::FovCircle& fov, const V2& p) {
  return std::hypot(p.x() - fov.cx, p.y() - fov.cy) < fov.radius;
}

// Steel (or out of the FOV) samples from near to far px along `dir` from `from`.
int shaftEvidence(const cv::Mat& bgr, const camera::FovCircle& fov, const V2& from, const V2& dir,
                  double near, double far, const vision::JawSpreadParams& jaw) {
  int n = 0;
  for (double s = near; s <= far; s += kStepPx) {
    const V2 p = from + s * dir;
    n += !inFov(fov, p) || vision::steelAt(bgr, p, jaw);
  }
  return n;
}

// Last steel sample from `centre` along `dir` before a gap longer than maxGapPx; -1 when none.
double steelReach(const cv::Mat& bgr, const V2& centre, const V2& dir, double maxPx, double maxGapPx,
                  const vision::JawSpreadParams& jaw) {
  double last = -1, gap = 0;
  for (double s = 0; s <= maxPx; s += kStepPx) {
    if (vision::steelAt(bgr, centre + s * dir, jaw)) {
      last = s;
      gap = 0;
    } else if ((gap += kStepPx) > maxGapPx) {
      break;
    }
  }
  return last;
}

}  // namespace

std::optional<interaction::ToolObservation> observeStripBlob(const cv::Mat& bgr, const vision::ToolSpec& spec,
                                                             const camera::CameraModel& camera,
                                                             const vision::JawSpreadParams& jaw,
                                                             const StripBlobParams& params) {
  const camera::FovCircle fov = camera.fovOrFrame();
  const vision::ColourClassifier classifier({spec});
  vision::BlobDetector detector(classifier, fov, vision::BlobDetectorOptions{params.minArea, true});
  std::vector<vision::Blob> blobs;
  detector.detect(bgr, cv::Rect(0, 0, bgr.cols, bgr.rows), 1u, blobs);
  const vision::Blob* best = nullptr;
  for (const vision::Blob& b : blobs)
    if (!b.touchesFovEdge && b.area >= params.minArea && (!best || b.area > best->area)) best = &b;
  if (!best || best->length <= 0) return std::nullopt;
  const V2 tip(best->centroid.x, best->centroid.y);
  const double len = best->length;  // the strip spans the shaft: its long side is the shaft's breadth
  // The strip's long side lies across the shaft; of the two ways along the shaft, the entry's.
  V2 dir(-best->principalAxis.y, best->principalAxis.x);
  if (shaftEvidence(bgr, fov, tip, -dir, params.sideNear * len, params.sideFar * len, jaw) >
      shaftEvidence(bgr, fov, tip, dir, params.sideNear * len, params.sideFar * len, jaw))
    dir = -dir;
  // Refine: the line through the strip and the middles of the shaft's steel.
  std::vector<V2> points{tip};
  const V2 across(-dir.y(), dir.x());
  for (double a = params.refineNear; a <= params.refineFar + 1e-9; a += params.refineStep) {
    const V2 c = tip + a * len * dir;
    if (!inFov(fov, c) || !vision::steelAt(bgr, c, jaw)) continue;
    const double left = steelReach(bgr, c, across, params.maxCrossReach * len, params.maxGapPx, jaw);
    const double right = steelReach(bgr, c, -across, params.maxCrossReach * len, params.maxGapPx, jaw);
    if (left < 0 || right < 0) continue;
    points.push_back(c + 0.5 * (left - right) * across);
  }
  if (static_cast<int>(points.size()) - 1 >= params.minStations) {
    V2 mean = V2::Zero();
    for (const V2& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const V2& p : points) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const V2 fitted = eig.eigenvectors().col(1).normalized();
    dir = fitted.dot(dir) >= 0 ? fitted : V2(-fitted);
  }
  interaction::ToolObservation o;
  o.present = true;
  o.imageOnly = true;
  o.tipPx = tip;
  o.shaftDirPx = dir;
  o.pxPerMm = len / spec.diameterMm;
  o.jawSpread = vision::measureJawSpread(bgr, tip, dir, len, jaw);
  return o;
}

}  // namespace ts::report
