// Volume ray marching: a bright sphere in a synthetic volume renders its
// disc centred on the sphere's projection, for several box poses and modes;
// the transfer function's window picks (and interpolates) its table's entries.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "vulkan_fixture.hpp"

namespace {

using ts::gfx::TransferFunction;
using ts::gfx::VolumeData;

// White, transparent below 180 and opacity 0.35 from 700 (the sphere's 1000 is opaque).
TransferFunction whiteRamp() { return {{glm::vec4(1, 1, 1, 0), glm::vec4(1, 1, 1, 0.35f)}}; }
constexpr ts::gfx::ValueWindow kRampWindow{180.0f, 700.0f};

// 64³ volume, background 0, a sphere of radius 6 voxels of value 1000 at voxel (40, 24, 30).
VolumeData sphereVolume() {
  VolumeData v;
  v.nx = v.ny = v.nz = 64;
  v.voxels.assign(64 * 64 * 64, 0);
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const double d =
            std::sqrt((x - 40.0) * (x - 40.0) + (y - 24.0) * (y - 24.0) + (z - 30.0) * (z - 30.0));
        // Smooth edge (about one voxel wide) so the surface is well sampled.
        const double s = std::clamp(6.5 - d, 0.0, 1.0);
        v.voxels[static_cast<std::size_t>((z * 64 + y) * 64 + x)] = static_cast<std::uint16_t>(1000.0 * s);
      }
  return v;
}

glm::dvec3 sphereCentreInBox() { return {(40.5 / 64.0) - 0.5, (24.5 / 64.0) - 0.5, (30.5 / 64.0) - 0.5}; }

class VolumeTest : public ts::testing::VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    k_.width = 320;
    k_.height = 240;
    k_.fx = k_.fy = 250;
    k_.cx = 159.5;
    k_.cy = 119.5;
    auto t = ts::gfx::OffscreenTarget::create(ctx(), {320, 240});
    ASSERT_TRUE(t.ok());
    target_ = std::move(t).value();
    auto r = ts::gfx::Renderer::create(ctx(), *target_, k_);
    ASSERT_TRUE(r.ok()) << r.message();
    renderer_ = std::move(r).value();
    auto h = renderer_->addVolume(sphereVolume());
    ASSERT_TRUE(h.ok()) << h.message();
    volume_ = *h;
    auto ramp = renderer_->addTransferFunction(whiteRamp());
    ASSERT_TRUE(ramp.ok()) << ramp.message();
    ramp_ = *ramp;
  }
  cv::Mat draw(const glm::mat4& box, ts::gfx::VolumeMode mode, bool half = true) {
    ts::gfx::FrameContent f;
    ts::gfx::VolumeDraw d;
    d.volume = volume_;
    d.halfResolution = half;
    d.boxToCamera = box;
    d.mode = mode;
    d.window = mode == ts::gfx::VolumeMode::Direct ? kRampWindow : ts::gfx::ValueWindow{0, 1000};
    d.transfer = ramp_;
    d.isoValue = 500;
    f.volumes.push_back(d);
    auto img = renderer_->renderAndRead(f);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.message());
    return img.ok() ? *img : cv::Mat();
  }
  ts::gfx::Intrinsics k_;
  std::unique_ptr<ts::gfx::OffscreenTarget> target_;
  std::unique_ptr<ts::gfx::Renderer> renderer_;
  ts::gfx::VolumeHandle volume_ = 0;
  ts::gfx::TransferHandle ramp_ = 0;
};

glm::mat4 boxPose(glm::vec3 t, glm::vec3 axis, float angle, glm::vec3 size) {
  return glm::translate(glm::mat4(1.0f), t) * glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis)) *
         glm::scale(glm::mat4(1.0f), size);
}

TEST_F(VolumeTest, SphereDiscIsCentredOnItsProjection) {
  const std::vector<glm::mat4> poses{boxPose({0, 0, 150}, {0, 1, 0}, 0.0f, {64, 64, 64}),
                                     boxPose({-10, 5, 140}, {0, 1, 0}, 0.6f, {64, 64, 64}),
                                     boxPose({8, -6, 170}, {1, 1, 0.3f}, 1.1f, {70, 60, 80}),
                                     boxPose({0, 0, 120}, {0.2f, -1, 0.5f}, 2.4f, {64, 64, 64})};
  for (const bool half : {true, false}) {
    for (const auto mode :
         {ts::gfx::VolumeMode::Mip, ts::gfx::VolumeMode::Iso, ts::gfx::VolumeMode::Direct}) {
      for (std::size_t i = 0; i < poses.size(); ++i) {
        const std::string what = "mode " + std::to_string(static_cast<int>(mode)) + " pose " +
                                 std::to_string(i) + (half ? " (half resolution)" : " (full resolution)");
        const cv::Mat img = draw(poses[i], mode, half);
        ASSERT_FALSE(img.empty());
        cv::Mat g;
        cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
        cv::Mat mask = g > 40;
        const cv::Moments m = cv::moments(mask, true);
        ASSERT_GT(m.m00, 20.0) << what << ": no disc";
        const glm::dvec3 c = glm::dvec3(glm::dmat4(poses[i]) * glm::dvec4(sphereCentreInBox(), 1.0));
        const glm::dvec2 expect = ts::gfx::projectToPixel(k_, c);
        EXPECT_NEAR(m.m10 / m.m00, expect.x, 1.0) << what;
        EXPECT_NEAR(m.m01 / m.m00, expect.y, 1.0) << what;
      }
    }
  }
}

// Sizes that are no multiple of the skipping grid's block: the last blocks reach past
// the volume, and a sphere near the far corner must still be found (not skipped).
TEST_F(VolumeTest, SizesOffTheBlockGridSkipExactly) {
  VolumeData v;
  v.nx = 70;
  v.ny = 45;
  v.nz = 37;
  v.voxels.assign(static_cast<std::size_t>(v.nx) * v.ny * v.nz, 0);
  const double cx = 61, cy = 38, cz = 30;  // in the last, partial blocks
  for (int z = 0; z < v.nz; ++z)
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x) {
        const double d = std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz));
        v.voxels[static_cast<std::size_t>((z * v.ny + y) * v.nx + x)] =
            static_cast<std::uint16_t>(1000.0 * std::clamp(5.5 - d, 0.0, 1.0));
      }
  auto h = renderer_->addVolume(v);
  ASSERT_TRUE(h.ok()) << h.message();
  volume_ = *h;
  const glm::mat4 box = boxPose({0, 0, 140}, {0.3f, 1, 0}, 0.5f, {70, 45, 37});
  const glm::dvec3 centre{(cx + 0.5) / v.nx - 0.5, (cy + 0.5) / v.ny - 0.5, (cz + 0.5) / v.nz - 0.5};
  const glm::dvec2 expect =
      ts::gfx::projectToPixel(k_, glm::dvec3(glm::dmat4(box) * glm::dvec4(centre, 1.0)));
  for (const auto mode : {ts::gfx::VolumeMode::Mip, ts::gfx::VolumeMode::Iso, ts::gfx::VolumeMode::Direct}) {
    const cv::Mat img = draw(box, mode, false);
    ASSERT_FALSE(img.empty());
    cv::Mat g;
    cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
    const cv::Moments m = cv::moments(g > 40, true);
    ASSERT_GT(m.m00, 20.0) << "mode " << static_cast<int>(mode) << ": no disc";
    EXPECT_NEAR(m.m10 / m.m00, expect.x, 1.0) << "mode " << static_cast<int>(mode);
    EXPECT_NEAR(m.m01 / m.m00, expect.y, 1.0) << "mode " << static_cast<int>(mode);
  }
}

TEST_F(VolumeTest, CameraInsideTheBoxStillSeesTheSphere) {
  // A large box around the camera: the sphere lies ahead at z ≈ 60 mm.
  const glm::mat4 box = boxPose({0, 0, 60}, {0, 1, 0}, 0.0f, {400, 400, 400});
  const cv::Mat img = draw(box, ts::gfx::VolumeMode::Mip);
  cv::Mat g;
  cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(g > 40), 10);
}

TEST_F(VolumeTest, RejectsInconsistentVolumes) {
  VolumeData bad;
  bad.nx = 4;
  bad.ny = 4;
  bad.nz = 4;
  bad.voxels.resize(10);
  auto r = renderer_->addVolume(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("needs 64"), std::string::npos) << r.message();
  VolumeData huge;
  huge.nx = huge.ny = 1 << 11;
  huge.nz = 1 << 9;  // 2^31 voxels = 4 GiB
  EXPECT_FALSE(renderer_->addVolume(huge).ok());
}

// A uniform volume of value 600 drawn with an opaque red, green, blue table: the window
// places 600 in the table, so the centre pixel shows that entry or the blend of two.
TEST_F(VolumeTest, TransferWindowPicksTheTableEntry) {
  VolumeData v;
  v.nx = v.ny = v.nz = 16;
  v.voxels.assign(16 * 16 * 16, 600);
  auto h = renderer_->addVolume(v);
  ASSERT_TRUE(h.ok()) << h.message();
  auto t =
      renderer_->addTransferFunction({{glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 1), glm::vec4(0, 0, 1, 1)}});
  ASSERT_TRUE(t.ok()) << t.message();
  struct Case {
    ts::gfx::ValueWindow window;
    cv::Vec3b bgr;
  };
  const Case cases[] = {{{200, 1000}, {0, 255, 0}},     // 600 at the middle entry
                        {{600, 1400}, {0, 0, 255}},     // at the low end: the first entry
                        {{-200, 600}, {255, 0, 0}},     // at the high end: the last entry
                        {{700, 900}, {0, 0, 255}},      // below the window: the first entry
                        {{0, 500}, {255, 0, 0}},        // above it: the last entry
                        {{200, 1800}, {0, 128, 128}}};  // a quarter: red and green half each
  for (const Case& c : cases) {
    ts::gfx::FrameContent f;
    ts::gfx::VolumeDraw d;
    d.volume = *h;
    d.mode = ts::gfx::VolumeMode::Direct;
    d.transfer = *t;
    d.window = c.window;
    d.halfResolution = false;
    d.boxToCamera = boxPose({0, 0, 150}, {0, 1, 0}, 0.3f, {60, 60, 60});
    f.volumes.push_back(d);
    auto img = renderer_->renderAndRead(f);
    ASSERT_TRUE(img.ok()) << img.message();
    const cv::Vec3b px = img->at<cv::Vec3b>(120, 160);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(px[ch], c.bgr[ch], 1)
          << "window [" << c.window.low << ", " << c.window.high << "] channel " << ch;
    }
  }
  // Tables and volumes are uploaded once: drawing creates nothing more.
  renderer_->markWarm();
  ts::gfx::FrameContent f;
  ts::gfx::VolumeDraw d;
  d.volume = *h;
  d.mode = ts::gfx::VolumeMode::Direct;
  d.transfer = *t;
  d.boxToCamera = boxPose({0, 0, 150}, {0, 1, 0}, 0.3f, {60, 60, 60});
  f.volumes.push_back(d);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(renderer_->render(f).ok());
  renderer_->waitIdle();
  EXPECT_EQ(renderer_->lateAllocations(), 0u);
}

TEST_F(VolumeTest, DirectRenderingNeedsAKnownTransferFunction) {
  ts::gfx::FrameContent f;
  ts::gfx::VolumeDraw d;
  d.volume = volume_;
  d.mode = ts::gfx::VolumeMode::Direct;
  f.volumes.push_back(d);
  auto st = renderer_->render(f);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.message(), "volume: direct volume rendering needs a transfer function");
  f.volumes.back().transfer = ramp_ + 7;
  st = renderer_->render(f);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.message(), "transfer function handle " + std::to_string(ramp_ + 7) + " is not known");
  // MIP and iso need none.
  f.volumes.back().transfer.reset();
  f.volumes.back().mode = ts::gfx::VolumeMode::Mip;
  EXPECT_TRUE(renderer_->render(f).ok());
  renderer_->waitIdle();
}

TEST_F(VolumeTest, RejectsBadTransferFunctions) {
  auto one = renderer_->addTransferFunction({{glm::vec4(1)}});
  ASSERT_FALSE(one.ok());
  EXPECT_EQ(one.message(), "transfer function: 1 entries, expected 2 to 4096");
  auto over = renderer_->addTransferFunction({{glm::vec4(0), glm::vec4(0.5f, 0.5f, 1.5f, 1)}});
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.message(), "transfer function: entry 1 has a channel outside [0, 1]");
  auto nan = renderer_->addTransferFunction({{glm::vec4(0), glm::vec4(0, 0, 0, std::nanf(""))}});
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.message(), "transfer function: entry 1 has a channel outside [0, 1]");
}

}  // namespace
