#pragma once
// The one adapter from the tracker's camera (vision::CameraIntrinsics, what a
// --calibration file holds) to the engine's projection (gfx::Intrinsics).
#include "app/vision/camera_intrinsics.hpp"
#include "engine/camera.hpp"

namespace ts::viewer {

inline gfx::Intrinsics toEngineCamera(const vision::CameraIntrinsics& c) {
  gfx::Intrinsics k;
  k.fx = c.fx;
  k.fy = c.fy;
  k.cx = c.cx;
  k.cy = c.cy;
  k.width = c.width;
  k.height = c.height;
  k.distortion = c.distortion;
  return k;
}

}  // namespace ts::viewer
