// The window path under Xvfb: a 640x480 window presents 120 frames, is
// resized once, and a presented frame read back equals the off-screen render
// of the same scene.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <opencv2/imgproc.hpp>

#include "app/render/scene_render.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/window_target.hpp"
#include "vulkan_fixture.hpp"
#include "xvfb.hpp"

namespace {

ts::testing::Xvfb g_xvfb;

class WindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string why;
    ASSERT_TRUE(g_xvfb.ensure(why)) << why;
    auto st = ts::gfx::initWindowing();
    ASSERT_TRUE(st.ok()) << st.message();
    ts::testing::vulkanContext(/*presentation=*/true);
  }
  ts::gfx::Context& ctx() { return ts::testing::vulkanContext(true); }
};

cv::Mat renderOffscreen(ts::gfx::Context& ctx, const ts::scene::Scene& s, int w, int h) {
  auto img = ts::render::renderScene(ctx, s, w, h);
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.message());
  return img.ok() ? *img : cv::Mat();
}

TEST_F(WindowTest, PresentsResizesAndMatchesOffscreen) {
  const auto before = ctx().validationMessages();
  auto s = ts::scene::loadScene(std::string(TOOLSIGHT_SOURCE_DIR) + "/tests/scenes/12_full_frame.json");
  ASSERT_TRUE(s.ok()) << s.message();
  auto win = ts::gfx::WindowTarget::create(ctx(), 640, 480, "ToolSight test");
  ASSERT_TRUE(win.ok()) << win.message();
  auto& window = **win;
  ASSERT_EQ(window.extent().width, 640u);

  const ts::gfx::Intrinsics k = ts::render::sceneCamera(*s, 640, 480);
  auto renderer = ts::gfx::Renderer::create(ctx(), window, k);
  ASSERT_TRUE(renderer.ok()) << renderer.message();
  ts::gfx::FrameContent frame;
  cv::Mat background;
  ASSERT_TRUE(ts::render::buildFrame(**renderer, *s, frame, background).ok());

  int presented = 0;
  for (int i = 0; i < 120; ++i) {
    glfwPollEvents();
    bool drawn = false;
    auto st = (*renderer)->render(frame, &drawn);
    ASSERT_TRUE(st.ok()) << st.message();
    presented += drawn ? 1 : 0;
  }
  EXPECT_GE(presented, 118);  // at most the first acquire may be skipped

  // Resize once: the swapchain is recreated and drawing goes on at the new size.
  const auto generation = window.swapchainGeneration();
  window.setSize(800, 600);
  int drawnAfter = 0;
  for (int i = 0; i < 60 && drawnAfter < 10; ++i) {
    glfwPollEvents();
    bool drawn = false;
    auto st = (*renderer)->render(frame, &drawn);
    ASSERT_TRUE(st.ok()) << st.message();
    if (drawn && window.extent().width == 800) ++drawnAfter;
  }
  EXPECT_GT(window.swapchainGeneration(), generation);
  ASSERT_EQ(window.extent().width, 800u);
  ASSERT_EQ(window.extent().height, 600u);
  EXPECT_GE(drawnAfter, 10);

  // Read a presented frame back and compare with the off-screen render at that size.
  (*renderer)->setCamera(ts::render::sceneCamera(*s, 800, 600));
  frame.clear();
  background.release();
  ASSERT_TRUE(ts::render::buildFrame(**renderer, *s, frame, background).ok());
  cv::Mat shown;
  for (int i = 0; i < 10 && shown.empty(); ++i) {
    glfwPollEvents();
    auto img = (*renderer)->renderAndRead(frame);
    if (img.ok()) shown = *img;
  }
  ASSERT_FALSE(shown.empty());
  const cv::Mat offscreen = renderOffscreen(ctx(), *s, 800, 600);
  ASSERT_EQ(shown.size(), offscreen.size());
  cv::Mat diff;
  cv::absdiff(shown, offscreen, diff);
  double maxDiff = 0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &maxDiff);
  EXPECT_LE(maxDiff, 1.0) << "window and off-screen renders differ";
  renderer->reset();
  EXPECT_EQ(ctx().validationMessages(), before) << "Vulkan validation reported messages";
}

TEST_F(WindowTest, RenderingWhileIconifiedDoesNotFail) {
  auto win = ts::gfx::WindowTarget::create(ctx(), 320, 240, "ToolSight minimise");
  ASSERT_TRUE(win.ok()) << win.message();
  ts::gfx::Intrinsics k;
  k.width = 320;
  k.height = 240;
  auto renderer = ts::gfx::Renderer::create(ctx(), **win, k);
  ASSERT_TRUE(renderer.ok());
  ts::gfx::FrameContent frame;
  bool drawn = false;
  ASSERT_TRUE((*renderer)->render(frame, &drawn).ok());
  glfwIconifyWindow((*win)->window());
  for (int i = 0; i < 5; ++i) {
    glfwPollEvents();
    ASSERT_TRUE((*renderer)->render(frame, &drawn).ok());
  }
  glfwRestoreWindow((*win)->window());
  SUCCEED();
}

}  // namespace
