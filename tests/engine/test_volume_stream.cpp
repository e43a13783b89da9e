// Streamed volume uploads (Renderer::beginVolumeUpload): frames go on while the
// slabs go up, the volume is drawn from the frame that copies its last slab,
// what is drawn then equals a volume uploaded at once, and a renderer destroyed
// mid-upload leaves validation silent. Frame counts, not wall time.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "engine_pinhole.hpp"
#include "vulkan_fixture.hpp"

namespace {

using ts::gfx::PreparedVolume;
using ts::gfx::VolumeData;
using ts::gfx::VolumeMode;

// A 64³ volume (64 rows of 128 bytes a slice: 8 KiB a slice, 512 KiB in all); a slab budget
// of 64 KiB takes 8 slices a frame, so the voxels need 8 frames, and the block grid
// (4³ cells of 4 bytes) finds that frame's budget spent and goes up on the 9th.
constexpr int kEdge = 64;
constexpr std::uint64_t kEightSlices = 64 * 1024;
constexpr std::uint64_t kFramesBeforeReady = 8;  // frames rendered without the volume

// Odd sizes (rows of 140 bytes, slices of 6300 bytes) and a budget of 4000 bytes: every slab
// is a run of rows within one slice, so slabs start and end mid-slice.
VolumeData oddVolume() {
  VolumeData v;
  v.nx = 70;
  v.ny = 45;
  v.nz = 37;
  v.voxels.resize(static_cast<std::size_t>(v.nx) * v.ny * v.nz);
  for (int z = 0; z < v.nz; ++z)
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x)  // a different value in every row: a misplaced slab shows
        v.voxels[static_cast<std::size_t>((z * v.ny + y) * v.nx + x)] =
            static_cast<std::uint16_t>((x * 7 + y * 131 + z * 977) % 1000);
  return v;
}

VolumeData cubeVolume() {
  VolumeData v;
  v.nx = v.ny = v.nz = kEdge;
  v.voxels.assign(static_cast<std::size_t>(kEdge) * kEdge * kEdge, 0);
  for (int z = 16; z < 48; ++z)
    for (int y = 8; y < 40; ++y)
      for (int x = 20; x < 52; ++x) v.voxels[static_cast<std::size_t>((z * kEdge + y) * kEdge + x)] = 900;
  return v;
}

PreparedVolume prepared(VolumeData v) {
  auto p = ts::gfx::prepareVolume(std::move(v));
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.message());
  return p.ok() ? std::move(p).value() : PreparedVolume{};
}

class VolumeStreamTest : public ts::testing::VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    k_ = ts::testing::centredPinhole(160, 120, 140);
    auto t = ts::gfx::OffscreenTarget::create(ctx(), {160, 120});
    ASSERT_TRUE(t.ok());
    target_ = std::move(t).value();
    auto r = ts::gfx::Renderer::create(ctx(), *target_, k_);
    ASSERT_TRUE(r.ok()) << r.message();
    renderer_ = std::move(r).value();
    auto ramp =
        renderer_->addTransferFunction({{glm::vec4(1, 0.5f, 0.2f, 0), glm::vec4(0.2f, 0.6f, 1, 0.2f)}});
    ASSERT_TRUE(ramp.ok()) << ramp.message();
    ramp_ = *ramp;
  }
  // The volume in an oblique box filling most of the view; nullopt: no volume drawn.
  cv::Mat draw(std::optional<ts::gfx::VolumeHandle> volume, VolumeMode mode) {
    ts::gfx::FrameContent f;
    if (volume) {
      ts::gfx::VolumeDraw d;
      d.volume = *volume;
      d.boxToCamera = glm::translate(glm::mat4(1.0f), {0, 0, 150}) *
                      glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(0.3f, 1, 0.2f))) *
                      glm::scale(glm::mat4(1.0f), {80, 60, 70});
      d.mode = mode;
      d.window = {0, 1000};
      d.transfer = ramp_;
      f.volumes.push_back(d);
    }
    auto img = renderer_->renderAndRead(f);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.message());
    return img.ok() ? *img : cv::Mat();
  }
  static bool same(const cv::Mat& a, const cv::Mat& b) {
    return !a.empty() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0;
  }
  ts::gfx::Intrinsics k_;
  std::unique_ptr<ts::gfx::OffscreenTarget> target_;
  std::unique_ptr<ts::gfx::Renderer> renderer_;
  ts::gfx::TransferHandle ramp_ = 0;
};

TEST_F(VolumeStreamTest, FramesGoOnWhileTheSlabsGoUp) {
  const cv::Mat empty = draw(std::nullopt, VolumeMode::Mip);
  renderer_->markWarm();
  const std::uint64_t before = renderer_->framesRendered();
  auto h = renderer_->beginVolumeUpload(prepared(cubeVolume()), {.slabBytes = kEightSlices});
  ASSERT_TRUE(h.ok()) << h.message();
  EXPECT_FALSE(renderer_->volumeReady(*h));
  std::uint64_t framesWithout = 0;
  cv::Mat last;
  while (!renderer_->volumeReady(*h) && renderer_->framesRendered() - before < 4 * kFramesBeforeReady) {
    last = draw(*h, VolumeMode::Mip);
    if (!renderer_->volumeReady(*h)) {
      ++framesWithout;
      EXPECT_TRUE(same(last, empty)) << "frame " << framesWithout << " drew the volume before it was up";
    }
  }
  EXPECT_EQ(framesWithout, kFramesBeforeReady);
  ASSERT_TRUE(renderer_->volumeReady(*h));
  // The frame that copied the last slab draws the volume.
  EXPECT_GT(cv::countNonZero(last.reshape(1) > 0), 1000);
  EXPECT_EQ(renderer_->lateAllocations(), 0u);
  EXPECT_EQ(renderer_->uploadsAfterWarmUp(), 1u);  // the asked upload, counted apart
}

TEST_F(VolumeStreamTest, StreamedVolumeDrawsAsOneUploadedAtOnce) {
  auto direct = renderer_->addVolume(oddVolume());
  ASSERT_TRUE(direct.ok()) << direct.message();
  auto streamed = renderer_->beginVolumeUpload(prepared(oddVolume()), {.slabBytes = 4000});
  ASSERT_TRUE(streamed.ok()) << streamed.message();
  std::uint64_t frames = 0;
  while (!renderer_->volumeReady(*streamed) && frames < 200) {
    (void)draw(std::nullopt, VolumeMode::Mip);
    ++frames;
  }
  ASSERT_TRUE(renderer_->volumeReady(*streamed));
  // 233 100 bytes of voxels at most 4000 a frame: 59 frames at least; rows are never split, and
  // a slab stops at a slice's end or when the next row does not fit, so well under twice that.
  EXPECT_GE(frames, 59u);
  EXPECT_LT(frames, 2 * 59u);
  for (const auto mode : {VolumeMode::Mip, VolumeMode::Direct, VolumeMode::Iso}) {
    const cv::Mat a = draw(*direct, mode), b = draw(*streamed, mode);
    ASSERT_FALSE(a.empty());
    EXPECT_GT(cv::countNonZero(a.reshape(1) > 0), 1000) << "mode " << static_cast<int>(mode);
    EXPECT_TRUE(same(a, b)) << "mode " << static_cast<int>(mode) << ": max difference "
                            << cv::norm(a, b, cv::NORM_INF);
  }
}

// A frame that fails before its submission (a draw of an unknown handle) copies nothing: its
// slabs go up with the next frame, and the volume is complete when drawn.
TEST_F(VolumeStreamTest, AFailedFrameGivesItsSlabsBack) {
  auto direct = renderer_->addVolume(cubeVolume());
  ASSERT_TRUE(direct.ok()) << direct.message();
  auto h = renderer_->beginVolumeUpload(prepared(cubeVolume()), {.slabBytes = kEightSlices});
  ASSERT_TRUE(h.ok()) << h.message();
  for (std::uint64_t i = 0; i + 1 < kFramesBeforeReady; ++i) (void)draw(std::nullopt, VolumeMode::Mip);
  ts::gfx::FrameContent bad;
  bad.volumes.emplace_back().volume = 99;
  EXPECT_FALSE(renderer_->render(bad).ok());
  (void)draw(std::nullopt, VolumeMode::Mip);  // the last slab of voxels, again
  EXPECT_FALSE(renderer_->volumeReady(*h));
  (void)draw(std::nullopt, VolumeMode::Mip);  // the block grid
  ASSERT_TRUE(renderer_->volumeReady(*h));
  const cv::Mat a = draw(*direct, VolumeMode::Mip), b = draw(*h, VolumeMode::Mip);
  EXPECT_GT(cv::countNonZero(a.reshape(1) > 0), 1000);
  EXPECT_TRUE(same(a, b)) << "max difference " << cv::norm(a, b, cv::NORM_INF);
}

TEST_F(VolumeStreamTest, RendererDestroyedMidUploadIsClean) {
  auto h = renderer_->beginVolumeUpload(prepared(cubeVolume()), {.slabBytes = kEightSlices});
  ASSERT_TRUE(h.ok()) << h.message();
  for (int i = 0; i < 3; ++i) (void)draw(*h, VolumeMode::Mip);
  EXPECT_FALSE(renderer_->volumeReady(*h));
  renderer_.reset();  // frames in flight, slabs half copied: the fixture checks validation
}

TEST_F(VolumeStreamTest, RefusesAnEmptyBudgetAndABadVolume) {
  EXPECT_FALSE(renderer_->beginVolumeUpload(prepared(cubeVolume()), {.slabBytes = 0}).ok());
  VolumeData bad;
  bad.nx = bad.ny = bad.nz = 4;
  bad.voxels.resize(10);
  auto p = ts::gfx::prepareVolume(bad);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.message().find("needs 64"), std::string::npos) << p.message();
}

}  // namespace
