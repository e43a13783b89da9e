#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "app/interaction/contour_metrics.hpp"

namespace ts::interaction {

TEST(ContourMetrics, PixelCentresInsideTheContourAreCounted) {
  // Square from (1.5, 2.5) to (11.5, 7.5): centres x = 2..11, y = 3..7 → 10 × 5.
  const Polyline2 square{{1.5, 2.5}, {11.5, 2.5}, {11.5, 7.5}, {1.5, 7.5}};
  const cv::Mat m = rasterizeContour(square, cv::Size(20, 10));
  EXPECT_EQ(cv::countNonZero(m), 50);
  EXPECT_EQ(m.at<std::uint8_t>(3, 2), 255);
  EXPECT_EQ(m.at<std::uint8_t>(2, 2), 0);
  EXPECT_EQ(m.at<std::uint8_t>(7, 11), 255);
  EXPECT_EQ(m.at<std::uint8_t>(7, 12), 0);
  EXPECT_DOUBLE_EQ(polygonArea(square), 50.0);
}

TEST(ContourMetrics, CountOfADiskIsItsLatticePointCount) {
  const double cx = 100.3, cy = 80.7, r = 60;
  Polyline2 circle;
  for (int i = 0; i < 4000; ++i) {
    const double a = 2 * std::numbers::pi * i / 4000;
    circle.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  int lattice = 0;  // pixel centres strictly inside the true circle
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 200; ++x) lattice += (x - cx) * (x - cx) + (y - cy) * (y - cy) < r * r ? 1 : 0;
  const double count = cv::countNonZero(rasterizeContour(circle, cv::Size(200, 160)));
  EXPECT_NEAR(count, lattice, 2);
  // cv::fillPoly (which also paints the outline) counts about half the perimeter more.
  std::vector<cv::Point> pts;
  for (const Eigen::Vector2d& p : circle)
    pts.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  cv::Mat filled(160, 200, CV_8UC1, cv::Scalar(0));
  cv::fillPoly(filled, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255));
  EXPECT_GT(cv::countNonZero(filled) - count, 0.3 * std::numbers::pi * r);
}

TEST(ContourMetrics, PlanarAreaOfATiltedSquareInMillimetres) {
  // A 10 mm square in the plane z = 50 + y (tilted 45°): its true area is 100 mm².
  const double s = 10 / std::sqrt(2.0);
  const Polyline3 square{{0, 0, 50}, {10, 0, 50}, {10, s, 50 + s}, {0, s, 50 + s}};
  EXPECT_NEAR(planarArea(square, square), 100.0, 1e-9);
}

TEST(ContourMetrics, IdenticalMasksCompareAsPerfect) {
  cv::Mat a(50, 50, CV_8UC1, cv::Scalar(0));
  cv::rectangle(a, cv::Rect(10, 10, 20, 20), cv::Scalar(255), cv::FILLED);
  const RegionComparison c = compareRegions(a, a);
  EXPECT_EQ(c.areaPx, 400);
  EXPECT_DOUBLE_EQ(c.iou, 1.0);
  EXPECT_DOUBLE_EQ(c.dice, 1.0);
  EXPECT_DOUBLE_EQ(c.meanDistancePx, 0.0);
  EXPECT_DOUBLE_EQ(c.hausdorffPx, 0.0);
}

TEST(ContourMetrics, ShiftedSquare) {
  cv::Mat a(60, 60, CV_8UC1, cv::Scalar(0)), b = a.clone();
  cv::rectangle(a, cv::Rect(10, 10, 20, 20), cv::Scalar(255), cv::FILLED);
  cv::rectangle(b, cv::Rect(13, 10, 20, 20), cv::Scalar(255), cv::FILLED);
  const RegionComparison c = compareRegions(a, b);
  EXPECT_DOUBLE_EQ(c.iou, 340.0 / 460.0);  // overlap 17×20, union 23×20
  EXPECT_DOUBLE_EQ(c.dice, 2 * 340.0 / 800.0);
  EXPECT_DOUBLE_EQ(c.areaErrorPct, 0.0);  // the area hides the shift (§5.3.2)
  EXPECT_NEAR(c.hausdorffPx, 3.0, 1e-4);
  EXPECT_GT(c.meanDistancePx, 0.5);
  EXPECT_LT(c.meanDistancePx, 3.0);
}

}  // namespace ts::interaction
