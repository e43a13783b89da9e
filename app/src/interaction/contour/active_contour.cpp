#include "app/interaction/active_contour.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace ts::interaction {

namespace {

constexpr int kMinSnakePoints = 8;

// Resamples a closed polyline to n points evenly spaced in arc length.
Polyline2 resampleClosed(const Polyline2& in, int n) {
  const std::size_t m = in.size();
  std::vector<double> cum(m + 1, 0.0);
  for (std::size_t i = 0; i < m; ++i) cum[i + 1] = cum[i] + (in[(i + 1) % m] - in[i]).norm();
  Polyline2 out;
  out.reserve(static_cast<std::size_t>(n));
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double s = cum[m] * k / n;
    while (seg + 1 < m && cum[seg + 1] <= s) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double f = len > 0 ? (s - cum[seg]) / len : 0.0;
    out.push_back(in[seg] + f * (in[(seg + 1) % m] - in[seg]));
  }
  return out;
}

double bilinear(const cv::Mat& f, double x, double y) {
  x = std::clamp(x, 0.0, f.cols - 1.001);
  y = std::clamp(y, 0.0, f.rows - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double ax = x - x0, ay = y - y0;
  const float* r0 = f.ptr<float>(y0);
  const float* r1 = f.ptr<float>(y0 + 1);
  return (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) + ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
}

struct ForceField {
  cv::Mat fx, fy;  // CV_32F, ROI coordinates
};

// F = σ ∇(E / max E), E = |∇(G_σ ∗ I)|², zero near clipped pixels.
ForceField edgeForce(const cv::Mat& grey, const cv::Mat& clipped, double sigma, double clipMarginSigmas) {
  cv::Mat blurred, gx, gy, edge;
  cv::GaussianBlur(grey, blurred, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  cv::Sobel(blurred, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  cv::Sobel(blurred, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  edge = gx.mul(gx) + gy.mul(gy);
  cv::Mat blind;
  const int radius = static_cast<int>(std::ceil(clipMarginSigmas * sigma));
  cv::dilate(clipped, blind,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
  double maxEdge = 0;
  cv::minMaxLoc(edge, nullptr, &maxEdge, nullptr, nullptr, ~blind);
  if (maxEdge > 0) edge *= 1.0 / maxEdge;
  ForceField f;
  cv::Sobel(edge, f.fx, CV_32F, 1, 0, 3, sigma / 8.0, 0, cv::BORDER_REPLICATE);
  cv::Sobel(edge, f.fy, CV_32F, 0, 1, 3, sigma / 8.0, 0, cv::BORDER_REPLICATE);
  f.fx.setTo(0, blind);
  f.fy.setTo(0, blind);
  return f;
}

Eigen::SparseMatrix<double> internalMatrix(int n, const ActiveContourParams& p,
                                           const std::vector<double>& w) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(5 * n));
  const double far = p.beta, near = -p.alpha - 4 * p.beta, diag = 2 * p.alpha + 6 * p.beta + p.gamma;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, (i + n - 2) % n, far);
    t.emplace_back(i, (i + n - 1) % n, near);
    t.emplace_back(i, i, diag + w[static_cast<std::size_t>(i)]);
    t.emplace_back(i, (i + 1) % n, near);
    t.emplace_back(i, (i + 2) % n, far);
  }
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace

Result<ActiveContourResult> refineContour(const cv::Mat& image, const Polyline2& initial,
                                          const Polyline2& anchors, const ActiveContourParams& p,
                                          const cv::Mat& blind) {
  if (image.empty()) return makeError("active contour: empty image");
  double length = 0;
  for (std::size_t i = 0; i < initial.size(); ++i)
    length += (initial[(i + 1) % initial.size()] - initial[i]).norm();
  const int n = static_cast<int>(std::lround(length / p.spacingPx));
  if (initial.size() < 3 || n < kMinSnakePoints)
    return makeError("active contour: the initial contour is shorter than " +
                     std::to_string(kMinSnakePoints) + " point spacings");

  // Region of interest: the contour's box plus the margin, inside the image.
  Eigen::Vector2d lo = initial.front(), hi = initial.front();
  for (const Eigen::Vector2d& q : initial) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const cv::Rect whole(0, 0, image.cols, image.rows);
  const int x0 = static_cast<int>(std::floor(lo.x() - p.roiMarginPx)),
            y0 = static_cast<int>(std::floor(lo.y() - p.roiMarginPx));
  const int x1 = static_cast<int>(std::ceil(hi.x() + p.roiMarginPx)),
            y1 = static_cast<int>(std::ceil(hi.y() + p.roiMarginPx));
  const cv::Rect roi = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) & whole;
  if (roi.area() == 0) return makeError("active contour: the contour lies outside the image");
  cv::Mat grey8;
  if (image.channels() == 3)
    cv::cvtColor(image(roi), grey8, cv::COLOR_BGR2GRAY);
  else
    image(roi).copyTo(grey8);
  cv::Mat grey;
  grey8.convertTo(grey, CV_32F);
  cv::Mat clipped = grey >= p.clipLevel;
  if (!blind.empty()) {
    if (blind.size() != image.size() || blind.type() != CV_8UC1)
      return makeError("active contour: the blind mask is not an 8-bit mask of the image's size");
    clipped |= blind(roi) != 0;
  }

  Polyline2 v = resampleClosed(initial, n);
  const Eigen::Vector2d origin(roi.x, roi.y);
  for (Eigen::Vector2d& q : v) q -= origin;
  std::vector<double> weight(static_cast<std::size_t>(n), 0.0);
  Eigen::MatrixX2d target = Eigen::MatrixX2d::Zero(n, 2);
  for (const Eigen::Vector2d& s : anchors) {
    int best = 0;
    for (int i = 1; i < n; ++i)
      if ((v[static_cast<std::size_t>(i)] - (s - origin)).squaredNorm() <
          (v[static_cast<std::size_t>(best)] - (s - origin)).squaredNorm())
        best = i;
    weight[static_cast<std::size_t>(best)] += p.anchorWeight;
    target.row(best) += p.anchorWeight * (s - origin).transpose();
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(internalMatrix(n, p, weight));
  if (solver.info() != Eigen::Success)
    return makeError("active contour: the internal-energy matrix is singular");

  ActiveContourResult result;
  Eigen::MatrixX2d x(n, 2), rhs(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) = v[static_cast<std::size_t>(i)].transpose();
  double signedTwice = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    signedTwice += x(i, 0) * x(j, 1) - x(j, 0) * x(i, 1);
  }
  // Outward normal of the tangent d: (d.y, −d.x) when the shoelace sum is
  // positive (counter-clockwise in x-y coordinates), the opposite otherwise.
  const double outward = signedTwice > 0 ? -1.0 : 1.0;
  for (const double sigma : p.sigmas) {
    const ForceField f = edgeForce(grey, clipped, sigma, p.clipMarginSigmas);
    for (int it = 0; it < p.maxIterationsPerPass; ++it) {
      for (int i = 0; i < n; ++i) {
        const double px = x(i, 0), py = x(i, 1);
        const Eigen::Vector2d d = x.row((i + 1) % n).transpose() - x.row((i + n - 1) % n).transpose();
        const Eigen::Vector2d normal = outward * Eigen::Vector2d(-d.y(), d.x()).normalized();
        rhs(i, 0) = p.gamma * px + p.kappa * bilinear(f.fx, px, py) + p.balloon * normal.x();
        rhs(i, 1) = p.gamma * py + p.kappa * bilinear(f.fy, px, py) + p.balloon * normal.y();
      }
      rhs += target;
      const Eigen::MatrixX2d next = solver.solve(rhs);
      const double motion = (next - x).rowwise().norm().mean();
      x = next;
      ++result.iterations;
      if (motion < p.convergedPx) break;
    }
  }
  result.contour.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) result.contour.emplace_back(x(i, 0) + origin.x(), x(i, 1) + origin.y());
  return result;
}

}  // namespace ts::interaction
