#include "app/calib/fov_circle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace ts::calib {
namespace {

std::optional<camera::FovCircle> kasaFit(const std::vector<cv::Point2d>& pts) {
  cv::Mat1d a(static_cast<int>(pts.size()), 3);
  cv::Mat1d rhs(static_cast<int>(pts.size()), 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int r = static_cast<int>(i);
    a(r, 0) = pts[i].x;
    a(r, 1) = pts[i].y;
    a(r, 2) = 1.0;
    rhs(r, 0) = -(pts[i].x * pts[i].x + pts[i].y * pts[i].y);
  }
  cv::Mat1d sol;
  if (!cv::solve(a, rhs, sol, cv::DECOMP_SVD)) return std::nullopt;
  const cv::Point2d c{-sol(0) / 2.0, -sol(1) / 2.0};
  const double r2 = c.x * c.x + c.y * c.y - sol(2);
  if (!(r2 > 0.0)) return std::nullopt;
  return camera::FovCircle{c.x, c.y, std::sqrt(r2)};
}

double bilinear(const cv::Mat1f& g, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0;
  const double fy = y - y0;
  const float* r0 = g.ptr<float>(y0);
  const float* r1 = g.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// Sub-pixel boundary points along rays from `guess`'s centre; `raysInside`
// counts the rays whose whole profile lies inside the image.
std::vector<cv::Point2d> edgePoints(const cv::Mat1f& g, const camera::FovCircle& guess, double minContrast,
                                    int& raysInside) {
  raysInside = 0;
  constexpr int kRays = 720;
  constexpr double kReach = 12.0;
  constexpr double kStep = 0.25;
  std::vector<cv::Point2d> pts;
  const double maxX = g.cols - 1.001;
  const double maxY = g.rows - 1.001;
  for (int k = 0; k < kRays; ++k) {
    const double th = 2.0 * std::numbers::pi * k / kRays;
    const cv::Point2d dir{std::cos(th), std::sin(th)};
    const auto at = [&](double r) { return cv::Point2d(guess.cx, guess.cy) + dir * r; };
    const cv::Point2d pIn = at(guess.radius - kReach);
    const cv::Point2d pOut = at(guess.radius + kReach);
    if (std::min({pIn.x, pOut.x, pIn.y, pOut.y}) < 0.0 || std::max(pIn.x, pOut.x) > maxX ||
        std::max(pIn.y, pOut.y) > maxY || guess.radius <= kReach)
      continue;  // this part of the circle is cut off by the image edge
    ++raysInside;
    double in = 0.0;
    double out = 0.0;
    for (int s = 0; s < 5; ++s) {
      const cv::Point2d a = at(guess.radius - kReach + s);
      const cv::Point2d b = at(guess.radius + kReach - s);
      in += bilinear(g, a.x, a.y) / 5.0;
      out += bilinear(g, b.x, b.y) / 5.0;
    }
    if (in - out < minContrast) continue;
    const double level = 0.5 * (in + out);
    // The crossing nearest the guessed radius.
    double best = -1.0;
    double prevR = guess.radius - kReach;
    cv::Point2d pp = at(prevR);
    double prevV = bilinear(g, pp.x, pp.y);
    for (double r = prevR + kStep; r <= guess.radius + kReach + 1e-9; r += kStep) {
      const cv::Point2d p = at(r);
      const double v = bilinear(g, p.x, p.y);
      if (prevV >= level && v < level) {
        const double rc = prevR + kStep * (prevV - level) / (prevV - v);
        if (best < 0.0 || std::abs(rc - guess.radius) < std::abs(best - guess.radius)) best = rc;
      }
      prevR = r;
      prevV = v;
    }
    if (best > 0.0) pts.push_back(at(best));
  }
  return pts;
}

}  // namespace

std::optional<camera::FovCircle> fitCircle(const std::vector<cv::Point2d>& pts) {
  if (pts.size() < 3) return std::nullopt;
  auto c = kasaFit(pts);
  if (!c) return std::nullopt;
  // Gauss-Newton on d_i = |p_i - c| - r.
  for (int iter = 0; iter < 20; ++iter) {
    cv::Matx33d jtj = cv::Matx33d::zeros();
    cv::Vec3d jtr(0, 0, 0);
    for (const auto& p : pts) {
      const cv::Point2d d = p - cv::Point2d(c->cx, c->cy);
      const double n = std::hypot(d.x, d.y);
      if (n < 1e-12) continue;
      const cv::Vec3d j(-d.x / n, -d.y / n, -1.0);
      const double res = n - c->radius;
      jtj += j * j.t();
      jtr += j * res;
    }
    cv::Vec3d step;
    if (!cv::solve(jtj, -jtr, step, cv::DECOMP_CHOLESKY)) break;
    c->cx += step[0];
    c->cy += step[1];
    c->radius += step[2];
    if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) < 1e-9) break;
  }
  if (!(c->radius > 0.0) || !std::isfinite(c->cx) || !std::isfinite(c->cy)) return std::nullopt;
  return c;
}

std::optional<camera::FovCircle> detectFovCircle(const cv::Mat& image) {
  if (image.empty()) return std::nullopt;
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::Mat f;
    image.convertTo(f, CV_32F);
    cv::cvtColor(f, grey, cv::COLOR_BGR2GRAY);
  } else {
    image.convertTo(grey, CV_32F);
  }
  const cv::Mat1f g = grey;
  const int w = g.cols;
  const int h = g.rows;

  cv::Mat blurred;
  cv::GaussianBlur(g, blurred, cv::Size(5, 5), 0.0);
  double lo = 0.0;
  double hi = 0.0;
  cv::minMaxLoc(blurred, &lo, &hi);
  if (hi - lo < 1e-6) return std::nullopt;
  cv::Mat u8;
  blurred.convertTo(u8, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
  cv::Mat mask;
  cv::threshold(u8, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);

  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  if (best == 0 || stats.at<int>(best, cv::CC_STAT_AREA) < w * h / 20) return std::nullopt;
  const int bx = stats.at<int>(best, cv::CC_STAT_LEFT);
  const int by = stats.at<int>(best, cv::CC_STAT_TOP);
  const int bw = stats.at<int>(best, cv::CC_STAT_WIDTH);
  const int bh = stats.at<int>(best, cv::CC_STAT_HEIGHT);
  if (bx == 0 && by == 0 && bx + bw == w && by + bh == h) return std::nullopt;  // rectangular camera

  const cv::Mat region = labels == best;
  // Border darker than the disc by a clear margin.
  const double inside = cv::mean(g, region)[0];
  const double outside = cv::mean(g, ~region)[0];
  const double contrast = inside - outside;
  if (contrast < 20.0) return std::nullopt;

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return std::nullopt;
  const auto& outer = *std::max_element(contours.begin(), contours.end(),
                                        [](const auto& a, const auto& b) { return a.size() < b.size(); });
  std::vector<cv::Point2d> rough;
  for (const auto& p : outer)
    if (p.x > 1 && p.y > 1 && p.x < w - 2 && p.y < h - 2) rough.emplace_back(p.x, p.y);
  if (rough.size() < 20) return std::nullopt;
  auto circle = fitCircle(rough);
  if (!circle) return std::nullopt;

  for (int pass = 0; pass < 3; ++pass) {
    int raysInside = 0;
    std::vector<cv::Point2d> pts = edgePoints(g, *circle, 0.5 * contrast, raysInside);
    if (pts.size() < 72) return std::nullopt;  // under 36° of visible boundary
    // Where the circle is inside the image, most rays must cross its edge: a
    // dark border of another shape (a letterbox) crosses the fitted circle only here and there.
    if (pts.size() * 4 < static_cast<std::size_t>(raysInside) * 3) return std::nullopt;
    auto fit = fitCircle(pts);
    if (!fit) return std::nullopt;
    // Drop points off the circle (a dark dot or square next to the border) and refit.
    std::vector<double> res;
    res.reserve(pts.size());
    for (const auto& p : pts) res.push_back(std::abs(std::hypot(p.x - fit->cx, p.y - fit->cy) - fit->radius));
    std::vector<double> sorted = res;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                     sorted.end());
    const double cut = std::max(0.5, 4.0 * sorted[sorted.size() / 2]);
    std::vector<cv::Point2d> kept;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (res[i] <= cut) kept.push_back(pts[i]);
    if (kept.size() * 2 < pts.size()) return std::nullopt;  // most crossings off the circle
    auto refit = fitCircle(kept);
    if (!refit) return std::nullopt;
    circle = refit;
  }
  return circle;
}

}  // namespace ts::calib
