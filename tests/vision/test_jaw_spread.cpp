// vision::measureJawSpread on drawn jaws: numbers from the drawing's geometry.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "app/vision/jaw_spread.hpp"

namespace ts::vision {
namespace {

// Tissue red; the shaft (grey, breadth kBreadth) from the strip centre at kTip towards +x,
// the jaws ahead of it (towards -x) from a hinge kHinge px ahead of the strip.
constexpr double kBreadth = 14;
constexpr double kHinge = 8;
const Eigen::Vector2d kTip(200, 120);
const Eigen::Vector2d kShaftDir(1, 0);  // towards the entry

cv::Mat tissue() { return cv::Mat(240, 320, CV_8UC3, cv::Scalar(60, 60, 170)); }

// A grey band of half-width `halfWidth` px from `from` to `to` (image px).
void band(cv::Mat& img, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double halfWidth,
          cv::Scalar colour = cv::Scalar(150, 150, 150)) {
  const Eigen::Vector2d d = (to - from).normalized(), n(-d.y(), d.x());
  std::vector<cv::Point> quad;
  for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{from + halfWidth * n, to + halfWidth * n,
                                                               to - halfWidth * n, from - halfWidth * n})
    quad.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  cv::fillConvexPoly(img, quad, colour, cv::LINE_8);
}

void shaft(cv::Mat& img) { band(img, kTip - kHinge * kShaftDir, kTip + 150 * kShaftDir, kBreadth / 2); }

// Open blades, each 5 px broad and 40 px long, at ±halfAngleDeg from the axis: beyond a
// few px from the hinge the tissue between them lies on the axis.
TEST(JawSpread, OpenBladesWithTissueOnTheAxisBetweenThemReadTheirOuterEdges) {
  cv::Mat img = tissue();
  shaft(img);
  const double half = 30 * CV_PI / 180, bladeHalfWidth = 2.5, bladeLength = 40;
  const Eigen::Vector2d hinge = kTip - kHinge * kShaftDir;
  for (double side : {-1.0, 1.0})
    band(img, hinge, hinge + bladeLength * Eigen::Vector2d(-std::cos(half), side * std::sin(half)),
         bladeHalfWidth);
  const JawSpreadParams p;
  ASSERT_LT(p.farAlong * kBreadth - kHinge,
            bladeLength * std::cos(half));  // the sections lie over the blades
  // The farthest cross-section spreads most: both blades' outer edges there.
  const double along = p.farAlong * kBreadth - kHinge;
  const double outer = along * std::tan(half) + bladeHalfWidth / std::cos(half);
  const auto s = measureJawSpread(img, kTip, kShaftDir, kBreadth, p);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 2 * outer / kBreadth, 0.12);
  EXPECT_GT(*s, 1.5);
}

// Closed jaws (one band 10 px broad) read 10/14 breadths, and stray grey pixels of tissue
// within reach beside them do not widen it.
TEST(JawSpread, ClosedJawsIgnoreStrayGreyPixelsBeside) {
  cv::Mat img = tissue();
  shaft(img);
  band(img, kTip - kHinge * kShaftDir, kTip - 45 * kShaftDir, 5);
  const JawSpreadParams p;
  for (int x = 160; x < 190; x += 3)
    img.at<cv::Vec3b>(120 + static_cast<int>(2 * kBreadth), x) = {150, 150, 150};
  const auto s = measureJawSpread(img, kTip, kShaftDir, kBreadth, p);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 10.0 / kBreadth, 0.1);
}

// Shadowed blades whose grey is broken by every other pixel tinted over the saturation cut
// (sensor noise on a dark grey) still count, each as one run.
TEST(JawSpread, NoiseBrokenDarkBladeStillCounts) {
  cv::Mat img = tissue();
  shaft(img);
  const Eigen::Vector2d hinge = kTip - kHinge * kShaftDir;
  band(img, hinge, hinge + Eigen::Vector2d(-40, -20), 2.5, cv::Scalar(45, 45, 45));
  band(img, hinge, hinge + Eigen::Vector2d(-40, 20), 2.5, cv::Scalar(45, 45, 45));
  for (int y = 0; y < img.rows; ++y)
    for (int x = (y % 2); x < img.cols; x += 2)
      if (img.at<cv::Vec3b>(y, x) == cv::Vec3b(45, 45, 45)) img.at<cv::Vec3b>(y, x) = {40, 40, 52};
  const auto s = measureJawSpread(img, kTip, kShaftDir, kBreadth);
  ASSERT_TRUE(s.has_value());
  EXPECT_GT(*s, 1.5);
}

TEST(JawSpread, DegenerateInputsGiveNothing) {
  const cv::Mat img = tissue();
  EXPECT_FALSE(measureJawSpread(cv::Mat(), kTip, kShaftDir, kBreadth).has_value());
  EXPECT_FALSE(measureJawSpread(img, kTip, kShaftDir, 0).has_value());
  EXPECT_FALSE(measureJawSpread(img, kTip, Eigen::Vector2d::Zero(), kBreadth).has_value());
  EXPECT_FALSE(measureJawSpread(img, Eigen::Vector2d(-500, -500), kShaftDir, kBreadth).has_value());
}

}  // namespace
}  // namespace ts::vision
