#include "app/calib/calibration.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "app/calib/fov_circle.hpp"

namespace ts::calib {
namespace {

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// cornerSubPix's half window: under half the smallest corner spacing, so a
// window never reaches a neighbouring corner.
cv::Size subPixWindow(const std::vector<cv::Point2f>& corners, cv::Size pattern) {
  double minD = 1e9;
  for (int i = 0; i < pattern.height; ++i) {
    for (int j = 0; j < pattern.width; ++j) {
      const auto& p = corners[static_cast<std::size_t>(i * pattern.width + j)];
      if (j + 1 < pattern.width)
        minD = std::min(minD, cv::norm(p - corners[static_cast<std::size_t>(i * pattern.width + j + 1)]));
      if (i + 1 < pattern.height)
        minD = std::min(minD, cv::norm(p - corners[static_cast<std::size_t>((i + 1) * pattern.width + j)]));
    }
  }
  const int half = std::clamp(static_cast<int>(minD * 0.4), 2, 11);
  return {half, half};
}

// A BGR or BGRA image as 8-bit grey; a grey image as it is.
cv::Mat toGrey(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = image;
  return grey;
}

}  // namespace

std::vector<cv::Point2f> detectBoard(const cv::Mat& image, const BoardSpec& board) {
  const cv::Mat grey = toGrey(image);
  const cv::Size pattern(board.cols, board.rows);
  std::vector<cv::Point2f> pts;
  bool found = false;
  try {
    switch (board.kind) {
      case PatternKind::Chessboard:
        found = cv::findChessboardCorners(
            grey, pattern, pts,
            cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
        if (found) {
          // cornerSubPix on a slightly blurred copy: on a sharp image its
          // gradient-weighted solution locks towards pixel centres (0.07 px bias
          // measured on rendered boards, 0.03 px after a sigma 1.5 blur).
          cv::Mat smooth;
          grey.convertTo(smooth, CV_32F);
          cv::GaussianBlur(smooth, smooth, cv::Size(0, 0), 1.5);
          cv::cornerSubPix(smooth, pts, subPixWindow(pts, pattern), cv::Size(-1, -1),
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-4));
        }
        break;
      case PatternKind::Circles:
        found = cv::findCirclesGrid(grey, pattern, pts, cv::CALIB_CB_SYMMETRIC_GRID);
        break;
      case PatternKind::AsymmetricCircles:
        found = cv::findCirclesGrid(grey, pattern, pts, cv::CALIB_CB_ASYMMETRIC_GRID);
        break;
    }
  } catch (const cv::Exception&) {
    found = false;
  }
  if (!found || pts.size() != static_cast<std::size_t>(board.cols * board.rows)) return {};
  return pts;
}

CalibrationViews::CalibrationViews(BoardSpec board) : board_(std::move(board)) {}

Status CalibrationViews::add(const std::string& name, const cv::Mat& image) {
  if (image.empty()) return makeError(name + ": empty image");
  if (image.depth() != CV_8U) return makeError(name + ": expected an 8-bit image");
  if (frames_ == 0) {
    size_ = image.size();
    first_name_ = name;
    sum_ = cv::Mat::zeros(size_, CV_64F);
  } else if (image.size() != size_) {
    return makeError(name + ": image is " + sizeText(image.size()) + " but " + first_name_ + " is " +
                     sizeText(size_) + " (all images must have one size)");
  }
  const cv::Mat grey = toGrey(image);
  cv::accumulate(grey, sum_);
  const int index = frames_++;
  auto pts = detectBoard(grey, board_);
  if (pts.empty()) {
    skipped_.push_back(name);
    return {};
  }
  views_.push_back(ViewDetection{name, index, std::move(pts)});
  return {};
}

cv::Mat CalibrationViews::meanImage() const {
  cv::Mat mean;
  if (frames_ == 0) return mean;
  sum_.convertTo(mean, CV_32F, 1.0 / frames_);
  return mean;
}

Result<camera::CameraModel> calibrateOpenCv(const CalibrationViews& views,
                                            const OpenCvCalibrationOptions& options) {
  const auto& board = views.board();
  const int n = static_cast<int>(views.views().size());
  if (n < kMinViews)
    return makeError("only " + std::to_string(n) + " of " + std::to_string(views.frameCount()) +
                     " images show the " + std::string(patternName(board.kind)) + " " +
                     std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                     "; calibration needs at least " + std::to_string(kMinViews));
  const auto object = boardPoints(board);
  std::vector<std::vector<cv::Point3f>> objectPoints(static_cast<std::size_t>(n), object);
  std::vector<std::vector<cv::Point2f>> imagePoints;
  imagePoints.reserve(static_cast<std::size_t>(n));
  for (const auto& v : views.views()) imagePoints.push_back(v.imagePoints);
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat dist;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  double rms = 0.0;
  try {
    rms = cv::calibrateCamera(
        objectPoints, imagePoints, views.imageSize(), k, dist, rvecs, tvecs, options.flags,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, DBL_EPSILON));
  } catch (const cv::Exception& e) {
    return makeError("calibrateCamera failed: " + e.err);
  }
  if (!std::isfinite(rms)) return makeError("calibrateCamera did not converge");
  auto model = camera::cameraModelFromMatrices(k, dist, views.imageSize());
  if (!model) return makeError("calibrateCamera gave an invalid camera: " + model.message());
  model->rms = rms;
  model->views = n;
  if (options.detectFov) model->fov = detectFovCircle(views.meanImage());
  return model;
}

double reprojectionRms(const CalibrationViews& views, const camera::CameraModel& model) {
  const auto object = boardPoints(views.board());
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& v : views.views()) {
    cv::Vec3d rvec;
    cv::Vec3d tvec;
    if (!cv::solvePnP(object, v.imagePoints, camera::cameraMatrix(model),
                      camera::distortionCoefficients(model), rvec, tvec))
      continue;
    std::vector<cv::Point2f> proj;
    cv::projectPoints(object, rvec, tvec, camera::cameraMatrix(model), camera::distortionCoefficients(model),
                      proj);
    for (std::size_t i = 0; i < proj.size(); ++i) {
      const cv::Point2f d = proj[i] - v.imagePoints[i];
      sum += static_cast<double>(d.dot(d));
      ++count;
    }
  }
  return count == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(count));
}

}  // namespace ts::calib
