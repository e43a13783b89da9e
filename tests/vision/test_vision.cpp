// tools.toml parsing, blob features on known shapes, the fused detector
// against the plain OpenCV pipeline.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "analytic_endoscope.hpp"
#include "app/camera/camera_model.hpp"
#include "app/vision/blob_detector.hpp"
#include "app/vision/tool_spec.hpp"

namespace tv = ts::vision;

namespace {

constexpr const char* kGood = R"(
[[tool]]
name = "grasper"
role = "grasper"
hue = [200, 250]
min_saturation = 0.5
min_value = 0.12
diameter_mm = 5.0
marker_width_mm = 2.0

[[tool]]
name = "scissors"
role = "scissors"
hue = [350, 20]
min_saturation = 0.6
min_value = 0.1
diameter_mm = 5
marker_width_mm = 2
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

void expectError(const std::string& text, const std::vector<std::string>& parts) {
  auto r = tv::parseToolSpecs(text, "tools.toml");
  ASSERT_FALSE(r.ok());
  for (const auto& part : parts) EXPECT_NE(r.message().find(part), std::string::npos) << r.message();
}

}  // namespace

TEST(ToolsToml, ParsesIssueExample) {
  auto r = tv::parseToolSpecs(kGood, "tools.toml");
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].name, "grasper");
  EXPECT_EQ((*r)[0].role, tv::ToolRole::Grasper);
  EXPECT_DOUBLE_EQ((*r)[0].hueLoDeg, 200);
  EXPECT_DOUBLE_EQ((*r)[1].hueLoDeg, 350);
  EXPECT_DOUBLE_EQ((*r)[1].diameterMm, 5.0);
  // Wrapping hue range.
  EXPECT_TRUE((*r)[1].acceptsColour(20, 20, 230));   // red, hue 0
  EXPECT_FALSE((*r)[1].acceptsColour(20, 230, 20));  // green
  EXPECT_TRUE((*r)[0].acceptsColour(230, 90, 20));   // blue, ~215 deg
}

// The whole message, as docs/TRACKING.md gives it: numbers as written in the file.
TEST(ToolsToml, ErrorMessagesAreExact) {
  auto message = [](const std::string& text) { return tv::parseToolSpecs(text, "tools.toml").message(); };
  EXPECT_EQ(message(replace(kGood, "min_saturation = 0.5", "min_saturation = 1.6")),
            "tools.toml: tool 'grasper': min_saturation: value 1.6 out of range [0, 1]");
  EXPECT_EQ(message(replace(kGood, "diameter_mm = 5.0", "diameter_mm = 0.25")),
            "tools.toml: tool 'grasper': diameter_mm: value 0.25 out of range [0.5, 50]");
  EXPECT_EQ(message(replace(kGood, "hue = [200, 250]", "hue = [200, 400.5]")),
            "tools.toml: tool 'grasper': hue: value 400.5 out of range [0, 360]");
  EXPECT_EQ(message(replace(kGood, "min_value = 0.12", "min_value = \"dim\"")),
            "tools.toml: tool 'grasper': min_value: expected a number");
  EXPECT_EQ(message(replace(kGood, "marker_width_mm = 2.0\n", "")),
            "tools.toml: tool 'grasper': marker_width_mm: missing");
  EXPECT_EQ(message(replace(kGood, "min_value = 0.12", "min_value = 0.12\ncolour = 3")),
            "tools.toml: tool 'grasper': colour: unknown key");
  EXPECT_EQ(message(replace(kGood, "name = \"grasper\"", "name = \"\"")),
            "tools.toml: tool '#1': name: expected a non-empty string");
}

TEST(ToolsToml, ErrorsNameFileToolAndKey) {
  expectError(replace(kGood, "min_value = 0.12", "min_value = 0.12\ncolour = 3"),
              {"tools.toml", "grasper", "colour", "unknown"});
  expectError(replace(kGood, "diameter_mm = 5.0\n", ""), {"tools.toml", "grasper", "diameter_mm", "missing"});
  expectError(replace(kGood, "min_saturation = 0.6", "min_saturation = 1.6"),
              {"tools.toml", "scissors", "min_saturation", "range"});
  expectError(replace(kGood, "hue = [200, 250]", "hue = [200, 400]"), {"grasper", "hue", "range"});
  expectError(replace(kGood, "hue = [200, 250]", "hue = 200"), {"grasper", "hue"});
  expectError(replace(kGood, "role = \"scissors\"", "role = \"knife\""), {"scissors", "role"});
  expectError(replace(kGood, "name = \"scissors\"", "name = \"grasper\""), {"grasper", "duplicate"});
  expectError("[[tool]]\nname = \"x\"\nrole = \"grasper\n", {"tools.toml"});
  expectError(std::string(kGood) + "\nextra = 1\n", {"tools.toml", "extra"});
}

TEST(BlobFeatures, RotatedRectangleAndDisc) {
  cv::Mat mask = cv::Mat::zeros(200, 200, CV_8U);
  cv::rectangle(mask, cv::Rect(30, 40, 60, 20), 255, cv::FILLED);  // 60 x 20 px
  tv::Blob rect;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<std::uint8_t>(y, x)) rect.pixels.emplace_back(x, y);
  tv::computeBlobFeatures(rect);
  EXPECT_EQ(rect.area, 1200);
  EXPECT_NEAR(rect.centroid.x, 59.5, 1e-9);
  EXPECT_NEAR(rect.centroid.y, 49.5, 1e-9);
  EXPECT_EQ(rect.bbox, cv::Rect(30, 40, 60, 20));
  EXPECT_NEAR(rect.length, 60, 1e-3);
  EXPECT_NEAR(rect.breadth, 20, 1e-3);
  EXPECT_NEAR(std::fmod(rect.angleDeg + 1.0, 180.0), 1.0, 1e-3);
  EXPECT_NEAR(rect.feretMax, std::hypot(60, 20), 1e-3);
  EXPECT_NEAR(rect.feretMin, 20, 1e-3);
  EXPECT_NEAR(rect.elongation, 3, 1e-3);
  EXPECT_NEAR(rect.perimeter, 2 * (59 + 19), 1e-6);

  // A 30 deg rotated 80 x 16 bar.
  cv::Mat bar = cv::Mat::zeros(200, 200, CV_8U);
  cv::Point2f pts[4];
  cv::RotatedRect(cv::Point2f(100, 100), cv::Size2f(80, 16), 30).points(pts);
  std::vector<cv::Point> poly;
  for (auto& p : pts) poly.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::fillConvexPoly(bar, poly, 255);
  tv::Blob b;
  for (int y = 0; y < bar.rows; ++y)
    for (int x = 0; x < bar.cols; ++x)
      if (bar.at<std::uint8_t>(y, x)) b.pixels.emplace_back(x, y);
  tv::computeBlobFeatures(b);
  EXPECT_NEAR(b.angleDeg, 30, 1.5);
  // Pixel squares: the raster's boundary pixels add about |cos|+|sin| = 1.37 px.
  EXPECT_NEAR(b.length, 81.4, 1.5);
  EXPECT_NEAR(b.breadth, 17.4, 1.5);
  EXPECT_NEAR(b.centroid.x, 100, 0.6);
  EXPECT_NEAR(b.centroid.y, 100, 0.6);

  cv::Mat disc = cv::Mat::zeros(200, 200, CV_8U);
  cv::circle(disc, cv::Point(100, 100), 40, 255, cv::FILLED);
  tv::Blob d;
  for (int y = 0; y < disc.rows; ++y)
    for (int x = 0; x < disc.cols; ++x)
      if (disc.at<std::uint8_t>(y, x)) d.pixels.emplace_back(x, y);
  tv::computeBlobFeatures(d);
  EXPECT_NEAR(d.area, CV_PI * 40 * 40, 0.01 * d.area);
  EXPECT_NEAR(d.elongation, 1.0, 0.03);
  EXPECT_NEAR(d.feretMax, 81, 1.5);
  EXPECT_NEAR(d.feretMin, 81, 1.5);
  EXPECT_GT(d.compactness, 1.0);
  EXPECT_LT(d.compactness, 1.15);  // digital disc, contour through pixel centres
}

namespace {

// The plain OpenCV pipeline the benchmark compares against.
std::vector<cv::Point2d> opencvCentroids(const cv::Mat& bgr, const tv::ToolSpec& s, int minArea) {
  cv::Mat hsv, mask;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV_FULL);
  const double k = 255.0 / 360.0;
  cv::inRange(
      hsv,
      cv::Scalar(std::ceil(s.hueLoDeg * k), std::ceil(s.minSaturation * 255), std::ceil(s.minValue * 255)),
      cv::Scalar(std::floor(s.hueHiDeg * k), 255, 255), mask);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, cents;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8);
  std::vector<cv::Point2d> out;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= minArea)
      out.emplace_back(cents.at<double>(i, 0), cents.at<double>(i, 1));
  return out;
}

}  // namespace

TEST(BlobDetector, SameBlobsAsOpenCvPipeline) {
  tv::ToolSpec spec;
  spec.name = "grasper";
  spec.hueLoDeg = 200;
  spec.hueHiDeg = 250;
  tv::ToolSpec green = spec;
  green.name = "scissors";
  green.hueLoDeg = 90;
  green.hueHiDeg = 150;
  tv::ColourClassifier cls({spec, green});
  // The LUT with exact fallback is the exact test.
  cv::RNG rng(5);
  for (int i = 0; i < 200000; ++i) {
    const int b = rng.uniform(0, 256), g = rng.uniform(0, 256), r = rng.uniform(0, 256);
    ASSERT_EQ(cls.classify(static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g),
                           static_cast<std::uint8_t>(r)),
              cls.exact(b, g, r));
  }
  for (int frame = 0; frame < 3; ++frame) {
    tv::testing::AnalyticScene sc;
    sc.camera.fov = ts::camera::FovCircle{319.5, 239.5, 236};
    sc.seed = 40u + static_cast<std::uint32_t>(frame);
    tv::testing::AnalyticTool a;
    a.tip = {-8.0 + 8 * frame, 4, 55};
    a.towardsEntry = {-1, -0.5, -0.6};
    tv::testing::AnalyticTool b;
    b.tip = {10, -6, 70};
    b.towardsEntry = {1, -0.4, -0.5};
    b.markerBgr = {0.2, 0.85, 0.25};
    sc.tools = {a, b};
    const cv::Mat img = tv::testing::renderAnalytic(sc);
    tv::BlobDetector det(cls, *sc.camera.fov, {12, false});
    std::vector<tv::Blob> blobs;
    det.detect(img, cv::Rect(0, 0, img.cols, img.rows), 1, blobs);
    const auto ref = opencvCentroids(img, spec, 12);
    ASSERT_EQ(blobs.size(), ref.size());
    ASSERT_GE(blobs.size(), 1u);
    for (const auto& c : ref) {
      double best = 1e9;
      for (const auto& bl : blobs)
        best = std::min(best, std::hypot(bl.centroid.x - c.x, bl.centroid.y - c.y));
      EXPECT_LT(best, 0.5);
    }
  }
}

TEST(CameraModel, DistortionRoundTrip) {
  ts::camera::CameraModel c;
  c.distortion = {-0.28, 0.08, 0.001, -0.0005, 0.0};
  for (double x = 0; x < 640; x += 80) {
    for (double y = 0; y < 480; y += 80) {
      const Eigen::Vector2d xn = c.pixelToNormalized({x, y});
      const Eigen::Vector2d back = c.project(Eigen::Vector3d(xn.x(), xn.y(), 1.0));
      EXPECT_NEAR(back.x(), x, 1e-6);
      EXPECT_NEAR(back.y(), y, 1e-6);
    }
  }
}
