// `toolsight sim` as a user runs it: PNG frames or a video, truth.csv in the
// columns of `track`, switches.csv; an error is one line, exit 2, nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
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
    std::ofstream(dir_ / "tools.toml") << "[[tool]]\nname = \"grasper\"\nrole = \"grasper\"\nhue = [200, 250]\n"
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
  EXPECT_EQ(truth[0], "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm");
  // fx = 125 at 160 px: the tip at (0, 0, 60) is the image centre; frame 1 is the second keyframe.
  EXPECT_EQ(truth[1].rfind("0,0.000,grasper,1,79.500,59.500,", 0), 0u) << truth[1];
  EXPECT_EQ(truth[2].rfind("1,50.000,grasper,1,89.917,59.500,", 0), 0u) << truth[2];
  EXPECT_NE(truth[2].find(",5.000,0.000,60.000"), std::string::npos) << truth[2];
  const auto sw = lines(slurp(out / "switches.csv"));
  ASSERT_EQ(sw.size(), 3u);
  EXPECT_EQ(sw[0], "frame,t_ms,tool,switch1,switch2,jaw_deg");
  EXPECT_EQ(sw[1], "0,0.000,grasper,0,0,0.00");
  EXPECT_EQ(sw[2], "1,50.000,grasper,1,0,20.00");
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().string().find(".part"), std::string::npos);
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
  writeScript("bad.toml", "  { t = 0.01, tip = [0.0, 0.0], entry = [-60.0, -40.0, 0.0], jaw_deg = 0.0, switch = [false, false] },\n");
  std::string err;
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run({"sim", (dir_ / "bad.toml").string(), "--tools", (dir_ / "tools.toml").string(), "--out", out.string()},
                &err),
            2);
  EXPECT_EQ(err, "error: " + (dir_ / "bad.toml").string() + ": tool 0 'grasper': keyframe 2: tip: expected 3 numbers, got 2\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
