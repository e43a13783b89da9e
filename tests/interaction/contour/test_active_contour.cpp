#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "app/interaction/active_contour.hpp"

namespace ts::interaction {

namespace {

constexpr double kTrueRadius = 60;
const Eigen::Vector2d kCentre(320.25, 240.5);

// A bright disk on a darker background; each pixel's value is its covered
// fraction (4×4 supersampling of the exact circle), plus Gaussian noise.
cv::Mat diskFrame(double noiseSigma) {
  constexpr int kSub = 4;
  constexpr double kBackground = 90, kContrast = 50;
  cv::Mat img(480, 640, CV_32F, cv::Scalar(kBackground));
  for (int y = 150; y < 330; ++y)
    for (int x = 230; x < 410; ++x) {
      int covered = 0;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const double dx = x + (sx + 0.5) / kSub - 0.5 - kCentre.x(),
                       dy = y + (sy + 0.5) / kSub - 0.5 - kCentre.y();
          covered += dx * dx + dy * dy < kTrueRadius * kTrueRadius ? 1 : 0;
        }
      img.at<float>(y, x) += static_cast<float>(kContrast * covered / (kSub * kSub));
    }
  cv::Mat noise(img.size(), CV_32F);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0, noiseSigma);
  cv::Mat out;
  cv::Mat(img + noise).convertTo(out, CV_8U);
  return out;
}

Polyline2 circle(double r, int n = 400, Eigen::Vector2d offset = {0, 0}) {
  Polyline2 p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.push_back(kCentre + offset + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

double meanRadiusError(const Polyline2& c) {
  double e = 0;
  for (const Eigen::Vector2d& p : c) e += std::abs((p - kCentre).norm() - kTrueRadius);
  return e / static_cast<double>(c.size());
}

}  // namespace

TEST(ActiveContour, ContourStartedThreePixelsOutsideFindsTheEdge) {
  const auto r = refineContour(diskFrame(6), circle(kTrueRadius + 3), {});
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_GT(meanRadiusError(circle(kTrueRadius + 3)), 2.9);
  EXPECT_LT(meanRadiusError(r->contour), 0.4);
  EXPECT_GT(r->iterations, 0);
}

TEST(ActiveContour, OffCentreStartInsideConverges) {
  const auto r = refineContour(diskFrame(6), circle(kTrueRadius - 2, 400, {2, -2}), {});
  ASSERT_TRUE(r.ok());
  EXPECT_LT(meanRadiusError(r->contour), 0.4);
}

TEST(ActiveContour, ClippedHighlightOnTheBoundaryDoesNotPullTheSnake) {
  cv::Mat img = diskFrame(6);
  // A saturated spot centred on the boundary at the right-hand side.
  cv::circle(img, cv::Point(380, 240), 7, cv::Scalar(255), cv::FILLED);
  const auto with = refineContour(img, circle(kTrueRadius + 2), {});
  ASSERT_TRUE(with.ok());
  double worst = 0;
  for (const Eigen::Vector2d& p : with->contour)
    worst = std::max(worst, std::abs((p - kCentre).norm() - kTrueRadius));
  EXPECT_LT(worst, 2.0);
  // Without the clipped-pixel mask the spot's own edges capture the contour.
  ActiveContourParams blind;
  blind.clipLevel = 256;
  const auto without = refineContour(img, circle(kTrueRadius + 2), {}, blind);
  ASSERT_TRUE(without.ok());
  double worstBlind = 0;
  for (const Eigen::Vector2d& p : without->contour)
    worstBlind = std::max(worstBlind, std::abs((p - kCentre).norm() - kTrueRadius));
  EXPECT_GT(worstBlind, worst);
}

TEST(ActiveContour, RefusesAContourShorterThanEightSpacings) {
  const auto r = refineContour(diskFrame(0), {{10, 10}, {12, 10}, {11, 12}}, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "active contour: the initial contour is shorter than 8 point spacings");
  const auto empty = refineContour(cv::Mat(), circle(30), {});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.message(), "active contour: empty image");
}

}  // namespace ts::interaction
