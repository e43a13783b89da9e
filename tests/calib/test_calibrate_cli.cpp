// `toolsight calibrate` end to end: the binary on rendered PNGs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "app/camera/camera_file.hpp"
#include "cli_run.hpp"
#include "synthetic_views.hpp"

namespace ts::calib {
namespace {

using testing::truthCamera;
using testing::truthRenderer;

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// 12 chessboard views as PNGs plus one image without the board.
class CalibrateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g_images = new std::filesystem::path(testing::scratchDir("cli_images"));
    const auto board = testing::chessboard9x6();
    int i = 0;
    for (const auto& pose : testing::coveragePoses(board, truthCamera(), 1.0)) {
      char name[32];
      std::snprintf(name, sizeof name, "view%02d.png", i);
      cv::imwrite(
          (*g_images / name).string(),
          truthRenderer().render(board, pose, testing::noisyOptions(static_cast<std::uint32_t>(60 + i))));
      ++i;
    }
    cv::imwrite((*g_images / "zz_blank.png").string(),
                truthRenderer().renderWhite(testing::noisyOptions(99)));
  }
  static void TearDownTestSuite() {
    delete g_images;
    g_images = nullptr;
  }
  static std::string image(int i) {
    char name[32];
    std::snprintf(name, sizeof name, "view%02d.png", i);
    return "'" + (*g_images / name).string() + "'";
  }
  static std::filesystem::path* g_images;
};
std::filesystem::path* CalibrateCli::g_images = nullptr;

TEST_F(CalibrateCli, DirectoryOfChessboardImages) {
  const auto dir = testing::scratchDir("cli_ok");
  const auto cam = dir / "cam.yml";
  const CliRun r = runToolsight(dir, "calibrate --pattern chessboard --board 9x6 --square 10 --out '" +
                                         cam.string() + "' '" + g_images->string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("zz_blank.png: chessboard 9x6 not found, skipped"), std::string::npos) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.out.find("12 of 13 images used"), std::string::npos) << r.out;
  auto m = camera::loadCameraModel(cam);
  ASSERT_TRUE(m.ok()) << m.message();
  const camera::CameraModel t = truthCamera();
  EXPECT_NEAR(m->fx, t.fx, 0.005 * t.fx);
  EXPECT_NEAR(m->fy, t.fy, 0.005 * t.fy);
  EXPECT_NEAR(m->cx, t.cx, 1.0);
  EXPECT_NEAR(m->cy, t.cy, 1.0);
  EXPECT_LT(m->rms.value(), 0.3);
  EXPECT_EQ(m->views.value(), 12);
  EXPECT_EQ(m->width, 640);
}

TEST_F(CalibrateCli, VideoFile) {
  const auto dir = testing::scratchDir("cli_video");
  const auto clip = dir / "sweep.avi";
  {
    cv::VideoWriter writer(clip.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                           10.0, cv::Size(640, 480));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 12; ++i) {
      const cv::Mat frame = cv::imread(
          (*g_images / ("view" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".png")).string(),
          cv::IMREAD_COLOR);
      ASSERT_FALSE(frame.empty());
      writer.write(frame);
      writer.write(frame);  // every other frame is a duplicate, dropped by --every 2
    }
  }
  const auto cam = dir / "cam.yml";
  const CliRun r =
      runToolsight(dir, "calibrate --pattern chessboard --board 9x6 --square 10 --every 2 --out '" +
                            cam.string() + "' '" + clip.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  auto m = camera::loadCameraModel(cam);
  ASSERT_TRUE(m.ok()) << m.message();
  EXPECT_EQ(m->views.value(), 12);
  std::cout << "from MJPEG video: fx " << m->fx << " fy " << m->fy << " cx " << m->cx << " cy " << m->cy
            << " rms " << m->rms.value() << '\n';
  const camera::CameraModel t = truthCamera();
  EXPECT_NEAR(m->fx, t.fx, 0.005 * t.fx);
  EXPECT_NEAR(m->cx, t.cx, 1.0);
  EXPECT_NEAR(m->cy, t.cy, 1.0);
}

TEST_F(CalibrateCli, FewerThanFiveViewsFailsAndWritesNothing) {
  const auto dir = testing::scratchDir("cli_few");
  const auto cam = dir / "cam.yml";
  std::ofstream(cam) << "previous calibration";
  const CliRun r = runToolsight(dir, "calibrate --pattern chessboard --board 9x6 --square 10 --out '" +
                                         cam.string() + "' " + image(0) + " " + image(1) + " " + image(2) +
                                         " " + image(3) + " '" + (*g_images / "zz_blank.png").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: only 4 of 5 images show the chessboard 9x6; calibration needs at least 5\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(cam), "previous calibration");
}

TEST_F(CalibrateCli, ImagesOfDifferentSizesFail) {
  const auto dir = testing::scratchDir("cli_sizes");
  cv::imwrite((dir / "small.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(200)));
  const auto cam = dir / "cam.yml";
  const CliRun r =
      runToolsight(dir, "calibrate --pattern chessboard --board 9x6 --square 10 --out '" + cam.string() +
                            "' " + image(0) + " '" + (dir / "small.png").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + (dir / "small.png").string() + ": image is 320x240 but " +
                       (*g_images / "view00.png").string() + " is 640x480 (all images must have one size)\n");
  EXPECT_FALSE(std::filesystem::exists(cam));
}

TEST_F(CalibrateCli, UnreadableFileFails) {
  const auto dir = testing::scratchDir("cli_unreadable");
  std::ofstream(dir / "broken.png") << "not a png";
  const auto cam = dir / "cam.yml";
  const CliRun r =
      runToolsight(dir, "calibrate --pattern chessboard --board 9x6 --square 10 --out '" + cam.string() +
                            "' " + image(0) + " '" + (dir / "broken.png").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: " + (dir / "broken.png").string() + ": cannot read as an image\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(cam));
}

TEST_F(CalibrateCli, BadArgumentsFail) {
  const auto dir = testing::scratchDir("cli_args");
  const auto cam = dir / "cam.yml";
  CliRun r = runToolsight(dir, "calibrate --pattern chessboard --board 9by6 --square 10 --out '" +
                                   cam.string() + "' " + image(0));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --board: expected COLSxROWS such as 9x6, got '9by6'\n");
  r = runToolsight(dir, "calibrate --pattern circles --board 7x5 --square 15 --method thesis --out '" +
                            cam.string() + "' " + image(0));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --method thesis needs --depths (one depth in mm per image)\n");
  r = runToolsight(
      dir, "calibrate --pattern hexagons --board 7x5 --square 15 --out '" + cam.string() + "' " + image(0));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --pattern: expected chessboard, circles or asymmetric-circles, got 'hexagons'\n");
  r = runToolsight(dir, "calibrate --pattern circles --board 7x5 --square 15 --method zhang --out '" +
                            cam.string() + "' " + image(0));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --method: expected opencv or thesis, got 'zhang'\n");
  r = runToolsight(
      dir, "calibrate --pattern circles --board 7x5 --square 15 --method thesis --depths 30,x --out '" +
               cam.string() + "' " + image(0));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --depths: 'x' is not a depth in mm\n");
  EXPECT_FALSE(std::filesystem::exists(cam));
}

TEST(CalibrateCliThesis, PrintsTheTableAndTheComparison) {
  const auto dir = testing::scratchDir("cli_thesis");
  const camera::CameraModel cam = truthCamera();
  const BoardSpec grid{PatternKind::Circles, 6, 4, 5.0, 0.3};
  std::string args =
      "calibrate --pattern circles --board 6x4 --square 5 --method thesis --depths 30,40,50,60,70,80,90,100";
  const double tilts[][2] = {{6, -4}, {-5, 5}, {4, 6}, {-6, -3}, {5, -5}, {-4, 4}, {6, 3}, {-5, -6}};
  for (int i = 0; i < 8; ++i) {
    const double z = 30.0 + 10.0 * i;
    BoardRenderOptions o = testing::noisyOptions(static_cast<std::uint32_t>(80 + i));
    o.fov = camera::FovCircle{cam.cx, cam.cy, 300.0};
    const auto pose = testing::poseLookingAt(grid, cam, cam.cx, cam.cy, z, tilts[i][0], tilts[i][1], 0);
    const auto path = dir / ("z" + std::to_string(30 + 10 * i) + ".png");
    cv::imwrite(path.string(), truthRenderer().render(grid, pose, o));
    args += " '" + path.string() + "'";
  }
  const auto out = dir / "thesis.yml";
  const CliRun r = runToolsight(dir, args + " --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::cout << r.out;
  EXPECT_NE(r.out.find("depth_mm  spacing_px"), std::string::npos);
  EXPECT_NE(r.out.find("thesis - opencv: fx"), std::string::npos);
  auto m = camera::loadCameraModel(out);
  ASSERT_TRUE(m.ok()) << m.message();
  EXPECT_NEAR(m->fx, cam.fx, 0.02 * cam.fx);
  EXPECT_NEAR(m->cx, cam.cx, 1.0);
  EXPECT_NEAR(m->cy, cam.cy, 1.0);
  ASSERT_TRUE(m->fov.has_value());
  cv::FileStorage fs(out.string(), cv::FileStorage::READ);
  std::vector<double> depths;
  fs["thesis_depth_mm"] >> depths;
  EXPECT_EQ(depths.size(), 8U);
}

}  // namespace
}  // namespace ts::calib
