#include "app/vision/jaw_spread.hpp"

#include <algorithm>
#include <cmath>

namespace ts::vision {

namespace {

constexpr double kStepPx = 0.5;  // sampling step along a cross-section

bool inside(const cv::Mat& bgr, const Eigen::Vector2d& p) {
  return p.x() >= 0 && p.y() >= 0 && p.x() <= bgr.cols - 1 && p.y() <= bgr.rows - 1;
}

}  // namespace

// HSV saturation and value (0-1) of the nearest pixel.
bool steelAt(const cv::Mat& bgr, const Eigen::Vector2d& p, const JawSpreadParams& params) {
  const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
  if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) return false;
  const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
  const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  const double value = hi / 255.0;
  const double saturation = hi > 0 ? static_cast<double>(hi - lo) / hi : 0.0;
  return value >= params.minValue && saturation <= params.maxSaturation;
}

namespace {

// The extent (px, from the lowest to the highest offset) of the steel runs at least minRunPx
// long on the line centre + s·dir, |s| <= reachPx, gaps up to bridgePx inside a run bridged;
// 0 when there is none.
double steelExtent(const cv::Mat& bgr, const Eigen::Vector2d& centre, const Eigen::Vector2d& dir,
                   double reachPx, double minRunPx, double bridgePx, const JawSpreadParams& params) {
  double lo = 0, hi = 0, runStart = 0, lastSteel = 0;
  bool inRun = false, any = false;
  const auto closeRun = [&] {
    inRun = false;
    if (lastSteel - runStart < minRunPx) return;
    lo = any ? std::min(lo, runStart) : runStart;
    hi = any ? std::max(hi, lastSteel) : lastSteel;
    any = true;
  };
  for (double s = -reachPx; s <= reachPx; s += kStepPx) {
    if (steelAt(bgr, centre + s * dir, params)) {
      if (!inRun) runStart = s;
      inRun = true;
      lastSteel = s;
    } else if (inRun && s - lastSteel > bridgePx) {
      closeRun();
    }
  }
  if (inRun) closeRun();
  return hi - lo;
}

}  // namespace

std::optional<double> measureJawSpread(const cv::Mat& bgr, const Eigen::Vector2d& tipPx,
                                       const Eigen::Vector2d& shaftDirPx, double breadthPx,
                                       const JawSpreadParams& params) {
  if (bgr.empty() || bgr.type() != CV_8UC3 || breadthPx <= 0 || shaftDirPx.norm() < 0.5 ||
      params.sections < 1)
    return std::nullopt;
  const Eigen::Vector2d ahead = -shaftDirPx.normalized();
  const Eigen::Vector2d across(-ahead.y(), ahead.x());
  const double reachPx = params.reachBreadths * breadthPx, minRunPx = params.minRunBreadths * breadthPx,
               bridgePx = params.bridgeBreadths * breadthPx;
  int used = 0;
  double best = 0;
  for (int i = 0; i < params.sections; ++i) {
    const double f = params.sections == 1 ? 0.0 : static_cast<double>(i) / (params.sections - 1);
    const double along = (params.nearAlong + f * (params.farAlong - params.nearAlong)) * breadthPx;
    const Eigen::Vector2d centre = tipPx + along * ahead;
    if (!inside(bgr, centre)) continue;
    ++used;
    best = std::max(best, steelExtent(bgr, centre, across, reachPx, minRunPx, bridgePx, params) / breadthPx);
  }
  if (used < params.minSections) return std::nullopt;
  return best;
}

}  // namespace ts::vision
