// `toolsight view --record DIR` then `--replay DIR`: a scripted lock-step
// session (a dwell on the CT sector, a scripted key to contour mode, a switch
// click that adds a seed) recorded and rerun from the recording alone. The
// replay must write the same event lines (session_started.started_at and
// session_ended.timing are wall clock) and the same final frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/view_folder.hpp"

namespace {

namespace fs = std::filesystem;
using ts::testing::CliResult;
using ts::testing::readWholeFile;
using ts::testing::runCli;

// One keyframe of the grasper (the shaft's entry point fixed), button 2 never pressed.
std::string keyframe(const char* t, const char* tip, bool button1) {
  return std::string("  { t = ") + t + ", tip = [" + tip + "], entry = [-80.0, -50.0, 0.0], jaw_deg = 0.0, " +
         "switch = [" + (button1 ? "true" : "false") + ", false] },\n";
}

// 320x240 at 30 fps, 2.5 s (75 frames), the default camera (fx 250 px, FOV circle
// of radius 0.48 x 240 px). The ring band is drawn in to 0.5-0.7 of that radius
// ([menu.ring] below), where the tracker holds the small 320x240 marker: its
// middle, 69 px right of the centre, is (24.9, 0, 90) mm, on CT (3 o'clock).
// At 2.0 s key C picks contour mode; the tip comes inside the ring and button 1
// clicks at 2.21-2.31 s (a seed).
std::string script() {
  return "duration_s = 2.5\nfps = 30\nwidth = 320\nheight = 240\n[scene]\nsupersample = 2\n"
         "[[tool]]\nname = \"grasper\"\nkeyframes = [\n" +
         keyframe("0.0", "-8.0, 4.0, 80.0", false) + keyframe("0.2", "-8.0, 4.0, 80.0", false) +
         keyframe("0.6", "24.9, 0.0, 90.0", false) + keyframe("1.8", "24.9, 0.0, 90.0", false) +
         keyframe("2.1", "5.0, 2.0, 85.0", false) + keyframe("2.21", "5.0, 2.0, 85.0", true) +
         keyframe("2.31", "5.0, 2.0, 85.0", false) + "]\n";
}

const char* const kConfig =
    "source = \"sim:s.toml\"\ntools = \"tools.toml\"\n[menu.ring]\nband_inner = 0.5\nband_outer = 0.7\n"
    "[[run.key]]\nt = 2.0\nkey = \"C\"\n";

std::vector<std::string> lines(const fs::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The line without the wall-clock fields (docs/EVENTS.md), re-serialised in its own order.
std::string withoutWallClock(const std::string& line) {
  nlohmann::ordered_json e = nlohmann::ordered_json::parse(line);
  e.erase("started_at");
  e.erase("timing");
  return e.dump();
}

class ViewReplay : public ts::testing::ViewFolder {
 protected:
  ViewReplay() : ViewFolder("test_viewer_replay") {}
  void SetUp() override {
    ViewFolder::SetUp();
    std::ofstream(dir_ / "s.toml") << script();
    std::ofstream(dir_ / "toolsight.toml") << kConfig;
  }
};

TEST_F(ViewReplay, AReplayWritesTheSameEventsAndFramesAsTheRecordedSession) {
  const fs::path rec = dir_ / "rec";
  const CliResult a =
      view({"--config", (dir_ / "toolsight.toml").string(), "--headless", "--out", (dir_ / "a").string(),
            "--events", (dir_ / "a" / "events.jsonl").string(), "--record", rec.string()});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_FALSE(fs::exists(dir_ / "rec.part"));
  for (const char* f : {"recording.toml", "config.toml", "camera.yml", "tools.toml", "frames.csv",
                        "switch.csv", "events.jsonl"})
    EXPECT_TRUE(fs::exists(rec / f)) << f;
  EXPECT_TRUE(fs::exists(rec / "frames.mkv") || fs::exists(rec / "frames" / "000074.png"));
  EXPECT_EQ(lines(rec / "frames.csv").size(), 76u);  // header + 75 frames
  EXPECT_EQ(readWholeFile(rec / "events.jsonl"), readWholeFile(dir_ / "a" / "events.jsonl"));
  const std::string config = readWholeFile(rec / "config.toml");
  EXPECT_NE(config.find("[[run.key]]\nt = 2"), std::string::npos) << config;  // the key, as applied
  EXPECT_NE(config.find("calibration = \"camera.yml\""), std::string::npos) << config;
  EXPECT_NE(config.find("band_inner = 0.5"), std::string::npos) << config;  // the menu layout
  const std::vector<std::string> sw = lines(rec / "switch.csv");
  EXPECT_EQ(std::count_if(sw.begin(), sw.end(),
                          [](const std::string& l) { return l.size() > 6 && l.ends_with(",1,0,1"); }),
            3)
      << "button 1 held on the frames of 2.21-2.31 s";

  const CliResult b = view({"--replay", rec.string(), "--headless", "--out", (dir_ / "b").string(),
                            "--events", (dir_ / "b" / "events.jsonl").string()});
  ASSERT_EQ(b.status, 0) << b.err;
  const std::vector<std::string> x = lines(dir_ / "a" / "events.jsonl"),
                                 y = lines(dir_ / "b" / "events.jsonl");
  ASSERT_EQ(x.size(), y.size());
  std::map<std::string, int> types;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ++types[nlohmann::json::parse(x[i])["type"].get<std::string>()];
    if (i == 0 || i + 1 == x.size())
      EXPECT_EQ(withoutWallClock(x[i]), withoutWallClock(y[i])) << "line " << i;
    else
      EXPECT_EQ(x[i], y[i]) << "line " << i;  // byte for byte
  }
  for (const char* t : {"menu_entered", "menu_activated", "key", "mode", "seed_added", "switch"})
    EXPECT_GE(types[t], 1) << t << " is what the session is meant to exercise";

  // The same inputs through the same code on the same device: the frames are identical, so the golden
  // tolerance is zero here (the golden harness's tolerances cover other devices, not a replay).
  for (const char* f : {"surgeon.png", "scans.png"}) {
    const cv::Mat p = cv::imread((dir_ / "a" / f).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat q = cv::imread((dir_ / "b" / f).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(p.empty()) << f;
    ASSERT_EQ(p.size(), q.size()) << f;
    EXPECT_EQ(cv::norm(p, q, cv::NORM_INF), 0) << f;
  }

  const CliResult again = view({"--config", (dir_ / "toolsight.toml").string(), "--headless", "--out",
                                (dir_ / "c").string(), "--record", rec.string()});
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(again.err,
            "error: --record: " + rec.string() + ": already exists (a recording is never overwritten)\n");
  const CliResult report = runCli(TOOLSIGHT_EXE, {"report", "session", rec.string()}, dir_);
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.out.find("main/CT"), std::string::npos) << report.out;
}

TEST_F(ViewReplay, ABadReplayFolderIsOneLine) {
  const CliResult none =
      view({"--replay", (dir_ / "none").string(), "--headless", "--out", (dir_ / "o").string()});
  EXPECT_EQ(none.status, 2);
  EXPECT_EQ(none.err, "error: --replay: " + (dir_ / "none").string() + ": no such recording folder\n");
  const CliResult mixed = view({"--replay", dir_.string(), "sim:s.toml"});
  EXPECT_EQ(mixed.status, 2);
  EXPECT_EQ(mixed.err, "error: --replay: takes no SOURCE, --config or --switch (the recording holds them)\n");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
