// No false detection on 300 frames of simulated tissue without tools at 640x480
// (issue 3 §4 robustness): bluish veins in the blue tool's hue range and white
// specular highlights included. Seeded and deterministic.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/sim/simulator.hpp"
#include "app/vision/tool_tracker.hpp"
#include "robustness_scripts.hpp"
#include "vulkan_fixture.hpp"

namespace ts::sim {
namespace {

class SimTissue : public ts::testing::VulkanTest {};

constexpr int kRenderEvery = 5;  // frames per render of the scene (see below)

// 300 frames (10 s) of the abdomen at 640x480 without tools, breathing so that
// the wet highlights slide over the tissue: the bluish veins and the white
// highlights are there, and the tracker never reports a tool.
TEST_F(SimTissue, NoFalseDetectionOnThreeHundredFrames) {
  MotionScript s = script(10.0, 35);
  s.scene.breathingMm = 6.0;
  s.scene.breathingHz = 0.3;
  // No tool in view: the scope's light control exposes for the tissue (~150 mm), so
  // the wet highlights clip to white.
  s.scene.autoExposure = false;
  s.scene.lightReferenceMm = 150;
  s.scene.specular = 1.0;
  // Veins in the blue tool's hue range (about 225-235 deg once mixed into the organs),
  // saturation 0.35-0.45: just under its 0.5 gate, the hardest case for the colour test.
  s.scene.veinRgb = {0.30, 0.42, 0.70};
  s.scene.veinStrength = 0.8;
  s.scene.supersample = 1;  // speed; the tissue is smooth (aliasing only adds detail)
  auto sim = Simulator::create(ctx(), s, specs(), camera640());
  ASSERT_TRUE(sim.ok()) << sim.message();
  ASSERT_EQ((*sim)->frameCount(), 300);
  tv::ToolTracker tracker((*sim)->camera(), specs());
  long bluish = 0, white = 0;
  int falseVisible = 0, falseMeasured = 0;
  cv::Mat hsv, mask, first;
  double moved = 0;
  cv::Mat radiance;
  for (int i = 0; i < 300; ++i) {
    // The scene is rendered every fifth frame (the suite's time budget: the renders
    // are most of this test's time, the tracker on a tool-free frame little); each
    // frame gets its own sensor noise. Breathing moves the organs < 2 mm between
    // renders, so the highlights still slide over the veins.
    if (i % kRenderEvery == 0) {
      auto r = (*sim)->renderRadiance(s.frameTime(i));
      ASSERT_TRUE(r.ok());
      radiance = std::move(r).value();
    }
    const cv::Mat image = (*sim)->expose(radiance, i);
    for (const tv::ToolState& st : tracker.process(image, i, 1000.0 * s.frameTime(i))) {
      falseVisible += st.visible ? 1 : 0;
      falseMeasured += st.measured ? 1 : 0;
    }
    if (i % 30 == 0) {
      cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);  // H 0-180 (half degrees), S, V 0-255
      cv::inRange(hsv, cv::Scalar(100, 64, 40), cv::Scalar(125, 128, 255), mask);  // 200-250 deg, S 0.25-0.5
      bluish += cv::countNonZero(mask);
      cv::inRange(hsv, cv::Scalar(0, 0, 235), cv::Scalar(180, 40, 255), mask);  // near white
      white += cv::countNonZero(mask);
      if (first.empty()) {
        first = image.clone();
      } else {
        moved = std::max(moved, cv::norm(image, first, cv::NORM_L1) / (640.0 * 480.0 * 3.0));
      }
    }
  }
  std::printf(
      "tissue: %ld bluish and %ld white pixels in 10 sampled frames; mean |frame - frame 0| up to %.1f "
      "levels\n",
      bluish, white, moved);
  EXPECT_GT(bluish, 1000) << "veins";
  EXPECT_GT(white, 100) << "highlights";
  EXPECT_GT(moved, 4.0) << "the frames differ by more than the noise";
  EXPECT_EQ(falseVisible, 0);
  EXPECT_EQ(falseMeasured, 0);
}

}  // namespace
}  // namespace ts::sim
