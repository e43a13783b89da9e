// Golden frames (issue 2 §5): every scene in tests/scenes/ rendered off-screen
// on lavapipe with validation, compared with tests/golden/<name>.png under the
// tolerance in tests/golden/<name>.json. Failures leave
// <build>/golden-failures/<name>.{actual,diff}.png.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "app/render/scene_render.hpp"
#include "app/scene/scene.hpp"
#include "golden_compare.hpp"
#include "vulkan_fixture.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kScenes = fs::path(TOOLSIGHT_SOURCE_DIR) / "tests" / "scenes";
const fs::path kGolden = fs::path(TOOLSIGHT_SOURCE_DIR) / "tests" / "golden";
const fs::path kFailures = fs::path(TOOLSIGHT_BINARY_DIR) / "golden-failures";

// The scene names (file stems), found at run time; the CMake glob makes a new
// scene file rebuild this test so that CTest discovers it.
std::vector<std::string> sceneNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kScenes, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string paramName(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

cv::Mat render(ts::gfx::Context& ctx, const std::string& name) {
  auto scene = ts::scene::loadScene(kScenes / (name + ".json"));
  if (!scene) {
    ADD_FAILURE() << scene.message();
    return {};
  }
  auto frame = ts::render::renderScene(ctx, *scene);
  if (!frame) {
    ADD_FAILURE() << name << ": " << frame.message();
    return {};
  }
  EXPECT_EQ(frame->cols, scene->width);
  EXPECT_EQ(frame->rows, scene->height);
  EXPECT_EQ(frame->type(), CV_8UC3);
  return *frame;
}

class GoldenFrame : public ts::testing::VulkanTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GoldenFrame, MatchesReference) {
  const cv::Mat frame = render(ctx(), GetParam());
  ASSERT_FALSE(frame.empty());
  EXPECT_TRUE(ts::testing::matchesGolden(frame, kGolden, GetParam(), kFailures));
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenFrame, ::testing::ValuesIn(sceneNames()), paramName);

TEST(GoldenFiles, AtLeastTenScenes) { EXPECT_GE(sceneNames().size(), 10u) << kScenes; }

TEST(GoldenFiles, EveryReferenceBelongsToASceneAndHasATolerance) {
  const auto names = sceneNames();
  for (const auto& e : fs::directory_iterator(kGolden)) {
    const std::string stem = e.path().stem().string();
    const std::string ext = e.path().extension().string();
    if (e.is_directory()) continue;  // other suites' references (e.g. scanview/)
    if (ext != ".png" && ext != ".json") {
      ADD_FAILURE() << e.path() << ": unexpected file in tests/golden/";
      continue;
    }
    EXPECT_TRUE(std::binary_search(names.begin(), names.end(), stem))
        << e.path() << ": no scene tests/scenes/" << stem << ".json (stale reference?)";
    if (ext == ".json") {
      auto t = ts::testing::readTolerance(e.path());
      EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.message());
    }
  }
}

// --- The comparison can fail -------------------------------------------------
// The golden test is only worth something if a wrong frame fails it. These take
// a correct render of the scene with every layer kind, break it on purpose, and
// check that the same matchesGolden() the golden tests use rejects it.

const std::string kProbe = "12_full_frame";
const fs::path kSelfTestFailures = fs::path(TOOLSIGHT_BINARY_DIR) / "golden-selftest";

class GoldenCompareCanFail : public ts::testing::VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    // One folder per test: ctest runs these in parallel.
    dir_ = kSelfTestFailures / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    frame_ = render(ctx(), kProbe);
    ASSERT_FALSE(frame_.empty());
    auto t = ts::testing::readTolerance(kGolden / (kProbe + ".json"));
    ASSERT_TRUE(t.ok()) << t.message();
    tolerance_ = *t;
    // The unbroken frame passes, so a failure below is the perturbation's doing.
    ASSERT_TRUE(ts::testing::matchesGolden(frame_, kGolden, kProbe, dir_));
  }
  cv::Mat frame_;
  ts::testing::GoldenTolerance tolerance_;
  fs::path dir_;
};

TEST_F(GoldenCompareCanFail, OneWrongTenByTenBlockFailsAndLeavesActualAndDiffImages) {
  const cv::Rect block(300, 200, 10, 10);
  cv::Mat broken = frame_.clone();
  cv::Mat roi = broken(block);
  cv::bitwise_xor(roi, cv::Scalar::all(128), roi);  // every channel of every block pixel moves by 128 levels

  const auto r = ts::testing::matchesGolden(broken, kGolden, kProbe, dir_);
  EXPECT_FALSE(r);
  const std::string msg = r.message();
  const fs::path actualPath = dir_ / (kProbe + ".actual.png");
  const fs::path diffPath = dir_ / (kProbe + ".diff.png");
  EXPECT_NE(msg.find(actualPath.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find(diffPath.string()), std::string::npos) << msg;

  // The actual image is the broken frame, pixel for pixel.
  OIIO::ImageBuf actual(actualPath.string());
  ASSERT_TRUE(actual.read(0, 0, true, OIIO::TypeDesc::UINT8)) << actualPath << ": " << actual.geterror();
  const auto same = OIIO::ImageBufAlgo::compare(actual, ts::testing::toImageBuf(broken), 0.0f, 0.0f);
  EXPECT_EQ(same.nfail, 0u);

  // The diff image is dark outside the block and lit inside it.
  OIIO::ImageBuf diff(diffPath.string());
  ASSERT_TRUE(diff.read(0, 0, true, OIIO::TypeDesc::UINT8)) << diffPath << ": " << diff.geterror();
  ASSERT_EQ(diff.spec().width, frame_.cols);
  ASSERT_EQ(diff.spec().height, frame_.rows);
  int litInside = 0, litOutside = 0;
  for (int y = 0; y < frame_.rows; ++y)
    for (int x = 0; x < frame_.cols; ++x) {
      float px[3];
      diff.getpixel(x, y, px, 3);
      const bool lit = std::max({px[0], px[1], px[2]}) > 0.0f;
      (block.contains(cv::Point(x, y)) ? litInside : litOutside) += lit ? 1 : 0;
    }
  EXPECT_EQ(litInside, block.area());
  EXPECT_EQ(litOutside, 0);
}

TEST_F(GoldenCompareCanFail, SmallShiftOfEveryPixelFailsOnTheFailingFraction) {
  // +3 levels everywhere: under max_abs_diff, but every pixel over fail_threshold.
  ASSERT_LT(tolerance_.failThreshold, 3.0 / 255.0);
  ASSERT_GE(tolerance_.maxAbsDiff, 3.0 / 255.0);
  cv::Mat shifted;
  cv::add(frame_, cv::Scalar::all(3), shifted);
  const auto r = ts::testing::matchesGolden(shifted, kGolden, kProbe, dir_);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("fraction"), std::string::npos) << r.message();
}

// The other side of the tolerance: a few pixels over fail_threshold (but under
// max_abs_diff), far fewer than max_failing_fraction allows, pass.
TEST(GoldenCompareTolerance, FewPixelsOverTheThresholdPass) {
  const ts::testing::GoldenTolerance t{0.02, 0.0005, 0.006};
  cv::Mat reference(240, 320, CV_8UC3, cv::Scalar(90, 120, 200));
  cv::Mat actual = reference.clone();
  for (int i = 0; i < 10; ++i)
    actual.at<cv::Vec3b>(20 + 7 * i, 30 + 11 * i) += cv::Vec3b(3, 3, 3);  // 3 levels > 0.006
  const auto v =
      ts::testing::compareToReference(ts::testing::toImageBuf(actual), ts::testing::toImageBuf(reference), t);
  EXPECT_TRUE(v.passed) << v.summary;
  // ... while 6 levels (over max_abs_diff, 5.1 levels) on the same pixels fail.
  for (int i = 0; i < 10; ++i)
    actual.at<cv::Vec3b>(20 + 7 * i, 30 + 11 * i) += cv::Vec3b(3, 3, 3);  // now 6 levels
  const auto w =
      ts::testing::compareToReference(ts::testing::toImageBuf(actual), ts::testing::toImageBuf(reference), t);
  EXPECT_FALSE(w.passed) << w.summary;
}

TEST_F(GoldenCompareCanFail, OtherSizeFails) {
  cv::Mat half;
  cv::resize(frame_, half, frame_.size() / 2, 0, 0, cv::INTER_AREA);
  const auto r = ts::testing::matchesGolden(half, kGolden, kProbe, dir_);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("size differs"), std::string::npos) << r.message();
}

TEST(GoldenCompare, MissingReferenceFailsAndSaysHowToCreateIt) {
  const fs::path empty = fs::path(TOOLSIGHT_BINARY_DIR) / "golden-selftest-empty";
  fs::remove_all(empty);
  fs::create_directories(empty);
  const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  const auto r = ts::testing::matchesGolden(frame, empty, "no_such_scene", kSelfTestFailures);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("tools/update-golden"), std::string::npos) << r.message();
  EXPECT_TRUE(fs::exists(kSelfTestFailures / "no_such_scene.actual.png"));
}

}  // namespace
