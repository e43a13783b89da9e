// `toolsight view` as a user runs it: headless lock-step sessions on the
// simulator, checked through the event log they write; bad input is one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/view_folder.hpp"

namespace {

namespace fs = std::filesystem;
using ts::testing::CliResult;
using ts::testing::readWholeFile;
using ts::testing::runCli;

// 640x480 at 30 fps: the default camera (fx 500 px) and FOV circle (radius 0.48 x 480 px);
// the ring band's middle, 0.92 of the radius, is 38.2 mm off the axis at a depth of 90 mm.
std::string dwellScript(double durationS) {
  return "duration_s = " + std::to_string(durationS) +
         "\nfps = 30\nwidth = 640\nheight = 480\n[scene]\nsupersample = 2\n"
         "[[tool]]\nname = \"grasper\"\nkeyframes = [\n"
         "  { t = 0.0, tip = [-8.0, 4.0, 80.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 0.0, switch = [false, "
         "false] },\n"
         "  { t = 0.2, tip = [-8.0, 4.0, 80.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 0.0, switch = [false, "
         "false] },\n"
         "  { t = 0.6, tip = [38.2, 0.0, 90.0], entry = [-80.0, -50.0, 0.0], jaw_deg = 0.0, switch = [false, "
         "false] },\n"
         "]\n";
}

std::vector<nlohmann::json> readEvents(const fs::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

class ViewCli : public ts::testing::ViewFolder {
 protected:
  ViewCli() : ViewFolder("test_viewer_cli") {}
};

TEST_F(ViewCli, ACameraThatDoesNotExistIsOneLineAndNothingIsWritten) {
  std::ofstream(dir_ / "cam.yml")
      << "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n  rows: 3\n  cols: 3\n  dt: d\n"
         "  data: [500, 0, 319.5, 0, 500, 239.5, 0, 0, 1]\n"
         "distortion_coefficients: !!opencv-matrix\n  rows: 1\n  cols: 5\n  dt: d\n"
         "  data: [0, 0, 0, 0, 0]\nimage_width: 640\nimage_height: 480\n";
  const CliResult r = view({"/dev/video97", "--calibration", (dir_ / "cam.yml").string(), "--tools",
                            (dir_ / "tools.toml").string(), "--headless", "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: /dev/video97: no such camera device\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// OpenCV's and FFmpeg's own messages are silenced: a bad video is the one line of ToolSight's.
TEST_F(ViewCli, UsageErrorsAndUnreadableVideosAreOneLine) {
  const CliResult bogus = runCli(TOOLSIGHT_EXE, {"bogus"}, dir_);
  EXPECT_EQ(bogus.status, 2);
  EXPECT_EQ(bogus.err, "error: bogus: unknown subcommand (toolsight --help lists them)\n");
  const CliResult missing = runCli(TOOLSIGHT_EXE, {"track"}, dir_);
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "error: INPUT is required\n");
  {
    std::ofstream junk(dir_ / "junk.mp4", std::ios::binary);
    for (int i = 0; i < 5000; ++i) junk.put(static_cast<char>((i * 7919 + 13) % 251));
  }
  std::ofstream(dir_ / "empty.mp4").flush();
  for (const char* name : {"junk.mp4", "empty.mp4"}) {
    const std::string video = (dir_ / name).string();
    const CliResult r =
        view({video, "--calibration", (dir_ / "none.yml").string(), "--tools", (dir_ / "tools.toml").string(),
              "--headless", "--out", (dir_ / "out").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "error: " + video + ": cannot be opened as a video\n");
  }
}

TEST_F(ViewCli, BadFlagsAndConfigurationsAreOneLineExitTwo) {
  std::ofstream(dir_ / "bad.toml") << "source = \"sim:s.toml\"\n[overlays]\ncolour = true\n";
  struct Case {
    std::vector<std::string> args;
    std::string err;
  };
  const std::vector<Case> cases = {
      {{"--config", (dir_ / "bad.toml").string()},
       "error: " + (dir_ / "bad.toml").string() + ": overlays.colour: unknown key\n"},
      {{"--config", (dir_ / "none.toml").string()},
       "error: " + (dir_ / "none.toml").string() + ": no such file\n"},
      {{"sim:s.toml", "--frames", "0"}, "error: --frames: expected a positive frame count, got 0\n"},
      {{"sim:s.toml", "--menu", "wave"}, "error: --menu: 'wave' is not one of dwell, switch, gesture\n"},
      {{"sim:s.toml", "--fps", "nan"}, "error: --fps: expected a rate in (0, 1000]\n"},
      {{"cam:0", "--size", "64x0"}, "error: --size: expected WxH with sides 16-16384, got '64x0'\n"},
      {{"sim:s.toml"},
       "error: --tools: no tools file given (on the command line or as tools in the config)\n"},
  };
  for (const Case& c : cases) {
    const CliResult r = view(c.args);
    EXPECT_EQ(r.status, 2) << c.args[0];
    EXPECT_EQ(r.err, c.err);
  }
}

// The end to end check of the dwell ring through the real tracker: the CT
// opens on the frame 1.0 s (within one frame) after the tip entered the sector,
// and a second run writes the same events (lock-step is deterministic).
TEST_F(ViewCli, DwellingOnCtOpensItOneSecondAfterEnteringAndTheRunRepeatsExactly) {
  std::ofstream(dir_ / "s.toml") << dwellScript(1.9);
  const CliResult ph = runCli(TOOLSIGHT_EXE, {"scan", "phantom", "--out", (dir_ / "patient").string()}, dir_);
  ASSERT_EQ(ph.status, 0) << ph.err;
  auto session = [&](const std::string& out) {
    const CliResult r = view({"sim:" + (dir_ / "s.toml").string(), "--tools", (dir_ / "tools.toml").string(),
                              "--scans", (dir_ / "patient").string(), "--headless", "--out",
                              (dir_ / out).string(), "--events", (dir_ / out / "events.jsonl").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    return readEvents(dir_ / out / "events.jsonl");
  };
  const std::vector<nlohmann::json> a = session("a");
  ASSERT_GE(a.size(), 3u);
  EXPECT_EQ(a.front()["type"], "session_started");
  EXPECT_EQ(a.back()["type"], "session_ended");
  EXPECT_EQ(a.back()["frames_shown"], 57);
  double entered = -1, activated = -1, opened = -1;
  for (const auto& e : a) {
    ASSERT_TRUE(e.contains("t") && e["t"].is_number() && e.contains("type") && e["type"].is_string())
        << e.dump();
    if (e["type"] == "menu_entered" && e["item"] == "CT" && entered < 0) entered = e["t"];
    if (e["type"] == "menu_activated" && e["item"] == "CT") activated = e["t"];
    if (e["type"] == "scan_opened" && e["category"] == "CT") opened = e["t"];
  }
  ASSERT_GE(entered, 0);
  ASSERT_GE(activated, 0) << "the CT was never activated";
  EXPECT_GE(activated - entered, 1.0 - 1e-6);
  EXPECT_LE(activated - entered, 1.0 + 1.0 / 30 + 1e-6);
  EXPECT_DOUBLE_EQ(opened, activated);
  for (const char* f : {"surgeon.png", "scans.png"}) EXPECT_TRUE(fs::exists(dir_ / "a" / f)) << f;
  EXPECT_TRUE(fs::exists(dir_ / "a" / "surgeon.mp4") || fs::is_directory(dir_ / "a" / "surgeon"));

  std::vector<nlohmann::json> b = session("b");
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    nlohmann::json x = a[i], y = b[i];
    for (auto* e : {&x, &y}) {  // the wall-clock fields
      e->erase("started_at");
      e->erase("timing");
    }
    EXPECT_EQ(x, y) << "line " << i;
  }
}

// A recorded video played to its end: every frame shown once, then a clean stop.
TEST_F(ViewCli, AVideoFileIsPlayedToItsEndAndStops) {
  std::ofstream(dir_ / "s.toml") << dwellScript(0.5);
  const CliResult sim = runCli(TOOLSIGHT_EXE,
                               {"sim", (dir_ / "s.toml").string(), "--tools", (dir_ / "tools.toml").string(),
                                "--out", (dir_ / "rec").string()},
                               dir_);
  ASSERT_EQ(sim.status, 0) << sim.err;
  const fs::path video =
      fs::exists(dir_ / "rec" / "video.mp4") ? dir_ / "rec" / "video.mp4" : dir_ / "rec" / "frames";
  const CliResult r = view({video.string(), "--calibration", (dir_ / "rec" / "camera.yml").string(),
                            "--tools", (dir_ / "tools.toml").string(), "--headless", "--out",
                            (dir_ / "out").string(), "--events", (dir_ / "out" / "events.jsonl").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto ev = readEvents(dir_ / "out" / "events.jsonl");
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.back()["type"], "session_ended");
  EXPECT_EQ(ev.back()["frames_shown"], 15);
  EXPECT_EQ(ev.back()["frames_captured"], 15);
}

}  // namespace
