#pragma once
// The engine tests' camera: a pinhole of focal length `f` px, its principal
// point at the image centre (pixel (0,0) is the centre of the top-left pixel).
#include "engine/camera.hpp"

namespace ts::testing {

inline gfx::Intrinsics centredPinhole(int width, int height, double f) {
  gfx::Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = f;
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  return k;
}

}  // namespace ts::testing
