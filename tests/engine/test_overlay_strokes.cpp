// Straight strokes as wide lines and circle markers as analytic rings: their
// coverage against the distance formula, and wide lines against the same strokes
// drawn as two triangles each (a context without wide lines).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "engine_pinhole.hpp"
#include "vulkan_fixture.hpp"

namespace {

using ts::gfx::FrameContent;
using ts::gfx::Intrinsics;

Intrinsics camera320() { return ts::testing::centredPinhole(320, 240, 250); }

cv::Mat draw(ts::gfx::Context& ctx, const FrameContent& content) {
  const Intrinsics k = camera320();
  auto target = ts::gfx::OffscreenTarget::create(ctx, {320, 240});
  EXPECT_TRUE(target.ok()) << target.message();
  auto renderer = ts::gfx::Renderer::create(ctx, **target, k);
  EXPECT_TRUE(renderer.ok()) << renderer.message();
  FrameContent f = content;
  auto img = (*renderer)->renderAndRead(f);
  EXPECT_TRUE(img.ok()) << img.message();
  return img.ok() ? *img : cv::Mat();
}

// Coverage of a stroke of half width hw at distance d from its edge's centre line (the ramp of
// overlay.frag): 1 inside, 0.5 on the edge, 0 half a pixel beyond.
double ramp(double hw, double d) { return std::clamp(hw - std::abs(d) + 0.5, 0.0, 1.0); }

class OverlayStrokes : public ts::testing::VulkanTest {};

TEST_F(OverlayStrokes, LavapipeDrawsStraightStrokesAsWideLines) { EXPECT_TRUE(ctx().wideLines()); }

TEST_F(OverlayStrokes, DiagonalLineCoverageIsTheDistanceRamp) {
  FrameContent f;
  f.overlay.setCamera(camera320());
  const glm::dvec2 a(60.0, 40.0), b(60.0 + 3.0 * 30, 40.0 + 4.0 * 30);  // direction (0.6, 0.8)
  f.overlay.polyline(std::vector<glm::dvec2>{a, b}, false, 3.0f, glm::vec4(1));
  const cv::Mat img = draw(ctx(), f);
  ASSERT_FALSE(img.empty());
  const glm::dvec2 d(0.6, 0.8), n(-0.8, 0.6), mid = 0.5 * (a + b);
  int checked = 0;
  for (int y = 60; y < 140; ++y) {
    for (int x = 60; x < 160; ++x) {
      const glm::dvec2 p(x, y);
      const double across = glm::dot(p - mid, n), along = glm::dot(p - mid, d);
      if (std::abs(along) > 40.0) continue;  // away from the caps
      const double expected = 255.0 * ramp(1.5, across);
      ASSERT_NEAR(img.at<cv::Vec3b>(y, x)[1], expected, 1.0) << "pixel " << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
}

TEST_F(OverlayStrokes, CircleMarkerCoverageIsTheDistanceToTheCircle) {
  FrameContent f;
  f.overlay.setCamera(camera320());
  f.overlay.marker({100.0, 120.0}, ts::gfx::MarkerShape::Circle, 12.0f, 2.0f, glm::vec4(1));  // square
  f.overlay.marker({220.0, 120.0}, ts::gfx::MarkerShape::Circle, 60.0f, 2.0f, glm::vec4(1));  // annulus
  const cv::Mat img = draw(ctx(), f);
  ASSERT_FALSE(img.empty());
  for (const auto& [cx, r] : {std::pair{100.0, 6.0}, std::pair{220.0, 30.0}}) {
    for (int y = 120 - 34; y <= 120 + 34; ++y) {
      for (int x = static_cast<int>(cx) - 34; x <= static_cast<int>(cx) + 34; ++x) {
        const double dist = std::hypot(x - cx, y - 120.0) - r;
        if (std::abs(dist) > 4.0) continue;
        ASSERT_NEAR(img.at<cv::Vec3b>(y, x)[0], 255.0 * ramp(1.0, dist), 1.0) << "pixel " << x << "," << y;
      }
    }
  }
}

TEST_F(OverlayStrokes, WideLinesDrawTheSamePixelsAsTwoTrianglesPerStroke) {
  ts::gfx::ContextOptions o;
  o.validation = true;
  o.wideLines = false;
  auto quadsCtx = ts::gfx::Context::create(o);
  ASSERT_TRUE(quadsCtx.ok()) << quadsCtx.message();
  ASSERT_FALSE((*quadsCtx)->wideLines());
  FrameContent f;
  const Intrinsics k = camera320();
  f.overlay.setCamera(k);
  // Widths 1..5 px, every direction, some crossing the target's edges; translucent, so a
  // pixel drawn twice would show; markers of each shape; a camera-space line crossing the
  // near plane (its projection runs far outside the target).
  for (int i = 0; i < 24; ++i) {
    const double t = 0.26 * i;
    const glm::dvec2 c(160.0 + 100.0 * std::cos(1.7 * t), 120.0 + 90.0 * std::sin(1.3 * t));
    const glm::dvec2 dir(std::cos(t), std::sin(t));
    const std::array<glm::dvec2, 2> seg{c - dir * (20.0 + 7.0 * i), c + dir * (20.0 + 7.0 * i)};
    f.overlay.polyline(seg, false, 1.0f + static_cast<float>(i % 5), glm::vec4(0.2f, 1.0f, 0.4f, 0.6f));
  }
  for (int i = 0; i < 9; ++i) {
    f.overlay.marker({30.0 + 32.0 * i, 200.0}, static_cast<ts::gfx::MarkerShape>(i % 3), 14, 2,
                     glm::vec4(1, 1, 0, 0.7f));
  }
  f.overlay.polyline3D(std::vector<glm::dvec3>{{-20, 10, -50}, {-20, 10, 200}}, false, 2.0f, glm::vec4(1),
                       false);
  const cv::Mat lines = draw(ctx(), f), quads = draw(**quadsCtx, f);
  ASSERT_FALSE(lines.empty());
  ASSERT_FALSE(quads.empty());
  cv::Mat diff;
  cv::absdiff(lines, quads, diff);
  double maxDiff = 0.0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &maxDiff);
  EXPECT_LE(maxDiff, 1.0);  // the same coverage formula; float rounding at most one level
  EXPECT_GT(cv::countNonZero(lines.reshape(1)), 5000);
  EXPECT_EQ((*quadsCtx)->validationMessages(), 0u);
}

}  // namespace
