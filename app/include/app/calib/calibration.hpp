#pragma once
// Board detection over a set of frames and OpenCV's calibration
// (findChessboardCorners + cornerSubPix, findCirclesGrid, calibrateCamera).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "app/calib/board.hpp"
#include "app/camera/camera_file.hpp"
#include "core/result.hpp"

namespace ts::calib {

// Calibration needs at least this many views that show the board.
inline constexpr int kMinViews = 5;

struct ViewDetection {
  std::string name;
  int frameIndex = 0;                    // position among all frames added
  std::vector<cv::Point2f> imagePoints;  // in boardPoints() order
};

// Detects the board in one 8-bit image (grey or BGR); empty when not found.
std::vector<cv::Point2f> detectBoard(const cv::Mat& image, const BoardSpec& board);

class CalibrationViews {
 public:
  explicit CalibrationViews(BoardSpec board);

  // Detects the board; a frame whose size differs from the first one's is an
  // error naming both; a frame without the board is recorded in skipped().
  Status add(const std::string& name, const cv::Mat& image);

  [[nodiscard]] const BoardSpec& board() const { return board_; }
  [[nodiscard]] const std::vector<ViewDetection>& views() const { return views_; }
  [[nodiscard]] const std::vector<std::string>& skipped() const { return skipped_; }
  [[nodiscard]] int frameCount() const { return frames_; }
  [[nodiscard]] cv::Size imageSize() const { return size_; }
  // Mean grey level of every frame added (CV_32F), for the FOV circle.
  [[nodiscard]] cv::Mat meanImage() const;

 private:
  BoardSpec board_;
  std::vector<ViewDetection> views_;
  std::vector<std::string> skipped_;
  std::string first_name_;
  cv::Size size_{0, 0};
  cv::Mat sum_;
  int frames_ = 0;
};

struct OpenCvCalibrationOptions {
  int flags = 0;          // cv::CALIB_* flags for calibrateCamera
  bool detectFov = true;  // look for the scope's circular field of view
};

// Fewer than kMinViews views → an error saying how many of how many frames showed the board.
Result<camera::CameraModel> calibrateOpenCv(const CalibrationViews& views,
                                            const OpenCvCalibrationOptions& options = {});

// RMS reprojection error (px) of `model` on the views, each view's pose from solvePnP.
double reprojectionRms(const CalibrationViews& views, const camera::CameraModel& model);

}  // namespace ts::calib
