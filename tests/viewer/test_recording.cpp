// The recording's parts in-process (no GPU): stamps and switch states read back
// exactly, the printed configuration keeps what a replay needs, the camera
// file reads back the same camera, and an existing folder is never overwritten.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/camera/camera_file.hpp"
#include "app/frames/recording_source.hpp"
#include "app/viewer/replay_source.hpp"
#include "app/viewer/session_recorder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ts;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::path(TOOLSIGHT_BINARY_DIR) / "test_recording" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Stamps such as 1000 k / 30 have no short decimal; they must come back as the same doubles.
TEST(Recording, FrameStampsReadBackAsTheSameDoubles) {
  const fs::path d = freshDir("stamps");
  std::vector<frames::FrameStamp> written;
  {
    std::ofstream f(d / "frames.csv");
    f << "index,t_ms\n";
    for (std::int64_t k = 0; k < 100; ++k) {
      written.push_back({k + 7, 1000.0 * static_cast<double>(k) / 30.0 + 0.1});
      f << frames::formatStampLine(written.back()) << '\n';
    }
  }
  EXPECT_EQ(frames::formatStampLine({1, 1000.0 / 30.0}), "1,33.333333333333336");
  auto read = frames::readFrameStamps(d / "frames.csv");
  ASSERT_TRUE(read) << read.message();
  ASSERT_EQ(read->size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ((*read)[i].index, written[i].index);
    EXPECT_EQ((*read)[i].timeMs, written[i].timeMs) << i;  // bit-exact, not near
  }
  std::ofstream(d / "bad.csv") << "index,t_ms\n0,0\n1,0\n";
  auto bad = frames::readFrameStamps(d / "bad.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.message(), (d / "bad.csv").string() + ":3: t_ms must increase");
}

// The PNG layout (where FFV1 is not lossless): each frame comes back with its pixels and its stamp.
TEST(Recording, APngRecordingPlaysItsFramesWithTheirStamps) {
  const fs::path d = freshDir("png");
  fs::create_directories(d / "frames");
  std::vector<cv::Mat> images;
  std::ofstream csv(d / "frames.csv");
  csv << "index,t_ms\n";
  for (int k = 0; k < 3; ++k) {
    cv::Mat img(24, 32, CV_8UC3);
    cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
    ASSERT_TRUE(cv::imwrite(frames::recordedPngPath(d, k).string(), img));
    images.push_back(img);
    csv << frames::formatStampLine({10 + 2 * k, 1000.0 * k / 30.0}) << '\n';
  }
  csv.close();
  auto src = frames::RecordingSource::open(d, 30);
  ASSERT_TRUE(src) << src.message();
  EXPECT_EQ((*src)->width(), 32);
  EXPECT_EQ((*src)->frameCount(), 3);
  frames::Frame f;
  for (int k = 0; k < 3; ++k) {
    auto more = (*src)->next(f);
    ASSERT_TRUE(more && *more) << k;
    EXPECT_EQ(f.index, 10 + 2 * k);
    EXPECT_EQ(f.timeMs, 1000.0 * k / 30.0);
    EXPECT_EQ(cv::norm(f.bgr, images[static_cast<std::size_t>(k)], cv::NORM_INF), 0) << k;
  }
  auto end = (*src)->next(f);
  ASSERT_TRUE(end);
  EXPECT_FALSE(*end);
}

TEST(Recording, TheSwitchIsTheRecordedFramesStateAtOrBeforeATime) {
  const fs::path d = freshDir("switch");
  std::ofstream(d / "switch.csv")
      << "index,t_ms,button1,button2,link\n0,0,0,0,1\n1,33.333333333333336,1,0,1\n"
         "2,66.666666666666671,1,1,0\n";
  auto sw = viewer::RecordedSwitch::load(d / "switch.csv");
  ASSERT_TRUE(sw) << sw.message();
  EXPECT_FALSE(sw->stateAt(0).button1);
  EXPECT_FALSE(sw->stateAt(33.3).button1);
  EXPECT_TRUE(sw->stateAt(1000.0 * ((1000.0 / 30.0) / 1000.0)).button1);  // the viewer's ms -> s -> ms
  const interaction::SwitchState last = sw->stateAt(500);
  EXPECT_TRUE(last.button1 && last.button2);
  EXPECT_FALSE(last.linkOk);
  std::ofstream(d / "bad.csv") << "index,t_ms,button1,button2,link\n0,0,2,0,1\n";
  auto bad = viewer::RecordedSwitch::load(d / "bad.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.message(), (d / "bad.csv").string() + ":2: button1,button2,link: expected 0 or 1");
}

// A manifest that is not TOML is refused in one line, even where toml++ quotes a line break.
TEST(Recording, AManifestSyntaxErrorIsOneLine) {
  const fs::path d = freshDir("manifest");
  std::ofstream(d / "recording.toml") << "format = 1\nvideo = f\nfps = 30\n";
  auto m = viewer::readRecordingManifest(d);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.message(), (d / "recording.toml").string() +
                             ":2: Error while parsing boolean: expected 'false', saw 'f\\n'");
}

// What the recorder stores as config.toml: layout keys of [menu], scripted key times and the cube
// exactly, so the replay's state machines are configured as the session's were.
TEST(Recording, ThePrintedConfigurationKeepsTheMenuLayoutAndExactNumbers) {
  viewer::ViewerConfig a;
  ASSERT_TRUE(
      viewer::parseViewerConfig("source = \"sim:s.toml\"\ntools = \"t.toml\"\n[menu]\nmode = \"switch\"\n"
                                "[menu.ring]\ndwell_s = 1.5\n[cube]\nside_mm = 33.333333333333336\n",
                                "a.toml", "/", a));
  a.keys.push_back({2.0333333333333332, "C"});
  const std::string printed = viewer::toToml(a);
  viewer::ViewerConfig b;
  auto st = viewer::parseViewerConfig(printed, "printed", "/", b);
  ASSERT_TRUE(st.ok()) << st.message() << "\n" << printed;
  EXPECT_EQ(b.menu.mode, interaction::MenuMode::Switch);
  EXPECT_EQ(b.menu.ring.dwellS, 1.5) << printed;
  EXPECT_EQ(b.cube.sideMm, 33.333333333333336);
  ASSERT_EQ(b.keys.size(), 1u);
  EXPECT_EQ(b.keys[0].tS, 2.0333333333333332);
  EXPECT_EQ(viewer::toToml(b), printed);
}

TEST(Recording, TheCameraFileReadsBackTheSameCamera) {
  const fs::path d = freshDir("camera");
  camera::CameraModel c;
  c.fx = 250.00000000000003;
  c.fy = 251.1;
  c.cx = 159.5;
  c.cy = 119.5;
  c.width = 320;
  c.height = 240;
  c.fov = camera::FovCircle{160.25, 120.125, 115.2};
  ASSERT_TRUE(camera::saveCameraModel(c, d / "camera.yml"));
  auto r = camera::loadCameraModel(d / "camera.yml");
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->fx, c.fx);
  EXPECT_EQ(r->fy, c.fy);
  EXPECT_EQ(r->cx, c.cx);
  EXPECT_EQ(r->width, 320);
  ASSERT_TRUE(r->fov.has_value());
  EXPECT_EQ(r->fov->radius, 115.2);
  EXPECT_FALSE(r->hasDistortion());
}

TEST(Recording, AnExistingFolderIsRefusedAndAnUnfinishedOneLeavesNothing) {
  const fs::path d = freshDir("refuse");
  std::ofstream(d / "tools.toml") << "# tools\n";
  viewer::ViewerConfig c;
  c.tools = (d / "tools.toml").string();
  const camera::CameraModel cam;
  auto existing = viewer::SessionRecorder::create(d, c, cam, "sim:s.toml", 30);
  ASSERT_FALSE(existing);
  EXPECT_EQ(existing.message(),
            "--record: " + d.string() + ": already exists (a recording is never overwritten)");
  {
    auto r = viewer::SessionRecorder::create(d / "rec", c, cam, "sim:s.toml", 30);
    ASSERT_TRUE(r) << r.message();
    EXPECT_TRUE(fs::is_directory(d / "rec.part"));
  }
  EXPECT_FALSE(fs::exists(d / "rec.part"));
  EXPECT_FALSE(fs::exists(d / "rec"));
}

}  // namespace
