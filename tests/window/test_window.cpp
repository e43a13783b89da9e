// The window path under Xvfb: a 640x480 window presents 120 frames, is
// resized once, and a presented frame read back equals the off-screen render
// of the same scene.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "app/render/scene_render.hpp"
#include "app/scanview/scan_view.hpp"
#include "cli_run.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/window_target.hpp"
#include "scans/phantom.hpp"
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

// Thesis §4: the surgeon's augmented view and the scan view side by side, two
// windows (two swapchains) on one device, each with its own renderer; the
// scan view steps through slices while both present, and its presented frame
// equals the off-screen render of the same view.
TEST_F(WindowTest, SurgeonViewAndScanViewInTwoWindows) {
  const auto before = ctx().validationMessages();
  auto s = ts::scene::loadScene(std::string(TOOLSIGHT_SOURCE_DIR) + "/tests/scenes/12_full_frame.json");
  ASSERT_TRUE(s.ok()) << s.message();
  auto mainWin = ts::gfx::WindowTarget::create(ctx(), 640, 480, "ToolSight");
  ASSERT_TRUE(mainWin.ok()) << mainWin.message();
  auto scanWin = ts::gfx::WindowTarget::create(ctx(), 512, 384, "ToolSight scan view");
  ASSERT_TRUE(scanWin.ok()) << scanWin.message();
  // Xvfb has one screen: there is no second monitor, and the call says so.
  EXPECT_EQ((*scanWin)->moveToMonitor(ts::gfx::monitorCount()), false);
  EXPECT_TRUE((*scanWin)->moveToMonitor(0));

  auto mainRenderer = ts::gfx::Renderer::create(ctx(), **mainWin, ts::render::sceneCamera(*s, 640, 480));
  ASSERT_TRUE(mainRenderer.ok()) << mainRenderer.message();
  ts::gfx::Intrinsics scanCamera;
  scanCamera.width = 512;
  scanCamera.height = 384;
  auto scanRenderer = ts::gfx::Renderer::create(ctx(), **scanWin, scanCamera);
  ASSERT_TRUE(scanRenderer.ok()) << scanRenderer.message();

  ts::gfx::FrameContent mainFrame, scanFrame;
  cv::Mat background, canvas;
  ASSERT_TRUE(ts::render::buildFrame(**mainRenderer, *s, mainFrame, background).ok());
  ts::scanview::ScanView view;
  ASSERT_TRUE(view.openVolume(ts::scans::phantom::ctVolume(), "20261201").ok());
  int mainShown = 0, scanShown = 0;
  for (int i = 0; i < 40; ++i) {
    glfwPollEvents();
    if (i % 4 == 0) view.apply(ts::scanview::ScanCommand::Next);
    view.compose(512, 384, canvas, scanFrame);
    bool drawnMain = false, drawnScan = false;
    ASSERT_TRUE((*mainRenderer)->render(mainFrame, &drawnMain).ok());
    ASSERT_TRUE((*scanRenderer)->render(scanFrame, &drawnScan).ok());
    mainShown += drawnMain ? 1 : 0;
    scanShown += drawnScan ? 1 : 0;
  }
  EXPECT_GE(mainShown, 38);
  EXPECT_GE(scanShown, 38);
  EXPECT_EQ(view.positionLabel(), "slice 59/96");

  view.compose(512, 384, canvas, scanFrame);
  cv::Mat shown;
  for (int i = 0; i < 10 && shown.empty(); ++i) {
    glfwPollEvents();
    auto img = (*scanRenderer)->renderAndRead(scanFrame);
    if (img.ok()) shown = *img;
  }
  ASSERT_FALSE(shown.empty());
  auto off = ts::gfx::OffscreenTarget::create(ctx(), {512, 384});
  ASSERT_TRUE(off.ok());
  auto offRenderer = ts::gfx::Renderer::create(ctx(), **off, scanCamera);
  ASSERT_TRUE(offRenderer.ok());
  view.compose(512, 384, canvas, scanFrame);
  auto offscreen = (*offRenderer)->renderAndRead(scanFrame);
  ASSERT_TRUE(offscreen.ok()) << offscreen.message();
  ASSERT_EQ(shown.size(), offscreen->size());
  cv::Mat diff;
  cv::absdiff(shown, *offscreen, diff);
  double maxDiff = 0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &maxDiff);
  EXPECT_LE(maxDiff, 1.0) << "the scan view window and its off-screen render differ";
  offRenderer->reset();
  scanRenderer->reset();
  mainRenderer->reset();
  EXPECT_EQ(ctx().validationMessages(), before) << "Vulkan validation reported messages";
}

// `toolsight scan view` as a user runs it: the window opens (on the only
// monitor Xvfb has, saying so), presents 10 frames with validation on (any
// message would make the binary exit 3) and closes.
TEST_F(WindowTest, ScanViewCommandOpensItsWindow) {
  const std::filesystem::path dir = std::filesystem::path(TOOLSIGHT_BINARY_DIR) / "test-window-phantom";
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(ts::scans::phantom::write(dir).ok());
  const std::string cmd = std::string(TOOLSIGHT_EXE) + " scan view '" + (dir / "CT").string() +
                          "' --frames 10 --size 400x300 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_EQ(out, "scan view: one monitor only, the view opens on it\n");
  std::filesystem::remove_all(dir);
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

// `toolsight view` as the surgeon runs it: both windows (surgeon view and scan
// view) open under Xvfb and present 5 s of the simulated scope (150 frames at
// 30 fps, paced in real time), validation on (any message would make the
// binary exit 3); returns the session's `session_ended` event.
nlohmann::json runViewerInTwoWindows(std::string& out) {
  // One folder per process: ctest may run it beside other windowed tests.
  const std::filesystem::path dir =
      std::filesystem::path(TOOLSIGHT_BINARY_DIR) / ("test-window-view-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tools.toml")
      << "[[tool]]\nname = \"grasper\"\nrole = \"grasper\"\nhue = [200, 250]\nmin_saturation = 0.5\n"
         "min_value = 0.12\ndiameter_mm = 5.0\nmarker_width_mm = 2.0\n";
  std::ofstream(dir / "s.toml")
      << "duration_s = 5.0\nfps = 30\nwidth = 320\nheight = 240\n[[tool]]\nname = \"grasper\"\n"
         "keyframes = [\n"
         "  { t = 0.0, tip = [-8.0, 4.0, 80.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 0.0, switch = [false, "
         "false] },\n"
         "  { t = 5.0, tip = [10.0, -4.0, 60.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 20.0, switch = "
         "[false, false] },\n]\n";
  const ts::testing::CliResult r =
      ts::testing::runCli(TOOLSIGHT_EXE,
                          {"view", "sim:" + (dir / "s.toml").string(), "--tools",
                           (dir / "tools.toml").string(), "--events", (dir / "events.jsonl").string()},
                          dir);
  out = r.out + r.err;
  EXPECT_EQ(r.status, 0) << out;
  EXPECT_EQ(out.find("rendering off-screen"), std::string::npos) << out;
  std::ifstream in(dir / "events.jsonl");
  nlohmann::json ended;
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json e = nlohmann::json::parse(line);
    if (e["type"] == "session_ended") ended = e;
  }
  std::filesystem::remove_all(dir);
  return ended;
}

// One windowed session carries both checks: it runs its 5 s to the end (every
// frame captured, some shown), and it allocates nothing on the GPU after warm-up
// — the engineering standard, hardest on the windowed path (both renderers are
// marked warm after the surgeon view's second frame shown): the scan view draws
// only when it changes (its second frame slot is first used after warm-up), the
// status line's latency figures change every frame (new digits), and on a loaded
// machine "NO VIDEO SIGNAL" (a new text size, a larger overlay) comes and goes.
TEST_F(WindowTest, ViewerRunsFiveSecondsInTwoWindowsAllocatingNothingAfterWarmUp) {
  std::string out;
  const nlohmann::json ended = runViewerInTwoWindows(out);
  ASSERT_FALSE(ended.is_null()) << out;
  EXPECT_EQ(ended["frames_captured"], 150) << out;
  EXPECT_GT(ended["frames_shown"].get<int>(), 0) << out;
  EXPECT_EQ(ended["late_gpu_allocations"], 0) << out;
}

}  // namespace
