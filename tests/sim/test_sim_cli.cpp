// `toolsight sim` as a user runs it: PNG frames or a video, truth.csv in the
// columns of `track`, switches.csv; an error is one line, exit 2, nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

class SimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(TOOLSIGHT_BINARY_DIR) / "test_sim_cli" / std::string(info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "tools.toml")
        << "[[tool]]\nname = \"grasper\"\nrole = \"grasper\"\nhue = [200, 250]\n"
           "min_saturation = 0.5\nmin_value = 0.12\ndiameter_mm = 5.0\n"
           "marker_width_mm = 2.0\n";
  }
  // extra: more keyframes; tables: TOML after the tool's table.
  void writeScript(const std::string& name, const std::string& extra, const std::string& tables = "") {
    std::ofstream(dir_ / name)
        << "duration_s = 0.1\nfps = 20\nwidth = 160\nheight = 120\n[scene]\nsupersample = 1\n"
           "[[tool]]\nname = \"grasper\"\nkeyframes = [\n"
           "  { t = 0.0, tip = [0.0, 0.0, 60.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 0.0, "
           "switch = [false, false] },\n"
           "  { t = 0.05, tip = [5.0, 0.0, 60.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 20.0, "
           "switch = [true, false] },\n"
        << extra << "]\n"
        << tables;
  }
  int run(const std::vector<std::string>& args, std::string* err) {
    std::string cmd = quoted(TOOLSIGHT_EXE);
    for (const auto& a : args) cmd += " " + quoted(a);
    cmd += " >" + quoted((dir_ / "stdout.txt").string()) + " 2>" + quoted((dir_ / "stderr.txt").string());
    const int raw = std::system(cmd.c_str());
    *err = slurp(dir_ / "stderr.txt");
    return (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  }
  // `toolsight sim SCRIPT --tools tools.toml --out OUT --frames`.
  int simFrames(const std::string& script, const fs::path& out, std::string* err) {
    return run({"sim", (dir_ / script).string(), "--tools", (dir_ / "tools.toml").string(), "--out",
                out.string(), "--frames"},
               err);
  }
  fs::path dir_;
};

TEST_F(SimCli, WritesFramesTruthAndSwitches) {
  writeScript("move.toml", "");
  const fs::path out = dir_ / "out";
  std::string err;
  ASSERT_EQ(simFrames("move.toml", out, &err), 0) << err;
  for (const char* f : {"000000.png", "000001.png"}) {
    const cv::Mat img = cv::imread((out / "frames" / f).string());
    ASSERT_FALSE(img.empty()) << f;
    EXPECT_EQ(img.size(), cv::Size(160, 120));
  }
  EXPECT_FALSE(fs::exists(out / "frames" / "000002.png"));
  const auto truth = lines(slurp(out / "truth.csv"));
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_EQ(truth[0], "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm,visible_fraction");
  // fx = 125 at 160 px: the tip at (0, 0, 60) is the image centre; frame 1 is the second keyframe.
  EXPECT_EQ(truth[1].rfind("0,0.000,grasper,1,79.500,59.500,", 0), 0u) << truth[1];
  EXPECT_EQ(truth[2].rfind("1,50.000,grasper,1,89.917,59.500,", 0), 0u) << truth[2];
  EXPECT_NE(truth[2].find(",5.000,0.000,60.000"), std::string::npos) << truth[2];
  const auto sw = lines(slurp(out / "switches.csv"));
  ASSERT_EQ(sw.size(), 3u);
  EXPECT_EQ(sw[0], "frame,t_ms,tool,switch1,switch2,jaw_deg");
  EXPECT_EQ(sw[1], "0,0.000,grasper,0,0,0.00");
  EXPECT_EQ(sw[2], "1,50.000,grasper,1,0,20.00");
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos);
}

// [[prop]] and [[flash]] tables from the script, rendered: a black disc on a white plate
// where the camera (fx = 125, centre (79.5, 59.5)) projects it, and the glare on the
// marker in the flash's frame only.
TEST_F(SimCli, PropsAndFlashesFromTheScript) {
  writeScript("props.toml", "",
              "[[prop]]\nshape = \"box\"\ncentre = [0.0, 0.0, 101.0]\nsize = [300.0, 300.0, 2.0]\n"
              "rgb = [0.9, 0.9, 0.9]\n[[prop]]\nshape = \"disc\"\ncentre = [20.0, -15.0, 90.0]\n"
              "size = [10.0, 0.0, 0.0]\nrgb = [0.02, 0.02, 0.02]\n"
              "[[flash]]\ntool = \"grasper\"\nframe = 1\nradius_breadths = 0.4\npeak = 900\n");
  const fs::path out = dir_ / "out";
  std::string err;
  ASSERT_EQ(simFrames("props.toml", out, &err), 0) << err;
  const cv::Mat f0 = cv::imread((out / "frames" / "000000.png").string());
  const cv::Mat f1 = cv::imread((out / "frames" / "000001.png").string());
  ASSERT_FALSE(f0.empty());
  ASSERT_FALSE(f1.empty());
  // The disc: dark pixels around its projection, u = 79.5 + 125·20/90, v = 59.5 − 125·15/90.
  const double u = 79.5 + 125.0 * 20 / 90, v = 59.5 - 125.0 * 15 / 90, r = 125.0 * 5 / 90;
  double n = 0, su = 0, sv = 0;
  for (int y = static_cast<int>(v) - 12; y <= static_cast<int>(v) + 12; ++y)
    for (int x = static_cast<int>(u) - 12; x <= static_cast<int>(u) + 12; ++x)
      if (f0.at<cv::Vec3b>(y, x)[1] < 45) n += 1, su += x, sv += y;  // plate ~85, disc ~3
  ASSERT_GT(n, 0);
  EXPECT_NEAR(su / n, u, 0.5);
  EXPECT_NEAR(sv / n, v, 0.5);
  EXPECT_NEAR(n, 3.14159265 * r * r, 0.15 * 3.14159265 * r * r);
  // The flash: white at the marker's truth pixel in frame 1; the blue marker in frame 0.
  const auto truth = lines(slurp(out / "truth.csv"));
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_EQ(truth[2].rfind("1,50.000,grasper,1,89.917,59.500,", 0), 0u) << truth[2];
  // Clipped white pixels (every channel >= 250; the lit steel peaks at ~233) near the truth pixel.
  const auto clipped = [](const cv::Mat& img, int cx, int cy) {
    int count = 0;
    for (int y = cy - 8; y <= cy + 8; ++y)
      for (int x = cx - 8; x <= cx + 8; ++x) {
        const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
        count += std::min({p[0], p[1], p[2]}) >= 250;
      }
    return count;
  };
  EXPECT_GE(clipped(f1, 90, 60), 5);  // the glare on the strip
  EXPECT_EQ(clipped(f0, 80, 60), 0);  // no flash in frame 0
}

TEST_F(SimCli, BadScriptIsOneLineAndWritesNothing) {
  writeScript("bad.toml",
              "  { t = 0.01, tip = [0.0, 0.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 0.0, switch = [false, "
              "false] },\n");
  std::string err;
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run({"sim", (dir_ / "bad.toml").string(), "--tools", (dir_ / "tools.toml").string(), "--out",
                 out.string()},
                &err),
            2);
  EXPECT_EQ(err, "error: " + (dir_ / "bad.toml").string() +
                     ": tool 0 'grasper': keyframe 2: tip: expected 3 numbers, got 2\n");
  EXPECT_FALSE(fs::exists(out));
}

// One CSV row of `track`/`sim` (frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm).
struct Row {
  int frame = -1;
  std::string tMs;
  bool visible = false;
  double x = 0, y = 0, z = 0;
};

std::map<int, Row> rowsByFrame(const std::string& csv) {
  std::map<int, Row> out;
  const auto ls = lines(csv);
  for (std::size_t i = 1; i < ls.size(); ++i) {
    std::vector<std::string> f;
    std::istringstream in(ls[i]);
    for (std::string c; std::getline(in, c, ',');) f.push_back(c);
    f.resize(10);
    Row r;
    r.frame = std::stoi(f[0]);
    r.tMs = f[1];
    r.visible = f[3] == "1";
    if (r.visible) {
      r.x = std::stod(f[7]);
      r.y = std::stod(f[8]);
      r.z = std::stod(f[9]);
    }
    out[r.frame] = r;
  }
  return out;
}

// Offsets of the MPEG-4 part 2 VOP start codes (00 00 01 B6) and whether each is a P-VOP
// (vop_coding_type, the two bits after the code: 00 I, 01 P).
std::vector<std::pair<std::size_t, bool>> vops(const std::string& data) {
  std::vector<std::pair<std::size_t, bool>> out;
  for (std::size_t i = 0; i + 4 < data.size(); ++i)
    if (data[i] == 0 && data[i + 1] == 0 && data[i + 2] == 1 &&
        static_cast<unsigned char>(data[i + 3]) == 0xB6)
      out.emplace_back(i, (static_cast<unsigned char>(data[i + 4]) >> 6) == 1);
  return out;
}

// The user's loop: simulate a video with ground truth, damage one frame of it, track it, and
// compare the track with the truth. The damaged frame is reported and skipped; every other frame
// keeps its index and time stamp.
TEST_F(SimCli, VideoIsTrackedAgainstItsTruthAndACorruptFrameIsSkipped) {
  if (!cv::videoio_registry::hasBackend(cv::CAP_FFMPEG)) GTEST_SKIP() << "OpenCV has no FFmpeg backend here";
  std::ofstream(dir_ / "cam.yml")
      << "%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\n"
         "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
         "   data: [ 250., 0., 159.5, 0., 250., 119.5, 0., 0., 1. ]\n"
         "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
         "   data: [ 0., 0., 0., 0., 0. ]\nfov_center: [ 159.5, 119.5 ]\nfov_radius: 115.\n";
  std::ofstream(dir_ / "move.toml")
      << "duration_s = 1.0\nfps = 30\nwidth = 320\nheight = 240\n[scene]\nsupersample = 2\n"
         "[[tool]]\nname = \"grasper\"\nkeyframes = [\n"
         "  { t = 0.0, tip = [-4.0, -2.0, 45.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 0.0, "
         "switch = [false, false] },\n"
         "  { t = 1.0, tip = [4.0, 3.0, 40.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 20.0, "
         "switch = [false, false] },\n]\n";
  std::string err;
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run({"sim", (dir_ / "move.toml").string(), "--calibration", (dir_ / "cam.yml").string(),
                 "--tools", (dir_ / "tools.toml").string(), "--out", out.string()},
                &err),
            0)
      << err;
  ASSERT_TRUE(fs::exists(out / "video.mp4")) << "the mp4v writer is missing: " << err;

  // Damage the last P-VOP before a later I-VOP: its own frame cannot be decoded, and the frames
  // from that I-VOP on do not depend on it.
  std::string video = slurp(out / "video.mp4");
  const auto v = vops(video);
  ASSERT_EQ(v.size(), 30u);
  int bad = -1;
  for (int i = 8; bad < 0 && i + 1 < static_cast<int>(v.size()); ++i)
    if (v[static_cast<std::size_t>(i)].second && !v[static_cast<std::size_t>(i) + 1].second) bad = i;
  ASSERT_GE(bad, 0) << "no P-VOP followed by an I-VOP after frame 8";
  // Zero the VOP from its start code up to the next start code of any kind.
  const std::size_t from = v[static_cast<std::size_t>(bad)].first;
  const std::size_t to = video.find(std::string("\0\0\1", 3), from + 4);
  ASSERT_NE(to, std::string::npos);
  for (std::size_t i = from; i < to; ++i) video[i] = '\0';
  const fs::path damaged = dir_ / "damaged.mp4";
  std::ofstream(damaged, std::ios::binary) << video;

  // sim wrote the camera it rendered with, in the form --calibration reads: track uses it as is.
  ASSERT_TRUE(fs::exists(out / "camera.yml"));
  const fs::path csv = dir_ / "track.csv";
  ASSERT_EQ(run({"track", damaged.string(), "--calibration", (out / "camera.yml").string(), "--tools",
                 (dir_ / "tools.toml").string(), "--out", csv.string()},
                &err),
            0)
      << err;
  EXPECT_NE(err.find("frame " + std::to_string(bad) + " cannot be decoded, skipped"), std::string::npos)
      << err;

  const auto truth = rowsByFrame(slurp(out / "truth.csv"));
  const auto track = rowsByFrame(slurp(csv));
  ASSERT_EQ(truth.size(), 30u);
  EXPECT_EQ(track.size(), 29u);
  EXPECT_EQ(track.count(bad), 0u) << "the damaged frame has a row";
  // Every other frame (the damaged one is a P-VOP just before an I-VOP, so none depends on it):
  // visible from the second (hysteresis), at the
  // truth's time stamp, and near the truth. mp4v at OpenCV's default quality smears the strip's
  // edges, so this is not the accuracy test (that is test_sim_tracking, on lossless frames): the
  // bound is 5 % of the depth in z and 1 mm in x, y, a gross-error check of the whole loop.
  int compared = 0;
  for (const auto& [frame, t] : truth) {
    if (frame == bad) continue;
    ASSERT_EQ(track.count(frame), 1u) << "frame " << frame;
    const Row& r = track.at(frame);
    EXPECT_EQ(r.tMs, t.tMs) << "frame " << frame;
    if (frame == 0) continue;
    EXPECT_TRUE(r.visible) << "frame " << frame;
    if (!r.visible) continue;
    ++compared;
    EXPECT_NEAR(r.x, t.x, 1.0) << "frame " << frame;
    EXPECT_NEAR(r.y, t.y, 1.0) << "frame " << frame;
    EXPECT_NEAR(r.z, t.z, 0.05 * t.z) << "frame " << frame;
  }
  EXPECT_GE(compared, 20);
}

}  // namespace
