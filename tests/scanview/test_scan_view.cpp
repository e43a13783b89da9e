// The scan view: navigation, labels and orientation letters as numbers and
// strings, then golden frames of a CT slice and an X-ray drawn off-screen.
#include <gtest/gtest.h>

#include "app/scanview/scan_view.hpp"
#include "engine/offscreen_target.hpp"
#include "golden_compare.hpp"
#include "scans/phantom.hpp"
#include "vulkan_fixture.hpp"

namespace {

using ts::scanview::ScanView;

TEST(OrientationLetters, FollowLps) {
  EXPECT_EQ(ts::scanview::orientationLetters({1, 0, 0}), "L");
  EXPECT_EQ(ts::scanview::orientationLetters({-1, 0, 0}), "R");
  EXPECT_EQ(ts::scanview::orientationLetters({0, 1, 0}), "P");
  EXPECT_EQ(ts::scanview::orientationLetters({0, 0, -1}), "I");
  EXPECT_EQ(ts::scanview::orientationLetters({0.8, -0.6, 0}), "LA");  // oblique: strongest first
}

TEST(ScanView, NavigatesSlicesInPositionOrder) {
  ScanView view;
  ASSERT_TRUE(view.openVolume(ts::scans::phantom::ctVolume(), "20261201").ok());
  EXPECT_EQ(view.count(), ts::scans::phantom::kCtSlices);
  EXPECT_EQ(view.positionLabel(), "slice 49/96");
  view.next();
  EXPECT_EQ(view.positionLabel(), "slice 50/96");
  for (int i = 0; i < 200; ++i) view.next();
  EXPECT_EQ(view.positionLabel(), "slice 96/96");  // stops at the last
  for (int i = 0; i < 200; ++i) view.previous();
  EXPECT_EQ(view.positionLabel(), "slice 1/96");
  const auto letters = view.edgeLetters();  // axial LPS: columns to patient left, rows to posterior
  EXPECT_EQ(letters[0], "R");
  EXPECT_EQ(letters[1], "L");
  EXPECT_EQ(letters[2], "A");
  EXPECT_EQ(letters[3], "P");
  EXPECT_NE(view.titleLabel().find("CT"), std::string::npos);
  EXPECT_NE(view.titleLabel().find("2026-12-01"), std::string::npos);
  view.setWindow({40, 400});
  EXPECT_DOUBLE_EQ(view.window().width, 400);
  const cv::Mat img = view.currentImage();
  EXPECT_EQ(img.cols, static_cast<int>(ts::scans::phantom::kCtSize));
  view.close();
  EXPECT_FALSE(view.isOpen());
  EXPECT_EQ(view.positionLabel(), "");
}

TEST(ScanView, CommandsStepAndWindow) {
  ScanView view;
  view.apply(ts::scanview::ScanCommand::Next);  // nothing open: no effect, no crash
  EXPECT_FALSE(view.isOpen());
  ASSERT_TRUE(view.openVolume(ts::scans::phantom::ctVolume(), "20261201").ok());
  const auto opened = view.window();
  const std::size_t start = view.index();
  view.apply(ts::scanview::ScanCommand::Next);
  view.apply(ts::scanview::ScanCommand::Next);
  view.apply(ts::scanview::ScanCommand::Previous);
  EXPECT_EQ(view.index(), start + 1);
  view.apply(ts::scanview::ScanCommand::WiderWindow);
  EXPECT_DOUBLE_EQ(view.window().width, opened.width * 1.25);
  view.apply(ts::scanview::ScanCommand::NarrowerWindow);
  view.apply(ts::scanview::ScanCommand::NarrowerWindow);
  EXPECT_DOUBLE_EQ(view.window().width, opened.width / 1.25);
  view.apply(ts::scanview::ScanCommand::LevelUp);
  EXPECT_DOUBLE_EQ(view.window().centre, opened.centre + 0.1 * opened.width / 1.25);
  view.apply(ts::scanview::ScanCommand::LevelDown);
  view.apply(ts::scanview::ScanCommand::LevelDown);
  EXPECT_LT(view.window().centre, opened.centre);
  view.apply(ts::scanview::ScanCommand::ResetWindow);
  EXPECT_DOUBLE_EQ(view.window().centre, opened.centre);
  EXPECT_DOUBLE_EQ(view.window().width, opened.width);
  EXPECT_EQ(view.index(), start + 1);  // the window reset leaves the slice alone
}

TEST(ScanView, XRayImagesAreCountedAsImages) {
  ScanView view;
  ASSERT_TRUE(view.openImages(ts::scans::phantom::dxImages()).ok());
  EXPECT_EQ(view.positionLabel(), "image 1/3");
  view.next();
  EXPECT_EQ(view.positionLabel(), "image 2/3");
  EXPECT_FALSE(view.currentImage().empty());
}

// `scan view --slice N`: any slice or image by its 0-based index; past the
// last is an error that leaves the view where it was.
TEST(ScanView, ShowsTheSliceOrImageAsked) {
  ScanView view;
  ASSERT_TRUE(view.openVolume(ts::scans::phantom::ctVolume(), "20261201").ok());
  ASSERT_TRUE(view.show(0).ok());
  EXPECT_EQ(view.positionLabel(), "slice 1/96");
  ASSERT_TRUE(view.show(95).ok());
  EXPECT_EQ(view.positionLabel(), "slice 96/96");
  const ts::Status past = view.show(96);
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.message(), "slice 96 out of range (the series has 96 slices)");
  EXPECT_EQ(view.positionLabel(), "slice 96/96");

  ASSERT_TRUE(view.openImages(ts::scans::phantom::dxImages()).ok());
  ASSERT_TRUE(view.show(2).ok());
  EXPECT_EQ(view.positionLabel(), "image 3/3");
  const ts::Status none = view.show(3);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.message(), "image 3 out of range (the series has 3 images)");
}

class ScanViewRender : public ts::testing::VulkanTest {
 protected:
  cv::Mat draw(const ScanView& view) {
    auto target = ts::gfx::OffscreenTarget::create(ctx(), {320, 240});
    EXPECT_TRUE(target.ok());
    ts::gfx::Intrinsics k;
    k.width = 320;
    k.height = 240;
    auto renderer = ts::gfx::Renderer::create(ctx(), **target, k);
    EXPECT_TRUE(renderer.ok());
    cv::Mat canvas;
    ts::gfx::FrameContent frame;
    view.compose(320, 240, canvas, frame);
    auto img = (*renderer)->renderAndRead(frame);
    EXPECT_TRUE(img.ok());
    return img.ok() ? *img : cv::Mat();
  }
  const std::string golden = std::string(TOOLSIGHT_SOURCE_DIR) + "/tests/golden/scanview";
  const std::string failures = std::string(TOOLSIGHT_BINARY_DIR) + "/golden-failures";
};

TEST_F(ScanViewRender, CtSliceGolden) {
  ScanView view;
  ASSERT_TRUE(view.openVolume(ts::scans::phantom::ctVolume(), "20261201").ok());
  view.setWindow({40, 400});
  EXPECT_TRUE(ts::testing::matchesGolden(draw(view), golden, "ct_slice", failures));
}

TEST_F(ScanViewRender, XRayGolden) {
  ScanView view;
  ASSERT_TRUE(view.openImages(ts::scans::phantom::dxImages()).ok());
  view.next();
  EXPECT_TRUE(ts::testing::matchesGolden(draw(view), golden, "dx_lateral", failures));
}

}  // namespace
