#pragma once
// Private to app/vision: sub-pixel edge tools for marker_measurement.cpp
// (profiles sampled along lines, colour unmixing, edge integration, robust
// line fit, ray-cylinder intersection).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/vision/blob.hpp"

namespace ts::vision::edges {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

constexpr double kStep = 0.25;  // px between profile samples
constexpr double kMinContrast = 12.0;

bool inImage(const cv::Mat& img, double x, double y);
// Bilinear BGR sample at a pixel-centre coordinate.
V3 sample(const cv::Mat& img, double x, double y);
double saturation(const V3& c);

struct Profile {
  std::vector<V3> c;
  double s0 = 0;
  [[nodiscard]] double s(std::size_t i) const { return s0 + kStep * static_cast<double>(i); }
  [[nodiscard]] std::size_t index(double s) const;
  [[nodiscard]] V3 mean(double a, double b) const;
};
Profile sampleLine(const cv::Mat& img, const V2& origin, const V2& dir, double s0, double s1);

// Fraction of "inside" in colour p, modelled as p = a·ĉ + beta·o: the inside
// has a known chromaticity ĉ but unknown brightness (shading), the outside a
// known colour o. inside() returns 1 - beta.
struct Unmixer {
  V3 chat, o;
  double det = 0, cc = 0, co = 0, oo = 0;
  Unmixer(const V3& insideColour, const V3& outside);
  [[nodiscard]] double contrast() const;  // separation orthogonal to ĉ, levels
  [[nodiscard]] double inside(const V3& p) const;
};

// Edge between inside (towards -sign) and outside (towards +sign) near e0.
std::optional<double> refineEdge(const Profile& p, double e0, int sign);
// Coarse edges of a profile centred on an object (see the .cpp).
std::optional<std::pair<double, double>> coarseEdges(const Profile& p, double halfWidth);

struct Line2 {
  V2 point, dir;  // dir unit
  double rms = 0;
  [[nodiscard]] double distance(const V2& q) const {
    return std::abs((q - point).x() * dir.y() - (q - point).y() * dir.x());
  }
};
std::optional<Line2> fitLine(std::vector<V2> pts, double minResidual);

// Grey: the shaft's metal (low saturation, not black); specular highlights count.
bool isGrey(const V3& col);

// How far (in stations of half a breadth, at most 16) the grey region beyond
// the blob keeps the shaft's full breadth along d, from `start` (px along d
// from c0) with the band's centre at `mid` across and half breadth hb. The
// shaft runs on to the FOV edge at full breadth (wider where it comes nearer
// the camera); jaw blades beyond the strip are narrower (closed) or leave a
// gap (open), and a shaft that ends past the strip gives way to tissue.
int fullBreadthRun(const cv::Mat& bgr, const camera::FovCircle& fov, const V2& c0, const V2& d, double start,
                   double mid, double hb);

// How many of kShaftStations lines across d, `step` px apart from `start` (px
// along d from c0) on, cross a contrast edge on both sides where a shaft of
// the blob's breadth would have its silhouette: within max(2.5 px, 0.2 hb) of
// mid -/+ hb (all of them when every line up to the FOV edge does). Tells the shaft from a grey or white
// background (which "grey" alone does not: a white rod top, a plate, another tool's narrower shaft behind the
// marker).
constexpr int kShaftStations = 6;
int shaftStations(const cv::Mat& bgr, const camera::FovCircle& fov, const V2& c0, const V2& d, double start,
                  double step, double mid, double hb);

// q more than margin inside the FOV circle and inside the image.
bool inFovCircle(const cv::Mat& img, const camera::FovCircle& fov, const V2& q, double margin);
// The blob's pixels' extent along d, measured from c0.
std::pair<double, double> blobExtent(const Blob& blob, const V2& c0, const V2& d);

// Step 1 of measureMarker (shaft_direction.cpp): the direction from the blob
// along which the image stays grey the longest, of its two ways the shaft's.
struct ShaftDirection {
  V2 dir{1, 0};                     // unit, from the blob along the shaft
  bool found = false;               // best grey score >= 0.6 (else dir is across the long axis)
  std::array<double, 72> scores{};  // grey score per 5 deg
  std::size_t best = 0;             // the first direction with the best score
  double bestScore = -1;
  // The middle of the run of best scores that holds `best`.
  [[nodiscard]] V2 runMiddle() const;
};
ShaftDirection findShaftDirection(const cv::Mat& bgr, const Blob& blob, const camera::FovCircle& fov);

// Nearest intersection of a ray from the origin with the cylinder (axis point x0, unit a, radius r).
std::optional<V3> hitCylinder(const V3& ray, const V3& x0, const V3& a, double r);

}  // namespace ts::vision::edges
