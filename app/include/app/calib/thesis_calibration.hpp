#pragma once
// The thesis's calibration (§2.2, figures 2.12 / 2.13): a pinhole camera without
// distortion whose
//   image centre  is the centre of the scope's bright disc (the FOV circle of
//                 the frames' mean; the image centre when there is no circle),
//   focal length  f = Δpx · Z / Δmm (thesis eq. 1) from the on-screen spacing
//                 Δpx of adjacent grid points Δmm apart, with the grid facing
//                 the scope at the known depth Z; the mean over the depths,
//   pixel→mm      the factor Δmm / Δpx at each depth (figure 2.13), linearly
//                 interpolated between depths.
// Δpx is the mean spacing of the (up to) 4 adjacent pairs nearest the image
// centre, where the thesis's undistorted model holds best.
#include <string>
#include <vector>

#include "app/calib/calibration.hpp"
#include "app/camera/camera_file.hpp"
#include "core/result.hpp"

namespace ts::calib {

struct DepthScale {
  std::string view;
  double depthMm = 0.0;
  double spacingPx = 0.0;  // Δpx for spacingMm
  double spacingMm = 0.0;  // Δmm
  double mmPerPx = 0.0;    // figure 2.13
  double focalPx = 0.0;    // Δpx · Z / Δmm
};

struct ThesisCalibration {
  camera::CameraModel model;      // fx = fy = f, no distortion, rms from solvePnP per view
  std::vector<DepthScale> table;  // sorted by depth
  bool centreFromFov = false;     // false: no FOV circle, the image centre was used
};

// depthsMm: one per frame added to `views` (skipped frames included), the
// distance from the scope to the grid along the optical axis.
// whiteBackground: the thesis's shot of a white background; when given, the
// centre comes from its disc (an error if it has none) instead of the frames' mean.
Result<ThesisCalibration> calibrateThesis(const CalibrationViews& views, const std::vector<double>& depthsMm,
                                          const cv::Mat& whiteBackground = {});

// mm per pixel at `depthMm`, linear between the table's depths and linear
// extrapolation outside them (the thesis's "appropriate conversion factor").
double mmPerPixelAt(const std::vector<DepthScale>& table, double depthMm);

}  // namespace ts::calib
