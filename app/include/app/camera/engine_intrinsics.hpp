#pragma once
// The one adapter from the camera model (what a --calibration file holds) to
// the engine's projection (gfx::Intrinsics). Header-only, so that
// toolsight_camera does not link the engine: include it only from modules that
// link toolsight_engine (sim, render, viewer, the CLI).
#include "app/camera/camera_model.hpp"
#include "engine/camera.hpp"

namespace ts::camera {

inline gfx::Intrinsics toEngineIntrinsics(const CameraModel& c) {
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

}  // namespace ts::camera
