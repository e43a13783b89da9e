#pragma once
// Refinement of a seed contour by an active contour (thesis future work
// §5.3.1; Kass, Witkin & Terzopoulos 1988). The snake v(s) minimises
//   E = ∫ w1 |v'|² + w2 |v''|² + E_ext(v) ds,   E_ext = −|∇(G_σ ∗ I)|²,
// by the semi-implicit KWT step
//   (A + γ I + W) v_{t+1} = γ v_t + κ F(v_t) + p n(v_t) + W s,
// A the cyclic pentadiagonal matrix of the tension (α) and stiffness (β)
// terms, factorised once (sparse LDLᵀ); F = σ ∇(|∇(G_σ∗I)|² / max), the
// normalised edge force; p a balloon pressure along the outward normal n;
// W soft springs pulling the snake point of each seed towards the seed.
// Coarse to fine: one pass per σ, the large σ giving the capture range the
// seeds' placement error needs, the small one the localisation.
// Specular highlights (§3.3.4): pixels at or above clipLevel carry no edge
// information; the force is zero within clipMarginSigmas·σ of them, so the
// snake bridges a highlight on internal forces and anchors alone.
// All image work is done in the contour's bounding box plus a margin.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "app/interaction/contour_metrics.hpp"
#include "core/result.hpp"

namespace ts::interaction {

struct ActiveContourParams {
  double spacingPx = 3.0;                // distance between snake points (initial contour resampled)
  double alpha = 0.05;                   // tension weight w1, per point
  double beta = 0.05;                    // stiffness weight w2, per point
  double gamma = 1.0;                    // viscosity: the step is (edge force)/γ px at most
  double kappa = 1.0;                    // weight of the normalised edge force
  double balloon = 0.0;                  // pressure along the outward normal, px per step (+ inflates)
  double anchorWeight = 0.05;            // spring constant of the seed anchors (0: free snake)
  std::vector<double> sigmas{4.0, 1.5};  // Gaussian σ per pass, px, coarse to fine
  int maxIterationsPerPass = 120;        // steps per pass at most
  double convergedPx = 0.005;            // a pass ends when the mean point motion per step is below this
  double clipLevel = 250.0;              // grey level (8-bit scale) at or above which a pixel is clipped
  double clipMarginSigmas = 2.5;         // no edge force within this many σ of a clipped pixel
  double roiMarginPx = 24.0;             // image margin around the contour's bounding box
};

struct ActiveContourResult {
  Polyline2 contour;   // the snake's points, closed, about spacingPx apart
  int iterations = 0;  // steps taken, all passes
};

// image: 8-bit grey or BGR. initial: the seed contour (closed, dense or not);
// anchors: the seeds (may be empty), each pulling the snake point nearest it.
// blind: optional CV_8UC1 of the image's size, non-zero where the image shows
// nothing of the organ's boundary (an instrument over it): treated as clipped.
// Fails when the initial contour is shorter than 8 spacings, the image is empty
// or blind is of another size or type.
Result<ActiveContourResult> refineContour(const cv::Mat& image, const Polyline2& initial,
                                          const Polyline2& anchors, const ActiveContourParams& params = {},
                                          const cv::Mat& blind = cv::Mat());

}  // namespace ts::interaction
