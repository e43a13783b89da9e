// Numbers before pixels: what the GPU draws lands where the camera model says.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "engine_pinhole.hpp"
#include "vulkan_fixture.hpp"

namespace {

using ts::gfx::FrameContent;
using ts::gfx::Intrinsics;

Intrinsics smallCamera() { return ts::testing::centredPinhole(320, 240, 250); }

class RenderNumbers : public ts::testing::VulkanTest {
 protected:
  void make(int w, int h, const Intrinsics& k) {
    auto t = ts::gfx::OffscreenTarget::create(ctx(),
                                              {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
    ASSERT_TRUE(t.ok()) << t.message();
    target_ = std::move(t).value();
    auto r = ts::gfx::Renderer::create(ctx(), *target_, k);
    ASSERT_TRUE(r.ok()) << r.message();
    renderer_ = std::move(r).value();
  }
  std::unique_ptr<ts::gfx::OffscreenTarget> target_;
  std::unique_ptr<ts::gfx::Renderer> renderer_;
};

TEST_F(RenderNumbers, OnePixelMarkerLandsOnItsProjection) {
  Intrinsics k;
  k.fx = 510;
  k.fy = 505;
  k.cx = 317.3;
  k.cy = 243.6;
  make(640, 480, k);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-30, 30), z(60, 200);
  for (int i = 0; i < 12; ++i) {
    const glm::dvec3 p(xy(rng), xy(rng), z(rng));
    FrameContent f;
    f.overlay.setCamera(k);
    f.overlay.marker3D(p, ts::gfx::MarkerShape::Plus, 0.0f, 1.0f, glm::vec4(1, 1, 1, 1), false);
    auto img = renderer_->renderAndRead(f);
    ASSERT_TRUE(img.ok()) << img.message();
    cv::Mat g;
    cv::cvtColor(*img, g, cv::COLOR_BGR2GRAY);
    const cv::Moments m = cv::moments(g, false);
    ASSERT_GT(m.m00, 0.0);
    const glm::dvec2 expect = ts::gfx::projectToPixel(k, p);
    EXPECT_NEAR(m.m10 / m.m00, expect.x, 0.5) << "point " << i;
    EXPECT_NEAR(m.m01 / m.m00, expect.y, 0.5) << "point " << i;
    // Small: a 1-px dot covers at most a 3x3 neighbourhood.
    EXPECT_LE(cv::countNonZero(g), 9);
  }
}

TEST_F(RenderNumbers, BackgroundPixelsEqualTheVideoFrameExactly) {
  const Intrinsics k = smallCamera();
  make(320, 240, k);
  cv::Mat video(240, 320, CV_8UC3);
  cv::randu(video, 0, 256);
  FrameContent f;
  f.video = &video;
  f.overlay.setCamera(k);
  const std::vector<glm::dvec2> box{{10, 10}, {60, 10}, {60, 50}, {10, 50}};
  f.overlay.polygon(box, glm::vec4(1, 0, 0, 0.5f));
  auto img = renderer_->renderAndRead(f);
  ASSERT_TRUE(img.ok()) << img.message();
  cv::Mat mask(240, 320, CV_8U, cv::Scalar(255));
  mask(cv::Rect(8, 8, 55, 45)).setTo(0);  // the polygon and its 1-px AA fringe
  cv::Mat diff;
  cv::absdiff(*img, video, diff);
  cv::Mat d1;
  cv::cvtColor(diff, d1, cv::COLOR_BGR2GRAY);
  d1.setTo(0, mask == 0);
  EXPECT_EQ(cv::countNonZero(d1), 0);
  // Inside the polygon the video is blended, not replaced.
  const cv::Vec3b in = img->at<cv::Vec3b>(30, 30), src = video.at<cv::Vec3b>(30, 30);
  EXPECT_NEAR(in[2], 0.5 * src[2] + 127.5, 1.5);
  EXPECT_NEAR(in[0], 0.5 * src[0], 1.5);
}

TEST_F(RenderNumbers, VideoOfAnotherSizeIsScaledToFill) {
  const Intrinsics k = smallCamera();
  make(320, 240, k);
  cv::Mat video(480, 640, CV_8UC3, cv::Scalar(10, 200, 30));
  FrameContent f;
  f.video = &video;
  auto img = renderer_->renderAndRead(f);
  ASSERT_TRUE(img.ok()) << img.message();
  const cv::Scalar mean = cv::mean(*img);
  EXPECT_NEAR(mean[0], 10, 1);
  EXPECT_NEAR(mean[1], 200, 1);
  EXPECT_NEAR(mean[2], 30, 1);
}

TEST_F(RenderNumbers, LitBoxOccludesDepthTestedOverlayBehindIt) {
  const Intrinsics k = smallCamera();
  make(320, 240, k);
  FrameContent f;
  auto box = renderer_->addMesh(ts::gfx::makeBox({40, 40, 40}, glm::vec4(0.2f, 0.4f, 1.0f, 1.0f)));
  ASSERT_TRUE(box.ok());
  f.meshes.push_back({*box, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 100)), glm::vec4(1)});
  f.overlay.setCamera(k);
  // A red marker behind the box (hidden) and a green one in front (visible), both at the image centre.
  f.overlay.marker3D({0, 0, 200}, ts::gfx::MarkerShape::Plus, 30, 3, glm::vec4(1, 0, 0, 1), true);
  f.overlay.marker3D({25, 0, 60}, ts::gfx::MarkerShape::Plus, 10, 3, glm::vec4(0, 1, 0, 1), true);
  auto img = renderer_->renderAndRead(f);
  ASSERT_TRUE(img.ok()) << img.message();
  const glm::dvec2 c = ts::gfx::projectToPixel(k, {0, 0, 200});
  const cv::Vec3b atHidden = img->at<cv::Vec3b>(static_cast<int>(c.y), static_cast<int>(c.x) + 3);
  EXPECT_GT(atHidden[0], atHidden[2]) << "box (blue) must cover the depth-tested red marker";
  const glm::dvec2 g = ts::gfx::projectToPixel(k, {25, 0, 60});
  const cv::Vec3b atFront =
      img->at<cv::Vec3b>(static_cast<int>(std::lround(g.y)), static_cast<int>(std::lround(g.x)));
  EXPECT_GT(atFront[1], 200);
  // Lit: the face towards the camera is brighter than ambient-only.
  const cv::Vec3b face = img->at<cv::Vec3b>(120, 160 - 40);
  EXPECT_GT(face[0], 0.18 * 255);
}

TEST_F(RenderNumbers, SteadyStateCreatesNoResources) {
  const Intrinsics k = smallCamera();
  make(320, 240, k);
  cv::Mat video(240, 320, CV_8UC3, cv::Scalar(40, 60, 90));
  auto box = renderer_->addMesh(ts::gfx::makeBox({20, 20, 20}, glm::vec4(1, 1, 1, 0.5f)));
  ASSERT_TRUE(box.ok());
  FrameContent f;
  for (int frame = 0; frame < 12; ++frame) {
    f.clear();
    f.video = &video;
    f.meshes.push_back({*box, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 90)), glm::vec4(1)});
    f.overlay.setCamera(k);
    for (int i = 0; i < 50; ++i) {
      const std::vector<glm::dvec2> seg{{10.0 + i, 10.0}, {100.0 + i, 200.0 - frame}};
      f.overlay.polyline(seg, false, 2.0f, glm::vec4(0, 1, 0, 1));
    }
    // Glyphs are rasterised once, on first use (warm-up): all digits appear before frame 3.
    f.overlay.text("frame " + std::to_string(frame % 4) + (frame < 3 ? "0123456789" : ""), {20, 220}, 16,
                   glm::vec4(1));
    ASSERT_TRUE(renderer_->render(f).ok());
    if (frame == 3) renderer_->markWarm();
  }
  renderer_->waitIdle();
  EXPECT_EQ(renderer_->lateAllocations(), 0u);
  EXPECT_EQ(renderer_->framesRendered(), 12u);
}

// Marked warm after its first frame, as a view that draws only when it changes
// is (the scan view): the second frame slot's first use, figures that change
// every frame (a latency on a status line), an overlay that grows (a marker
// appearing) and a text size first used late allocate nothing; a mesh added
// late is a declared upload, counted apart.
TEST_F(RenderNumbers, LateFirstUsesCreateNoResources) {
  const Intrinsics k = smallCamera();
  make(320, 240, k);
  cv::Mat video(240, 320, CV_8UC3, cv::Scalar(40, 60, 90));
  FrameContent f;
  ts::gfx::MeshHandle boxHandle = 0;
  for (int frame = 0; frame < 8; ++frame) {
    f.clear();
    f.video = &video;
    f.overlay.setCamera(k);
    f.overlay.text("latency " + std::to_string(13 * frame + 7) + " ms", {20, 220}, 16, glm::vec4(1));
    if (frame >= 4) {  // more than 64 KiB of overlay vertices, where frame 0 drew a few hundred bytes
      for (int i = 0; i < 700; ++i) {
        const std::vector<glm::dvec2> seg{{10.0 + 0.4 * i, 10.0}, {100.0 + 0.4 * i, 200.0}};
        f.overlay.polyline(seg, false, 2.0f, glm::vec4(0, 1, 0, 1));
      }
    }
    if (frame >= 6) f.overlay.text("NO VIDEO SIGNAL", {40, 120}, 28, glm::vec4(1));
    if (frame == 5) {
      auto box = renderer_->addMesh(ts::gfx::makeBox({20, 20, 20}, glm::vec4(1)));
      ASSERT_TRUE(box.ok());
      boxHandle = *box;
    }
    if (frame >= 5)
      f.meshes.push_back({boxHandle, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 90)), glm::vec4(1)});
    if (frame == 4) {
      EXPECT_GT(f.overlay.vertices().size() * sizeof(ts::gfx::OverlayVertex) +
                    f.overlay.lineVertices().size() * sizeof(ts::gfx::OverlayLineVertex),
                64u * 1024u);
    }
    ASSERT_TRUE(renderer_->render(f).ok());
    if (frame == 0) renderer_->markWarm();
  }
  renderer_->waitIdle();
  EXPECT_EQ(renderer_->lateAllocations(), 0u);
  EXPECT_EQ(renderer_->uploadsAfterWarmUp(), 1u);
}

TEST_F(RenderNumbers, TranslucentFacesAreSortedBackToFront) {
  const Intrinsics k = smallCamera();
  make(320, 240, k);
  auto quad = renderer_->addMesh(ts::gfx::makeBox({60, 60, 0.01f}, glm::vec4(1)));
  ASSERT_TRUE(quad.ok());
  FrameContent f;
  // Near: translucent red; far: translucent blue. Given in near-first order.
  f.meshes.push_back({*quad, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 80)), glm::vec4(1, 0, 0, 0.5f)});
  f.meshes.push_back(
      {*quad, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 120)), glm::vec4(0, 0, 1, 0.5f)});
  auto img = renderer_->renderAndRead(f);
  ASSERT_TRUE(img.ok()) << img.message();
  const cv::Vec3b c = img->at<cv::Vec3b>(120, 160);
  // Far blue drawn first, near red over it: red dominates.
  EXPECT_GT(c[2], c[0]);
  EXPECT_GT(c[0], 10);
}

}  // namespace
