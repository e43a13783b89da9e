#pragma once
// The tests' endoscope camera, set up once: camera::defaultCamera (fx = fy =
// 500 px at 640 px wide, principal point at the frame centre, no distortion),
// optionally with the scope's circular field of view.
#include "app/camera/camera_model.hpp"

namespace ts::testing {

// The scope's FOV radius at 640 px wide (inside the 480 px height); scales with the width.
inline constexpr double kScopeFovRadiusAt640Px = 236.0;

// camera::defaultCamera(width, height): a rectangular camera.
inline camera::CameraModel testCamera(int width = 640, int height = 480) {
  return camera::defaultCamera(width, height);
}

// testCamera with the scope's FOV circle, centred, radius 236 px at 640 px wide.
inline camera::CameraModel scopeCamera(int width = 640, int height = 480) {
  camera::CameraModel c = camera::defaultCamera(width, height);
  c.fov = camera::FovCircle{c.cx, c.cy, kScopeFovRadiusAt640Px * width / 640.0};
  return c;
}

}  // namespace ts::testing
