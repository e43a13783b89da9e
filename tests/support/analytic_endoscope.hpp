#pragma once
// A CPU ray-caster with exact ground truth, for tracking tests and benchmarks
// until the engine-based simulator (app/sim) exists: cylinder shafts (grey
// metal, ambient + headlight diffuse + specular) with a coloured strip marker
// at the tip, over a tissue-like plane (reddish/pink, bluish veins, white
// specular highlights), inside the scope's circular FOV, with Gaussian noise,
// 8x8 supersampling wherever a pixel's corners see different surfaces, and the
// camera's lens distortion.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "app/camera/camera_model.hpp"

namespace ts::vision::testing {

struct AnalyticTool {
  Eigen::Vector3d tip{0, 0, 60};             // strip centre on the shaft axis, mm, camera frame
  Eigen::Vector3d towardsEntry{-1, -1, -1};  // shaft direction from the tip (normalised on use)
  double diameterMm = 5.0;
  double markerWidthMm = 2.0;
  double beyondStripMm = 3.0;             // shaft continues this far past the strip, flat end
  double lengthMm = 400.0;                // from the tip towards the entry
  cv::Vec3d markerBgr{0.95, 0.45, 0.10};  // albedo 0-1 (default: blue, hue ~222 deg)
  bool flash = false;                     // a white specular flash over the strip
};

struct AnalyticScene {
  camera::CameraModel camera;
  std::vector<AnalyticTool> tools;
  double tissueDepthMm = 150.0;  // tissue plane z = const
  bool tissue = true;            // false: flat grey background
  std::uint32_t seed = 1;        // texture offset and noise
  double noiseSigma = 2.0;       // Gaussian sensor noise, levels of 255
};

cv::Mat renderAnalytic(const AnalyticScene& scene);

}  // namespace ts::vision::testing
