// `toolsight sim --codec lossless` through the binary (issue 14 §4): FFV1 in
// MKV where this FFmpeg reads it back bit-exactly (else PNG frames, said on
// stdout); the frames it holds are the rendered ones, bit for bit (the PNG
// frames of `--frames` on the same script are the reference), and tracking
// them is more accurate in z than tracking the default mp4v video.
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>
#include <sstream>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using ts::testing::CliFolder;

namespace {

// One grasper moving towards the camera, breathing tissue behind; w×h at 30 fps for `seconds`.
std::string motionScript(int w, int h, double seconds) {
  std::ostringstream s;
  s << "duration_s = " << seconds << "\nfps = 30\nwidth = " << w << "\nheight = " << h
    << "\n[scene]\nsupersample = 2\nbreathing_mm = 2\n"
       "[[tool]]\nname = \"grasper\"\nkeyframes = [\n"
       "  { t = 0.0, tip = [-6.0, -3.0, 70.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 0.0, switch = [false, "
       "false] },\n"
       "  { t = "
    << seconds
    << ", tip = [5.0, 4.0, 45.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 30.0, switch = [false, false] "
       "},\n]\n";
  return s.str();
}

class SimCodec : public CliFolder {
 protected:
  ts::testing::CliResult sim(const std::string& out, const std::vector<std::string>& extra) const {
    std::vector<std::string> args = {"sim", "move.toml", "--tools", "tools.toml", "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  // The frames of `dir`: video.mkv decoded by FFmpeg, or frames/NNNNNN.png.
  static std::vector<cv::Mat> framesOf(const fs::path& dir) {
    std::vector<cv::Mat> out;
    if (fs::exists(dir / "video.mkv")) {
      cv::VideoCapture v((dir / "video.mkv").string(), cv::CAP_FFMPEG);
      for (cv::Mat f; v.read(f);) out.push_back(f.clone());
      return out;
    }
    for (int i = 0;; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", i);
      if (!fs::exists(dir / "frames" / name)) return out;
      out.push_back(cv::imread((dir / "frames" / name).string(), cv::IMREAD_COLOR));
    }
  }
};

// frame -> z (mm) of the rows reported visible (truth.csv / track.csv columns).
std::map<int, double> visibleZ(const std::string& csv) {
  std::map<int, double> z;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (f.size() >= 10 && f[3] == "1") z[std::stoi(f[0])] = std::stod(f[9]);
  }
  return z;
}

TEST_F(SimCodec, LosslessFramesAreTheRenderedOnesBitForBit) {
  write("move.toml", motionScript(160, 120, 0.2));
  const auto lossless = sim("lossless", {"--codec", "lossless"});
  ASSERT_EQ(lossless.status, 0) << lossless.err;
  const bool ffv1 = fs::exists(path("lossless/video.mkv"));
  EXPECT_NE(lossless.out.find(ffv1 ? "sim: lossless: FFV1 in lossless/video.mkv\n"
                                   : "writing PNG frames to lossless/frames instead\n"),
            std::string::npos)
      << lossless.out;
  EXPECT_NE(fs::exists(path("lossless/frames")), ffv1);
  const auto png = sim("png", {"--frames"});
  ASSERT_EQ(png.status, 0) << png.err;
  const std::vector<cv::Mat> reference = framesOf(path("png")), back = framesOf(path("lossless"));
  ASSERT_EQ(reference.size(), 6u);
  ASSERT_EQ(back.size(), reference.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    ASSERT_EQ(back[i].size(), reference[i].size()) << "frame " << i;
    EXPECT_EQ(cv::norm(back[i], reference[i], cv::NORM_INF), 0.0) << "frame " << i;
  }
  for (const std::string& e : entries()) EXPECT_EQ(e.find(".part"), std::string::npos) << e;
}

TEST_F(SimCodec, UnknownCodecOrCodecWithFramesIsOneLine) {
  write("move.toml", motionScript(160, 120, 0.2));
  for (const auto& extra :
       std::vector<std::vector<std::string>>{{"--codec", "h264"}, {"--codec", "lossless", "--frames"}}) {
    const auto r = sim("out", extra);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--codec"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out")));
  }
}

// The same motion tracked from both: mp4v's compression smears the strip's edges, the lossless
// frames do not, so the RMS z error against the truth is lower on the lossless ones.
TEST_F(SimCodec, TrackingTheLosslessVideoIsMoreAccurateInZ) {
  if (!cv::videoio_registry::hasBackend(cv::CAP_FFMPEG)) GTEST_SKIP() << "OpenCV has no FFmpeg backend here";
  write("move.toml", motionScript(320, 240, 0.7));
  std::map<std::string, double> rms;
  for (const std::string codec : {"mp4v", "lossless"}) {
    const auto s = sim(codec, {"--codec", codec});
    ASSERT_EQ(s.status, 0) << s.err;
    const std::string video = fs::exists(path(codec + "/video.mkv"))   ? codec + "/video.mkv"
                              : fs::exists(path(codec + "/video.mp4")) ? codec + "/video.mp4"
                                                                       : codec + "/frames";
    const auto t = run({"track", video, "--calibration", codec + "/camera.yml", "--tools", "tools.toml",
                        "--out", codec + "/track.csv"});
    ASSERT_EQ(t.status, 0) << t.err;
    const auto truth = visibleZ(read(codec + "/truth.csv")), tracked = visibleZ(read(codec + "/track.csv"));
    double sum = 0;
    int n = 0;
    for (const auto& [frame, z] : tracked)
      if (truth.count(frame)) sum += (z - truth.at(frame)) * (z - truth.at(frame)), ++n;
    ASSERT_GE(n, 15) << codec << ": frames reported visible";
    rms[codec] = std::sqrt(sum / n);
    RecordProperty("rms_z_mm_" + codec, std::to_string(rms[codec]));
  }
  EXPECT_LT(rms["lossless"], rms["mp4v"])
      << "lossless " << rms["lossless"] << " mm, mp4v " << rms["mp4v"] << " mm";
}

}  // namespace
