#pragma once
// The --calibration file: the one loader and the one saver of CameraModel,
// and the conversion from/to OpenCV's matrices.
//
// File format: OpenCV FileStorage YAML (XML and JSON read too) with the keys
//   image_width, image_height   int, px (optional, together; when absent the
//                               size is taken as (2·cx + 1) × (2·cy + 1))
//   camera_matrix               3x3 opencv-matrix [fx 0 cx; 0 fy cy; 0 0 1]; skew
//                               (element (0,1)) must be 0
//   distortion_coefficients     1xN or Nx1, N = 4, 5, 8, 12 or 14 (camera_model.hpp)
//   rms                         reprojection error of the calibration, px (optional)
//   views                       views the calibration used (optional)
//   fov_center, fov_radius      the scope's circular field of view, px (optional,
//                               together; absent for a rectangular camera)
// OpenCV's samples' `avg_reprojection_error` and `nr_of_frames` / `nframes` are
// read as rms and views when the ToolSight keys are absent.
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>

#include "app/camera/camera_model.hpp"
#include "core/result.hpp"

namespace ts::camera {

// [fx 0 cx; 0 fy cy; 0 0 1].
[[nodiscard]] cv::Matx33d cameraMatrix(const CameraModel& model);
// 1xN CV_64F (a 1x4 row of zeros when the model has no distortion).
[[nodiscard]] cv::Mat distortionCoefficients(const CameraModel& model);

// A model from OpenCV's matrices (`matrix` the 3x3 camera_matrix, `dist` 1xN or Nx1, N as
// above, or empty) and the image size. Errors name the key: "camera_matrix: skew is ...".
Result<CameraModel> cameraModelFromMatrices(const cv::Mat& matrix, const cv::Mat& dist, cv::Size imageSize);

// Errors name the file and the key: "cam.yml: camera_matrix: expected a 3x3 matrix, got 2x3".
Result<CameraModel> loadCameraModel(const std::filesystem::path& path);

// Writes YAML through a temporary file renamed into place (never a partial file);
// the size is written when known (width and height > 0). `extra`, when given,
// writes further nodes after the model's keys.
Status saveCameraModel(const CameraModel& model, const std::filesystem::path& path,
                       const std::function<void(cv::FileStorage&)>& extra = {});

}  // namespace ts::camera
