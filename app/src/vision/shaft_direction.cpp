// Step 1 of measureMarker: the shaft's direction in the image (docs/TRACKING.md,
// "Sub-pixel measurement").
#include <algorithm>
#include <array>
#include <cmath>

#include "silhouette_edges.hpp"

namespace ts::vision::edges {

bool inFovCircle(const cv::Mat& img, const camera::FovCircle& fov, const V2& q, double margin) {
  return std::hypot(q.x() - fov.cx, q.y() - fov.cy) < fov.radius - margin && inImage(img, q.x(), q.y());
}

std::pair<double, double> blobExtent(const Blob& blob, const V2& c0, const V2& d) {
  double lo = 1e300, hi = -1e300;
  for (const cv::Point& p : blob.pixels) {
    const double t = (V2(p.x, p.y) - c0).dot(d);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {lo, hi};
}

V2 ShaftDirection::runMiddle() const {
  std::size_t lo = best, hi = best;  // the run of best grey scores holding `best`
  while (scores[(lo + 71) % 72] >= bestScore && (lo + 71) % 72 != best) lo = (lo + 71) % 72;
  while (scores[(hi + 1) % 72] >= bestScore && (hi + 1) % 72 != lo) hi = (hi + 1) % 72;
  const double phi =
      (static_cast<double>(lo) + 0.5 * static_cast<double>((hi + 72 - lo) % 72)) * CV_PI / 36.0;
  return {std::cos(phi), std::sin(phi)};
}

ShaftDirection findShaftDirection(const cv::Mat& bgr, const Blob& blob, const camera::FovCircle& fov) {
  const V2 c0{blob.centroid.x, blob.centroid.y};
  auto inFov = [&](const V2& q, double margin) { return inFovCircle(bgr, fov, q, margin); };
  auto extent = [&](const V2& d) { return blobExtent(blob, c0, d); };
  // 1. Shaft direction: the direction from the blob along which the image
  //    stays grey (low saturation, not black) the longest.
  const double size = std::max(blob.length, 6.0);
  ShaftDirection r;
  r.dir = V2{-blob.principalAxis.y, blob.principalAxis.x};
  for (int k = 0; k < 72; ++k) {
    const double phi = k * CV_PI / 36.0;
    const V2 d{std::cos(phi), std::sin(phi)};
    const double start = extent(d).second + 2.0;
    int grey = 0;
    constexpr int kN = 20;
    for (int i = 0; i < kN; ++i) {
      const V2 q = c0 + d * (start + 1.2 * size * i / kN);
      if (!inFov(q, 1)) break;
      const V3 col = sample(bgr, q.x(), q.y());
      if (isGrey(col)) ++grey;
    }
    const double score = static_cast<double>(grey) / kN;
    r.scores[static_cast<std::size_t>(k)] = score;
    if (score > r.bestScore) {
      r.bestScore = score;
      r.best = static_cast<std::size_t>(k);
      r.dir = d;
    }
  }
  r.found = r.bestScore >= 0.6;
  if (!r.found) r.dir = V2{-blob.principalAxis.y, blob.principalAxis.x};
  // Ambiguous grey: the near-best directions are not one run of at most 40 deg
  // (a white or grey background; another tool's shaft behind the marker, whose
  // grey merges with this shaft's into one run of ~60 deg; one shaft alone gives
  // 35-40 deg). The grey test alone then picked the first of them (on a white
  // rod top: across the shaft, breadth = the strip's width, z 2.5x; or no edges
  // at all; the other tool's shaft: breadth ~20 % small). Take the direction
  // along which the silhouette keeps the blob's breadth.
  bool chosenBySilhouette = false;
  if (r.found) {
    int near = 0, runs = 0;
    for (std::size_t k = 0; k < 72; ++k) {
      const bool in = r.scores[k] >= r.bestScore - 0.1, prevIn = r.scores[(k + 71) % 72] >= r.bestScore - 0.1;
      near += in ? 1 : 0;
      runs += in && !prevIn ? 1 : 0;
    }
    if (runs > 1 || near > 8) {
      const V2 greyBest = r.dir;
      int bestStations = 0;
      double bestGrey = -1, bestAcross = -1;
      const V2 across{blob.principalAxis.x, blob.principalAxis.y};
      for (std::size_t k = 0; k < 72; k += 2) {
        if (r.scores[k] < r.bestScore - 0.1) continue;
        const double phi = static_cast<double>(k) * CV_PI / 36.0;
        const V2 d{std::cos(phi), std::sin(phi)}, nn{-d.y(), d.x()};
        const auto [b0, b1] = extent(nn);
        const int st = shaftStations(bgr, fov, c0, d, extent(d).second + 3.0, 0.25 * size, 0.5 * (b0 + b1),
                                     0.5 * (b1 - b0) + 0.5);
        const double perp = 1.0 - std::abs(d.dot(across));
        if (st > bestStations ||
            (st == bestStations && st > 0 &&
             (r.scores[k] > bestGrey || (r.scores[k] == bestGrey && perp > bestAcross)))) {
          bestStations = st;
          bestGrey = r.scores[k];
          bestAcross = perp;
          r.dir = d;
        }
      }
      // Where the grey test's first choice lies on the same line, within the
      // 30 deg the two edge passes of measureMarker turn the direction by (the jaws beyond
      // the strip make a second grey run too), keep it and its full-breadth test
      // for the way along the line.
      chosenBySilhouette = bestStations > 0 && std::abs(r.dir.dot(greyBest)) < std::cos(30.0 * CV_PI / 180.0);
      if (!chosenBySilhouette) r.dir = greyBest;
    }
  }
  if (r.found && !chosenBySilhouette) {
    // The grey found may be the jaws beyond the strip: the shaft is the side
    // that keeps the full breadth.
    const V2 nn{-r.dir.y(), r.dir.x()};
    const auto [b0, b1] = extent(nn);
    const double midN = 0.5 * (b0 + b1), halfB = 0.5 * (b1 - b0) + 0.5;
    const int ahead = fullBreadthRun(bgr, fov, c0, r.dir, extent(r.dir).second + 2.0, midN, halfB);
    const int behind = fullBreadthRun(bgr, fov, c0, V2(-r.dir), extent(-r.dir).second + 2.0, -midN, halfB);
    if (behind > ahead) r.dir = -r.dir;
  }
  return r;
}

}  // namespace ts::vision::edges
