// `toolsight track --overlay OUT.mp4` through the binary (issue 14 §4): the
// input frames with the tracked marker, shaft line, depth and confidence drawn
// by the engine (off-screen, under validation), one output frame per input
// frame; refusals are one line, exit 2, nothing written (docs/OUTPUTS.md).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>
#include <sstream>

#include "analytic_endoscope.hpp"
#include "cli_fixture.hpp"

namespace fs = std::filesystem;
namespace tt = ts::vision::testing;
using ts::testing::CliFolder;

namespace {

constexpr int kFrames = 5;
const Eigen::Vector3d kTowardsEntry = Eigen::Vector3d(-1, -0.6, -0.5).normalized();

// The strip centre in frame i: a slow move right at 60 mm (the camera is cli_fixture's cam.yml).
Eigen::Vector3d stripCentre(int i) { return {-4.0 + 1.5 * i, 2.0, 60.0}; }

// The pinhole projection of cam.yml (fx = fy = 500, centre (319.5, 239.5), no distortion).
cv::Point2d project(const Eigen::Vector3d& p) {
  return {500 * p.x() / p.z() + 319.5, 500 * p.y() / p.z() + 239.5};
}

// Pixels clearly of the marker green (kToolMarkerColour, 0.3/1.0/0.4 at alpha 0.9) in a square around `at`.
int greenPixels(const cv::Mat& bgr, cv::Point2d at, int half) {
  int n = 0;
  for (int y = static_cast<int>(at.y) - half; y <= static_cast<int>(at.y) + half; ++y)
    for (int x = static_cast<int>(at.x) - half; x <= static_cast<int>(at.x) + half; ++x) {
      if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) continue;
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      n += p[1] > 170 && p[1] > p[2] + 70 && p[1] > p[0] + 70;
    }
  return n;
}

class TrackOverlay : public CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    fs::create_directories(path("frames"));
    for (int i = 0; i < kFrames; ++i) {
      tt::AnalyticScene sc;
      tt::AnalyticTool t;
      t.tip = stripCentre(i);
      t.towardsEntry = kTowardsEntry;
      sc.tools = {t};
      sc.seed = static_cast<std::uint32_t>(i + 1);
      images_.push_back(tt::renderAnalytic(sc));
      cv::imwrite(p("frames/f" + std::to_string(i) + ".png"), images_.back());
    }
  }
  std::vector<std::string> track(const std::string& overlay) const {
    return {"track",      "frames", "--calibration", "cam.yml",   "--tools",
            "tools.toml", "--out",  "track.csv",     "--overlay", overlay};
  }
  std::vector<cv::Mat> images_;
};

TEST_F(TrackOverlay, WritesOneFramePerInputWithTheMarkerAndShaftDrawn) {
  if (!cv::videoio_registry::hasBackend(cv::CAP_FFMPEG)) GTEST_SKIP() << "OpenCV has no FFmpeg backend here";
  const auto r = run(track("out/overlay.mp4"));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(path("out/overlay.mp4"))) << r.err;
  for (const std::string& e : entries()) EXPECT_EQ(e.find(".part"), std::string::npos) << e;

  cv::VideoCapture video(p("out/overlay.mp4"), cv::CAP_FFMPEG);
  ASSERT_TRUE(video.isOpened());
  std::vector<cv::Mat> decoded;
  for (cv::Mat f; video.read(f);) decoded.push_back(f.clone());
  ASSERT_EQ(decoded.size(), static_cast<std::size_t>(kFrames));
  for (const cv::Mat& f : decoded) EXPECT_EQ(f.size(), cv::Size(640, 480));

  // The last frame: the tracker reports the tool (track.csv), so its ring is drawn around the strip
  // centre and its shaft line runs towards the entry; none of that green is in the input frame.
  std::istringstream csv(read("track.csv"));
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  ASSERT_EQ(last.rfind(std::to_string(kFrames - 1) + ",", 0), 0u) << last;
  ASSERT_NE(last.find(",grasper,1,"), std::string::npos) << last;
  const cv::Point2d strip = project(stripCentre(kFrames - 1));
  const int ringSearchPx = 30;  // the ring's radius is max(6, 0.6 breadth), breadth ~42 px at 60 mm
  EXPECT_GE(greenPixels(decoded.back(), strip, ringSearchPx), 40);
  EXPECT_EQ(greenPixels(images_.back(), strip, ringSearchPx), 0);
  // Beyond the ring, on the true shaft (the measured axis is within a degree: a few px here).
  for (const double alongMm : {10.0, 20.0}) {
    const cv::Point2d onShaft = project(stripCentre(kFrames - 1) + alongMm * kTowardsEntry);
    EXPECT_GE(greenPixels(decoded.back(), onShaft, 4), 3) << alongMm << " mm along the shaft";
    EXPECT_EQ(greenPixels(images_.back(), onShaft, 4), 0);
  }
  // Away from the tool and its label: the video as it came in (no overlay drawn there).
  EXPECT_EQ(greenPixels(decoded.back(), {560, 400}, 30), 0);
}

TEST_F(TrackOverlay, RefusesAnInputAWrongExtensionAndAFolder) {
  write("v.mp4", "a video");
  fs::create_directories(path("dir.mp4"));
  const auto before = entries();
  const auto refused = [&](const std::vector<std::string>& args, const std::string& message) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "error: " + message + "\n");
    EXPECT_EQ(entries(), before) << "something was written";
  };
  refused({"track", "v.mp4", "--calibration", "cam.yml", "--tools", "tools.toml", "--overlay", "./v.mp4"},
          "./v.mp4: is also an input (INPUT)");
  // Where mp4v is missing, the overlay is PNG frames in frames/: that would be the input folder.
  refused(track("frames.mp4"), "frames: is also an input (INPUT)");
  refused(track("overlay.avi"),
          "overlay.avi: an MPEG-4 video (mp4v) is written, so the name must end in .mp4");
  refused(track("dir.mp4"), "dir.mp4: is a folder, expected a file name");
  EXPECT_EQ(read("v.mp4"), "a video");
}

// A failure after frames were drawn (a frame of another size) leaves neither the video nor its temporary.
TEST_F(TrackOverlay, AFailureMidwayLeavesNothing) {
  cv::imwrite(p("frames/f9.png"), cv::Mat(240, 320, CV_8UC3, cv::Scalar(40, 40, 120)));
  const auto before = entries();
  const auto r = run(track("overlay.mp4"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: frames: frame " + std::to_string(kFrames) + " is 320x240, the calibration is 640x480\n");
  EXPECT_EQ(entries(), before) << "something was left";
}

}  // namespace
