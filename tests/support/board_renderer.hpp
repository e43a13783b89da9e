#pragma once
// CPU renderer of calibration boards seen through a camera::CameraModel, for the tests
// (test-support library): inverse mapping, so distortion is exact. For every output
// sample the distorted pixel is undistorted (Newton iteration on the model's
// own distortion function, converged to 1e-12), the ray meets the board plane
// and the pattern is shaded; n x n samples per pixel (a sheared grid, box
// filter) anti-alias.
// Pixel (0,0) is the centre of the top-left pixel.
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "app/calib/board.hpp"
#include "app/camera/camera_file.hpp"
#include "core/result.hpp"

namespace ts::calib {

// Board → camera: X_cam = R * X_board + t (mm).
struct BoardPose {
  cv::Matx33d rotation = cv::Matx33d::eye();
  cv::Vec3d translation{0.0, 0.0, 100.0};
};

// A pose from a Rodrigues vector (rad) and a translation (mm).
BoardPose poseFromRodrigues(const cv::Vec3d& rvec, const cv::Vec3d& tvec);

struct BoardRenderOptions {
  double black = 30.0;      // grey level of squares / dots
  double white = 220.0;     // grey level of the sheet (the whole z = 0 plane)
  double background = 0.0;  // grey level where a ray misses the plane
  // Dark outside this circle (the scope's field of view); edge anti-aliased.
  std::optional<camera::FovCircle> fov;
  double fovOutside = 8.0;  // grey level outside the field of view
  // Radial fall-off: gain 1 - vignetting * (r / r_ref)^2, r from the FOV centre
  // (or the principal point), r_ref the FOV radius (or half the image diagonal).
  double vignetting = 0.0;
  double noiseSigma = 0.0;  // Gaussian sensor noise, grey levels
  std::uint32_t seed = 1;
  bool bgr = false;  // CV_8UC3 (grey replicated) instead of CV_8UC1
};

class BoardRenderer {
 public:
  // Precomputes the ray of every sample (image size from the model, which
  // must have one); fails for a distortion model it cannot invert.
  static Result<BoardRenderer> create(const camera::CameraModel& model, int supersample = 4);

  [[nodiscard]] cv::Mat render(const BoardSpec& board, const BoardPose& pose,
                               const BoardRenderOptions& options) const;
  // A uniformly lit white plane facing the camera (the thesis's image-centre shot).
  [[nodiscard]] cv::Mat renderWhite(const BoardRenderOptions& options) const;

  [[nodiscard]] const camera::CameraModel& model() const { return model_; }

 private:
  BoardRenderer() = default;
  camera::CameraModel model_;
  int supersample_ = 4;
  // Normalised ray (x, y) per sample, row-major over (height*ss) x (width*ss);
  // NaN where the distortion could not be inverted.
  std::vector<cv::Vec2f> rays_;
};

// Distorts ideal normalised coordinates with OpenCV's model (k1..k6, p1, p2,
// s1..s4; the tilt tx, ty is not supported and must be zero).
cv::Point2d distortNormalized(const std::vector<double>& dist, cv::Point2d p);

}  // namespace ts::calib
