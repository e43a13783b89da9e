// Issue 14 §3 through the binary: every numeric flag refuses NaN, infinities
// and out-of-range values with one line that states the accepted range
// (app/cli_flags.hpp), before any input is read.
#include <filesystem>

#include "cli_fixture.hpp"

using ts::testing::CliFolder;

namespace {

struct BadCommand {
  std::vector<std::string> args;
  std::string line;  // the whole of stderr
};

class CliFlags : public CliFolder {};

TEST_F(CliFlags, EveryBadNumberIsOneLineWithTheRange) {
  write("v.mp4", "never opened");
  write("imgs/board00.png", "never opened");
  write("ct.dcm", "never opened");
  const std::vector<std::string> track{"track", "v.mp4", "--calibration", "cam.yml", "--tools", "tools.toml"};
  const std::vector<std::string> calibrate{"calibrate", "--pattern", "chessboard", "--board",
                                           "9x6",       "--out",     "c.yml"};
  const auto with = [](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const std::vector<BadCommand> table{
      {with(track, {"--fps", "0"}), "error: --fps: must be a finite number in (0, 1000] (got 0)"},
      {with(track, {"--fps", "-5"}), "error: --fps: must be a finite number in (0, 1000] (got -5)"},
      {with(track, {"--fps", "nan"}), "error: --fps: must be a finite number in (0, 1000] (got nan)"},
      {with(track, {"--fps", "inf"}), "error: --fps: must be a finite number in (0, 1000] (got inf)"},
      {with(track, {"--max-frames", "-1"}), "error: --max-frames: must be a whole number >= 1 (got -1)"},
      {with(track, {"--max-frames", "0"}), "error: --max-frames: must be a whole number >= 1 (got 0)"},
      {with(calibrate, {"--square", "inf", "imgs"}),
       "error: --square: must be a finite number in (0, 1000] (got inf)"},
      {with(calibrate, {"--square", "5", "--every", "0", "imgs"}),
       "error: --every: must be a whole number in [1, 1000000] (got 0)"},
      {{"scan", "export", "ct.dcm", "--series", "-1", "--out", "s.png"},
       "error: --series: must be a whole number in [0, 1000000] (got -1)"},
      {{"scan", "export", "ct.dcm", "--slice", "1.5", "--out", "s.png"},
       "error: --slice: must be a whole number in [0, 1000000] (got 1.5)"},
      {{"scan", "export", "ct.dcm", "--window", "nan,400", "--out", "s.png"},
       "error: --window: expected CENTRE,WIDTH, two finite numbers with WIDTH >= 1 (got nan,400)"},
      {{"scan", "export", "ct.dcm", "--window", "40,400,3", "--out", "s.png"},
       "error: --window: expected CENTRE,WIDTH, two finite numbers with WIDTH >= 1 (got 40,400,3)"},
      {{"scan", "view", "ct.dcm", "--frames", "-3", "--out", "v.png"},
       "error: --frames: must be a whole number in [0, 1000000000] (got -3)"},
      {{"scan", "view", "ct.dcm", "--slice", "-1", "--out", "v.png"},
       "error: --slice: must be a whole number in [0, 1000000] (got -1)"},
      {{"scan", "view", "ct.dcm", "--window", "40,nan", "--out", "v.png"},
       "error: --window: expected CENTRE,WIDTH, two finite numbers with WIDTH >= 1 (got 40,nan)"},
      {{"render", "scene.json", "--width", "0", "--out", "r.png"},
       "error: --width: must be a whole number in [1, 8192] (got 0)"},
      {{"compare", "t.csv", "k.csv", "--gross-z", "-1"},
       "error: --gross-z: must be a finite number > 0 (got -1)"},
      {with(std::vector<std::string>{"track", "cam:-1"},
            {"--calibration", "cam.yml", "--tools", "tools.toml"}),
       "error: cam:-1: expected cam:N with N a camera index 0-999"},
  };
  for (const BadCommand& c : table) {
    std::string shown;
    for (const auto& a : c.args) shown += a + " ";
    const auto r = run(c.args);
    EXPECT_EQ(r.status, 2) << shown;
    EXPECT_EQ(r.err, c.line + "\n") << shown;
  }
}

TEST_F(CliFlags, FrameOfAVolumeSeriesIsRefusedNotIgnored) {
  copyPhantom();
  const auto r = run({"scan", "export", "ph/CT", "--frame", "2", "--out", "s.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --frame: ph/CT is a volume of single-frame slices; choose one with --slice\n");
  EXPECT_FALSE(std::filesystem::exists(path("s.png")));
}

}  // namespace
