// `toolsight track` end to end: image directory in, CSV out; error lines.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "analytic_endoscope.hpp"

namespace fs = std::filesystem;
namespace tt = ts::vision::testing;

namespace {

const fs::path kBin = fs::path(TOOLSIGHT_BINARY_DIR) / "app" / "toolsight";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& args, const fs::path& err) {
  const std::string cmd = kBin.string() + " " + args + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

struct Dir {
  fs::path root = fs::temp_directory_path() / ("ts_track_cli_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(root);
    fs::create_directories(root / "frames");
  }
  ~Dir() { fs::remove_all(root); }
};

}  // namespace

TEST(TrackCli, ImageDirectoryToCsvWithCorruptFrameSkipped) {
  Dir d;
  std::ofstream(d.root / "tools.toml")
      << "[[tool]]\nname = \"grasper\"\nrole = \"grasper\"\nhue = [200, 250]\n"
         "min_saturation = 0.5\nmin_value = 0.12\ndiameter_mm = 5.0\n"
         "marker_width_mm = 2.0\n";
  std::ofstream(d.root / "cam.yml")
      << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
         "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
         "   data: [ 500., 0., 319.5, 0., 500., 239.5, 0., 0., 1. ]\n"
         "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
         "   data: [ 0., 0., 0., 0., 0. ]\nfov_center: [ 319.5, 239.5 ]\nfov_radius: 236.\n";
  tt::AnalyticScene sc;
  sc.camera.fov = ts::camera::FovCircle{319.5, 239.5, 236};
  tt::AnalyticTool t;
  t.tip = {0, 0, 60};
  t.towardsEntry = {-1, -0.6, -0.5};
  sc.tools = {t};
  const cv::Mat img = tt::renderAnalytic(sc);
  for (int i = 0; i < 4; ++i)
    cv::imwrite((d.root / "frames" / ("f" + std::to_string(i) + ".png")).string(), img);
  std::ofstream(d.root / "frames" / "f1b.png") << "not a png";  // sorts between f1 and f2
  const fs::path out = d.root / "track.csv", err = d.root / "err.txt";
  ASSERT_EQ(run("track " + (d.root / "frames").string() + " --calibration " + (d.root / "cam.yml").string() +
                    " --tools " + (d.root / "tools.toml").string() + " --out " + out.string(),
                err),
            0)
      << slurp(err);
  const std::string csv = slurp(out);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm,confidence,flags");
  int rows = 0, visible = 0;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.find(",grasper,1,") != std::string::npos) ++visible;
    if (line.find(",grasper,0,") != std::string::npos) {
      EXPECT_NE(line.find(",0,,,,,"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(rows, 4);     // one per decodable frame and tool
  EXPECT_EQ(visible, 4);  // a strong, tight first measurement is trusted at once
  EXPECT_NE(slurp(err).find("f1b.png"), std::string::npos) << "corrupt frame not reported";
  EXPECT_FALSE(fs::exists(d.root / "track.part.csv"));

  // --stills: every frame measured on its own, each visible.
  ASSERT_EQ(run("track " + (d.root / "frames").string() + " --calibration " + (d.root / "cam.yml").string() +
                    " --tools " + (d.root / "tools.toml").string() + " --stills --out " + out.string(),
                err),
            0)
      << slurp(err);
  std::istringstream stills(slurp(out));
  std::getline(stills, line);
  int stillVisible = 0;
  while (std::getline(stills, line)) stillVisible += line.find(",grasper,1,") != std::string::npos ? 1 : 0;
  EXPECT_EQ(stillVisible, 4);

  // Unreadable input: one error line naming it, exit 2, no output.
  const fs::path out2 = d.root / "none.csv";
  EXPECT_EQ(
      run("track " + (d.root / "missing.mp4").string() + " --calibration " + (d.root / "cam.yml").string() +
              " --tools " + (d.root / "tools.toml").string() + " --out " + out2.string(),
          err),
      2);
  EXPECT_NE(slurp(err).find("error: " + (d.root / "missing.mp4").string()), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(out2));
  // A bad tools file names the file and the key.
  std::ofstream(d.root / "bad.toml") << "[[tool]]\nname = \"g\"\nrole = \"grasper\"\nhue = [200, 250]\n";
  EXPECT_EQ(run("track " + (d.root / "frames").string() + " --calibration " + (d.root / "cam.yml").string() +
                    " --tools " + (d.root / "bad.toml").string(),
                err),
            2);
  EXPECT_NE(slurp(err).find("bad.toml: tool 'g': min_saturation: missing"), std::string::npos) << slurp(err);
}
