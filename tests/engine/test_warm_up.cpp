// Renderer::warmUp: the invisible frames a live viewer renders before its stream
// (lavapipe compiles a pipeline on its first draw).
#include <gtest/gtest.h>

#include <array>
#include <opencv2/core.hpp>

#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "engine_pinhole.hpp"
#include "vulkan_fixture.hpp"

namespace {

class WarmUp : public ts::testing::VulkanTest {
 protected:
  void SetUp() override {
    ts::testing::VulkanTest::SetUp();
    auto t = ts::gfx::OffscreenTarget::create(ctx(), {kWidth, kHeight});
    ASSERT_TRUE(t.ok()) << t.message();
    target_ = std::move(t).value();
    auto r = ts::gfx::Renderer::create(ctx(), *target_, ts::testing::centredPinhole(kWidth, kHeight, 250));
    ASSERT_TRUE(r.ok()) << r.message();
    renderer_ = std::move(r).value();
  }
  static constexpr std::uint32_t kWidth = 160, kHeight = 120;
  std::unique_ptr<ts::gfx::OffscreenTarget> target_;
  std::unique_ptr<ts::gfx::Renderer> renderer_;
};

TEST_F(WarmUp, NothingSubmittedYetIsNoWait) { EXPECT_TRUE(renderer_->waitLastFrame().ok()); }

TEST_F(WarmUp, RendersOneFrameInEachSlot) {
  const std::array<float, 2> sizes{14.0f, 15.0f};
  ASSERT_TRUE(renderer_->warmUp(sizes).ok());
  EXPECT_EQ(renderer_->framesRendered(), ts::gfx::Renderer::kFramesInFlight);
  EXPECT_TRUE(renderer_->waitLastFrame().ok());
}

// The next frame is the frame it would have been without the warm-up: the video, pixel for pixel.
TEST_F(WarmUp, LeavesNothingInTheNextFrame) {
  ASSERT_TRUE(renderer_->warmUp().ok());
  cv::Mat video(static_cast<int>(kHeight), static_cast<int>(kWidth), CV_8UC3);
  cv::randu(video, cv::Scalar::all(0), cv::Scalar::all(256));
  ts::gfx::FrameContent f;
  f.video = &video;
  auto img = renderer_->renderAndRead(f);
  ASSERT_TRUE(img.ok()) << img.message();
  EXPECT_EQ(cv::norm(*img, video, cv::NORM_INF), 0.0);
}

}  // namespace
