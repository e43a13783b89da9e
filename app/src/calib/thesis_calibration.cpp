#include "app/calib/thesis_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "app/calib/fov_circle.hpp"

namespace ts::calib {
namespace {

struct Pair {
  double distToCentre;
  double spacingPx;
  double spacingMm;
};

}  // namespace

Result<ThesisCalibration> calibrateThesis(const CalibrationViews& views, const std::vector<double>& depthsMm,
                                          const cv::Mat& whiteBackground) {
  const auto& board = views.board();
  if (static_cast<int>(depthsMm.size()) != views.frameCount())
    return makeError("--depths: got " + std::to_string(depthsMm.size()) + " depths for " +
                     std::to_string(views.frameCount()) + " images (one per image, in input order)");
  for (double z : depthsMm)
    if (!(z > 0.0)) return makeError("--depths: every depth must be positive (mm)");
  const int n = static_cast<int>(views.views().size());
  if (n < kMinViews)
    return makeError("only " + std::to_string(n) + " of " + std::to_string(views.frameCount()) +
                     " images show the " + std::string(patternName(board.kind)) + " " +
                     std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                     "; calibration needs at least " + std::to_string(kMinViews));

  ThesisCalibration out;
  const cv::Size size = views.imageSize();
  if (!whiteBackground.empty() && whiteBackground.size() != size)
    return makeError("the white-background image is " + std::to_string(whiteBackground.cols) + "x" +
                     std::to_string(whiteBackground.rows) + " but the grid images are " +
                     std::to_string(size.width) + "x" + std::to_string(size.height));
  const auto fov = detectFovCircle(whiteBackground.empty() ? views.meanImage() : whiteBackground);
  if (!whiteBackground.empty() && !fov)
    return makeError("the white-background image shows no circular field of view");
  cv::Point2d centre{(size.width - 1) / 2.0, (size.height - 1) / 2.0};
  if (fov) {
    centre = cv::Point2d(fov->cx, fov->cy);
    out.centreFromFov = true;
  }

  const auto object = boardPoints(board);
  const bool columnsAdjacent = board.kind != PatternKind::AsymmetricCircles;
  for (const auto& v : views.views()) {
    std::vector<Pair> pairs;
    const auto consider = [&](std::size_t a, std::size_t b) {
      const cv::Point2f mid = 0.5F * (v.imagePoints[a] + v.imagePoints[b]);
      pairs.push_back({std::hypot(mid.x - centre.x, mid.y - centre.y),
                       cv::norm(v.imagePoints[a] - v.imagePoints[b]),
                       static_cast<double>(cv::norm(object[a] - object[b]))});
    };
    for (int i = 0; i < board.rows; ++i) {
      for (int j = 0; j < board.cols; ++j) {
        const auto a = static_cast<std::size_t>(i * board.cols + j);
        if (j + 1 < board.cols) consider(a, a + 1);
        if (columnsAdjacent && i + 1 < board.rows) consider(a, a + static_cast<std::size_t>(board.cols));
      }
    }
    std::sort(pairs.begin(), pairs.end(),
              [](const Pair& x, const Pair& y) { return x.distToCentre < y.distToCentre; });
    const std::size_t use = std::min<std::size_t>(4, pairs.size());
    double px = 0.0;
    double mm = 0.0;
    for (std::size_t k = 0; k < use; ++k) {
      px += pairs[k].spacingPx / static_cast<double>(use);
      mm += pairs[k].spacingMm / static_cast<double>(use);
    }
    const double z = depthsMm[static_cast<std::size_t>(v.frameIndex)];
    out.table.push_back(DepthScale{v.name, z, px, mm, mm / px, px * z / mm});
  }
  std::sort(out.table.begin(), out.table.end(),
            [](const DepthScale& a, const DepthScale& b) { return a.depthMm < b.depthMm; });

  double f = 0.0;
  for (const auto& row : out.table) f += row.focalPx / static_cast<double>(out.table.size());
  out.model.width = size.width;
  out.model.height = size.height;
  out.model.fx = f;
  out.model.fy = f;
  out.model.cx = centre.x;
  out.model.cy = centre.y;
  out.model.distortion.assign(5, 0.0);
  out.model.views = n;
  out.model.fov = fov;
  out.model.rms = reprojectionRms(views, out.model);
  return out;
}

double mmPerPixelAt(const std::vector<DepthScale>& table, double depthMm) {
  if (table.empty()) return 0.0;
  if (table.size() == 1) return table.front().mmPerPx * depthMm / table.front().depthMm;
  std::size_t hi = 1;
  while (hi + 1 < table.size() && table[hi].depthMm < depthMm) ++hi;
  const auto& a = table[hi - 1];
  const auto& b = table[hi];
  if (b.depthMm == a.depthMm) return a.mmPerPx;
  const double t = (depthMm - a.depthMm) / (b.depthMm - a.depthMm);
  return a.mmPerPx + t * (b.mmPerPx - a.mmPerPx);
}

}  // namespace ts::calib
