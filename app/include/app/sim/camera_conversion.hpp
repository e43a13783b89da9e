#pragma once
// The calibration's camera model (app/calib) and the tracker's intrinsics
// (app/vision) describe the same camera; the simulator renders with the one
// and reports the other. Field for field, both ways.
#include <cmath>
#include <optional>

#include "app/calib/camera_model.hpp"
#include "app/vision/camera_intrinsics.hpp"

namespace ts::sim {

inline vision::CameraIntrinsics toIntrinsics(const calib::CameraModel& m,
                                             std::optional<vision::FovCircle> fov) {
  vision::CameraIntrinsics cam;
  cam.width = m.image_width;
  cam.height = m.image_height;
  cam.fx = m.fx;
  cam.fy = m.fy;
  cam.cx = m.cx;
  cam.cy = m.cy;
  cam.distortion = m.distortion;
  cam.fov = fov;
  return cam;
}

// The FOV circle is kept unless it covers the whole frame (a rectangular camera has none).
inline calib::CameraModel toCameraModel(const vision::CameraIntrinsics& cam) {
  calib::CameraModel m;
  m.image_width = cam.width;
  m.image_height = cam.height;
  m.fx = cam.fx;
  m.fy = cam.fy;
  m.cx = cam.cx;
  m.cy = cam.cy;
  m.distortion = cam.distortion;
  if (cam.fov && cam.fov->radius < 0.5 * std::hypot(cam.width, cam.height))
    m.fov = calib::FovCircle{{cam.fov->cx, cam.fov->cy}, cam.fov->radius};
  return m;
}

}  // namespace ts::sim
