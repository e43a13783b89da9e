#pragma once
// Generated organ-like regions for the contour experiments (thesis §3.3.2,
// tables 3.1.a–c): a smooth star-shaped boundary r(θ) = R (1 + Σ a_k cos(kθ + φ_k)),
// its true mask, seeds placed evenly along it with the tracker's placement
// error, and a synthetic endoscope-like frame of it for the active contour
// (organ darker or brighter than a shaded background, sensor noise, a few
// clipped specular highlights). Everything is drawn from one seeded RNG.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "app/interaction/contour_metrics.hpp"

namespace ts::interaction {

struct OrganPhantomParams {
  cv::Size imageSize{640, 480};             // the thesis's 640×480 frames (§3.3.1)
  int firstHarmonic = 2, lastHarmonic = 5;  // harmonics of the boundary
  double harmonicAmplitude = 0.35;          // a_k drawn from U(0, harmonicAmplitude / k)
  double centreJitterPx = 30;               // centre drawn within this of the image centre
  double contrast = 35;                     // |organ − background| grey levels
  double shadingAmplitude = 12;             // smooth low-frequency shading, grey levels
  double noiseSigma = 8;                    // Gaussian sensor noise, grey levels
  double edgeBlurSigmaPx = 0.8;             // optics: the boundary is a blurred step
  int highlights = 4;                       // specular spots, clipped to 255
  double highlightRadiusPx = 6;             // spot radius (Gaussian σ of the spot ≈ radius / 2)
};

struct OrganShape {
  Eigen::Vector2d centre{0, 0};
  double radius = 0;              // R, px
  std::vector<double> amplitude;  // a_k for k = firstHarmonic + index
  std::vector<double> phase;      // φ_k
  int firstHarmonic = 2;

  [[nodiscard]] double radiusAt(double theta) const;
  [[nodiscard]] Eigen::Vector2d pointAt(double theta) const;
  // Boundary sampled at n angles (dense: n = 4096 is far below 0.01 px error here).
  [[nodiscard]] Polyline2 boundary(int n = 4096) const;
  // 255 where the pixel centre is strictly inside the boundary.
  [[nodiscard]] cv::Mat mask(cv::Size size) const;
};

// A random shape whose enclosed area is areaPx (½∫r²dθ = πR²(1 + ½Σa_k²)).
OrganShape randomOrganShape(double areaPx, const OrganPhantomParams& p, std::mt19937& rng);
// n seeds evenly spaced in arc length from a random start, each moved by an
// isotropic Gaussian of sigmaPx per axis (the tracker's placement error).
Polyline2 placeSeeds(const OrganShape& shape, int n, double sigmaPx, std::mt19937& rng);
// 8-bit BGR frame of the shape (grey in all three channels).
cv::Mat renderOrganFrame(const OrganShape& shape, const OrganPhantomParams& p, std::mt19937& rng);

}  // namespace ts::interaction
