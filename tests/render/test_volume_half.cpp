// The half-resolution volume march with edge-aware upsampling (the default)
// against the reference, one ray per pixel, on the phantom CT and MR at
// 320x240 over video: every mode and transfer-function preset, three box poses. What "no
// artefacts" means here: the two frames agree to within a few grey levels
// nearly everywhere (the blend smooths noise finer than two pixels), and a
// visible difference is at most an isolated pixel, never an edge or a patch.
#include <gtest/gtest.h>

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/core.hpp>

#include "app/render/volume_source.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "scans/phantom.hpp"
#include "vulkan_fixture.hpp"

namespace {

using ts::gfx::VolumeMode;
using ts::scans::TransferPreset;

class VolumeHalfResolution : public ts::testing::VulkanTest {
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
    auto ct = renderer_->addVolume(ts::render::toVolumeData(ts::scans::phantom::ctVolume()));
    ASSERT_TRUE(ct.ok()) << ct.message();
    ct_ = *ct;
    auto mr = renderer_->addVolume(ts::render::toVolumeData(ts::scans::phantom::mrVolume()));
    ASSERT_TRUE(mr.ok()) << mr.message();
    mr_ = *mr;
    video_ = cv::Mat(240, 320, CV_8UC3, cv::Scalar(70, 90, 170));
  }
  cv::Mat draw(ts::gfx::VolumeDraw d, bool half) {
    ts::gfx::FrameContent f;
    f.video = &video_;
    d.halfResolution = half;
    f.volumes.push_back(d);
    auto img = renderer_->renderAndRead(f);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.message());
    return img.ok() ? *img : cv::Mat();
  }
  ts::gfx::Intrinsics k_;
  std::unique_ptr<ts::gfx::OffscreenTarget> target_;
  std::unique_ptr<ts::gfx::Renderer> renderer_;
  ts::gfx::VolumeHandle ct_ = 0, mr_ = 0;
  cv::Mat video_;
};

glm::mat4 boxPose(glm::vec3 t, glm::vec3 rotDeg, glm::vec3 size) {
  return glm::translate(glm::mat4(1.0f), t) *
         glm::rotate(glm::mat4(1.0f), glm::radians(rotDeg.z), glm::vec3(0, 0, 1)) *
         glm::rotate(glm::mat4(1.0f), glm::radians(rotDeg.y), glm::vec3(0, 1, 0)) *
         glm::rotate(glm::mat4(1.0f), glm::radians(rotDeg.x), glm::vec3(1, 0, 0)) *
         glm::scale(glm::mat4(1.0f), size);
}

TEST_F(VolumeHalfResolution, MatchesOneRayPerPixel) {
  struct Case {
    const char* name;
    bool mr;
    VolumeMode mode;
    TransferPreset preset;  // direct volume rendering
    float iso, centre, width;
  };
  const Case cases[] = {
      {"CT MIP", false, VolumeMode::Mip, TransferPreset::CtBone, 0, 300, 1400},
      {"CT DVR bone", false, VolumeMode::Direct, TransferPreset::CtBone, 0, 0, 1},
      {"CT DVR soft tissue", false, VolumeMode::Direct, TransferPreset::CtSoftTissue, 0, 0, 1},
      {"CT iso 250 HU", false, VolumeMode::Iso, TransferPreset::CtBone, 250, 0, 1},
      {"MR DVR", true, VolumeMode::Direct, TransferPreset::Mr, 0, 900, 1400},
      {"MR MIP", true, VolumeMode::Mip, TransferPreset::Mr, 0, 900, 1400}};
  const glm::mat4 poses[] = {boxPose({0, 0, 300}, {-70, 20, 0}, {190, 190, 72}),
                             boxPose({10, -5, 260}, {-100, -35, 15}, {190, 190, 72}),
                             boxPose({-10, 5, 240}, {0, 0, 0}, {190, 190, 72})};
  for (const Case& c : cases) {
    const ts::scans::TransferTable table = ts::scans::transferPreset(c.preset);
    auto transfer = renderer_->addTransferFunction(ts::render::toTransferFunction(table));
    ASSERT_TRUE(transfer.ok()) << transfer.message();
    for (std::size_t p = 0; p < std::size(poses); ++p) {
      ts::gfx::VolumeDraw d;
      d.volume = c.mr ? mr_ : ct_;
      d.boxToCamera = poses[p];
      d.mode = c.mode;
      d.transfer = *transfer;
      const ts::scans::Window display{c.centre, c.width};
      d.window =
          ts::render::toValueWindow(c.mode == VolumeMode::Direct ? ts::scans::transferWindow(table, display)
                                                                 : ts::scans::valueRange(display));
      d.isoValue = c.iso;
      const cv::Mat half = draw(d, true), full = draw(d, false);
      ASSERT_FALSE(half.empty());
      ASSERT_FALSE(full.empty());
      cv::Mat diff;
      cv::absdiff(half, full, diff);
      diff = diff.reshape(1);
      double maxDiff = 0;
      cv::minMaxLoc(diff, nullptr, &maxDiff);
      const double over2 = cv::countNonZero(diff > 2) / static_cast<double>(diff.total());
      const double over8 = cv::countNonZero(diff > 8) / static_cast<double>(diff.total());
      const cv::Scalar meanDiff = cv::mean(diff);
      cv::Mat changed;
      cv::absdiff(full, video_, changed);
      const double covered = cv::countNonZero(changed.reshape(1) > 0) / static_cast<double>(diff.total());
      std::printf(
          "%-20s pose %zu: covered %.2f, mean |diff| %.3f, > 2 levels %.4f, > 8 levels %.5f, max %.0f\n",
          c.name, p, covered, meanDiff[0], over2, over8, maxDiff);
      const std::string what = std::string(c.name) + " pose " + std::to_string(p);
      EXPECT_GT(covered, 0.05) << what << ": the volume should be visible";
      // Interpolated noise: small differences on a few per cent of the pixels at most.
      EXPECT_LE(meanDiff[0], 0.25) << what;
      EXPECT_LE(over2, 0.02) << what;
      // Visible differences: isolated pixels only (a structure thinner than the ray
      // spacing that no ray of the 4x4 caught), never a line or a patch: at most 15
      // of the 76800 pixels.
      EXPECT_LE(over8, 15.0 / (320.0 * 240.0)) << what;
    }
  }
}

}  // namespace
