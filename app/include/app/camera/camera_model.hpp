#pragma once
// CameraModel: the one camera every module uses (calibration output, the
// tracker, the simulator, the viewer). Pinhole + OpenCV's distortion model +
// the scope's circular field of view. Pixels have (0,0) at the centre of the
// top-left pixel; the camera frame is in mm, x right, y down, z forward.
//
// Distortion, OpenCV order and meaning (cv::projectPoints), N = 0, 4, 5, 8, 12 or 14:
//   k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tx ty]]]]
//   radial (1 + k1 r² + k2 r⁴ + k3 r⁶) / (1 + k4 r² + k5 r⁴ + k6 r⁶),
//   tangential p1 p2, thin prism s1..s4, sensor tilt tx ty (radians).
// The default-constructed model is the simulator's default 640×480 camera
// (fx = fy = 500, principal point at the image centre), no distortion, no FOV circle.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace ts::camera {

// The scope's circular field of view in the image, px.
struct FovCircle {
  double cx = 0, cy = 0, radius = 0;
};

struct CameraModel {
  double fx = 500, fy = 500, cx = 319.5, cy = 239.5;  // px
  int width = 640, height = 480;                      // px; 0 = unknown (only where set so explicitly)
  std::vector<double> distortion;                     // OpenCV order (above); empty = none
  std::optional<FovCircle> fov;                       // absent for a rectangular camera
  std::optional<double> rms;                          // reprojection error of the calibration, px
  std::optional<int> views;                           // views the calibration used

  [[nodiscard]] bool hasDistortion() const;
  // Ideal normalised (x/z, y/z) -> distorted normalised coordinates (OpenCV's model).
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& xn) const;
  // Pixel -> ideal normalised coordinates (Newton inverse of distort, converged to 1e-13).
  [[nodiscard]] Eigen::Vector2d pixelToNormalized(const Eigen::Vector2d& px) const;
  // Camera-frame point (mm, z > 0) -> pixel, distortion applied.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p) const;
  // Pixel -> unit viewing ray in the camera frame.
  [[nodiscard]] Eigen::Vector3d ray(const Eigen::Vector2d& px) const;
  // The FOV circle, or the circle that covers the whole frame when there is none.
  [[nodiscard]] FovCircle fovOrFrame() const;
};

// The simulator's default camera for a width × height frame: the default model
// (fx = fy = 500 at 640 px wide) scaled, principal point at the frame centre.
[[nodiscard]] CameraModel defaultCamera(int width, int height);

// The distortion coefficient counts OpenCV defines (0 = none).
[[nodiscard]] bool isDistortionCount(std::size_t n);

}  // namespace ts::camera
