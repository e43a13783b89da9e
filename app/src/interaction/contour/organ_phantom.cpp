#include "app/interaction/organ_phantom.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace ts::interaction {

double OrganShape::radiusAt(double theta) const {
  double f = 1.0;
  for (std::size_t i = 0; i < amplitude.size(); ++i)
    f += amplitude[i] * std::cos((firstHarmonic + static_cast<int>(i)) * theta + phase[i]);
  return radius * f;
}

Eigen::Vector2d OrganShape::pointAt(double theta) const {
  return centre + radiusAt(theta) * Eigen::Vector2d(std::cos(theta), std::sin(theta));
}

Polyline2 OrganShape::boundary(int n) const {
  Polyline2 out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out.push_back(pointAt(2 * std::numbers::pi * i / n));
  return out;
}

cv::Mat OrganShape::mask(cv::Size size) const {
  cv::Mat m(size, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y) {
    auto* row = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < size.width; ++x) {
      const double dx = x - centre.x(), dy = y - centre.y();
      if (std::hypot(dx, dy) < radiusAt(std::atan2(dy, dx))) row[x] = 255;
    }
  }
  return m;
}

OrganShape randomOrganShape(double areaPx, const OrganPhantomParams& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  OrganShape s;
  s.firstHarmonic = p.firstHarmonic;
  double sumSq = 0;
  for (int k = p.firstHarmonic; k <= p.lastHarmonic; ++k) {
    s.amplitude.push_back(unit(rng) * p.harmonicAmplitude / k);
    s.phase.push_back(unit(rng) * 2 * std::numbers::pi);
    sumSq += s.amplitude.back() * s.amplitude.back();
  }
  s.radius = std::sqrt(areaPx / (std::numbers::pi * (1 + 0.5 * sumSq)));
  const double a = unit(rng) * 2 * std::numbers::pi, r = unit(rng) * p.centreJitterPx;
  s.centre = Eigen::Vector2d((p.imageSize.width - 1) / 2.0, (p.imageSize.height - 1) / 2.0) +
             r * Eigen::Vector2d(std::cos(a), std::sin(a));
  return s;
}

Polyline2 placeSeeds(const OrganShape& shape, int n, double sigmaPx, std::mt19937& rng) {
  const Polyline2 b = shape.boundary();
  std::vector<double> cum(b.size() + 1, 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) cum[i + 1] = cum[i] + (b[(i + 1) % b.size()] - b[i]).norm();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> error(0.0, sigmaPx);
  const double start = unit(rng) * cum.back() / n;
  Polyline2 seeds;
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double s = start + cum.back() * k / n;
    while (cum[seg + 1] <= s) ++seg;
    const double f = (s - cum[seg]) / (cum[seg + 1] - cum[seg]);
    const Eigen::Vector2d onBoundary = b[seg] + f * (b[(seg + 1) % b.size()] - b[seg]);
    seeds.push_back(onBoundary + Eigen::Vector2d(error(rng), error(rng)));
  }
  return seeds;
}

cv::Mat renderOrganFrame(const OrganShape& shape, const OrganPhantomParams& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const cv::Size size = p.imageSize;
  cv::Mat inside;
  shape.mask(size).convertTo(inside, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(inside, inside, cv::Size(0, 0), p.edgeBlurSigmaPx);
  const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
  const double background = 110 + 20 * unit(rng);
  // Low-frequency shading: two random plane waves across the frame.
  const double w1 = 2 * std::numbers::pi / (300 + 300 * unit(rng)),
               w2 = 2 * std::numbers::pi / (300 + 300 * unit(rng));
  const double a1 = unit(rng) * 2 * std::numbers::pi, a2 = unit(rng) * 2 * std::numbers::pi;
  const double ph1 = unit(rng) * 2 * std::numbers::pi, ph2 = unit(rng) * 2 * std::numbers::pi;
  cv::Mat grey(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    auto* row = grey.ptr<float>(y);
    const auto* in = inside.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const double shade = p.shadingAmplitude * 0.5 *
                           (std::cos(w1 * (x * std::cos(a1) + y * std::sin(a1)) + ph1) +
                            std::cos(w2 * (x * std::cos(a2) + y * std::sin(a2)) + ph2));
      row[x] = static_cast<float>(background + shade + sign * p.contrast * in[x]);
    }
  }
  cv::Mat noise(size, CV_32F);
  cv::RNG noiseRng(rng());
  noiseRng.fill(noise, cv::RNG::NORMAL, 0.0, p.noiseSigma);
  grey += noise;
  // Specular spots on the organ, some straddling its boundary (§3.3.4).
  for (int h = 0; h < p.highlights; ++h) {
    const double theta = unit(rng) * 2 * std::numbers::pi;
    const double along = 0.5 + 0.55 * unit(rng);  // fraction of the boundary radius
    const Eigen::Vector2d c =
        shape.centre + along * shape.radiusAt(theta) * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    const double s = p.highlightRadiusPx * (0.5 + unit(rng)) / 2.0;
    const int r = static_cast<int>(std::ceil(4 * s));
    for (int y = std::max(0, static_cast<int>(c.y()) - r);
         y <= std::min(size.height - 1, static_cast<int>(c.y()) + r); ++y)
      for (int x = std::max(0, static_cast<int>(c.x()) - r);
           x <= std::min(size.width - 1, static_cast<int>(c.x()) + r); ++x) {
        const double d2 = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
        grey.at<float>(y, x) += static_cast<float>(400.0 * std::exp(-d2 / (2 * s * s)));
      }
  }
  cv::Mat grey8, bgr;
  grey.convertTo(grey8, CV_8U);  // saturates: the spots clip at 255
  cv::cvtColor(grey8, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace ts::interaction
