#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/viewer/stage_stats.hpp"
#include "app/viewer/viewer_config.hpp"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;

std::string parseError(const std::string& text) {
  ViewerConfig c;
  auto st = parseViewerConfig(text, "v.toml", "/base", c);
  return st ? std::string("ok") : st.message();
}

// docs/VIEWER.md points at this file: it must stay loadable and mean what it says.
TEST(ViewerConfig, TheDemoConfigurationLoads) {
  const fs::path file = fs::path(TOOLSIGHT_SOURCE_DIR) / "examples/demo/toolsight.toml";
  ViewerConfig c;
  auto st = loadViewerConfig(file, c);
  ASSERT_TRUE(st.ok()) << st.message();
  const fs::path dir = file.parent_path();
  EXPECT_EQ(c.source, "sim:" + (dir / "session.toml").lexically_normal().string());
  EXPECT_EQ(c.tools, (dir / "tools.toml").lexically_normal().string());
  EXPECT_EQ(c.volume, "phantom:ct");
  EXPECT_EQ(c.switchSource, "auto");
  EXPECT_EQ(c.menu.mode, interaction::MenuMode::Dwell);
  EXPECT_DOUBLE_EQ(c.cube.sideMm, 30.0);
  EXPECT_DOUBLE_EQ(c.cube.centreMm[2], 80.0);
  ASSERT_EQ(c.keys.size(), 4u);
  EXPECT_EQ(c.keys[0].key, "C");
  EXPECT_DOUBLE_EQ(c.keys[0].tS, 8.0);
  EXPECT_EQ(c.keys[2].key, "A");  // the closed contour attached to the cube before it is grabbed
  EXPECT_EQ(c.keys[3].key, "G");
  EXPECT_EQ(c.contour.method, interaction::ContourRefineMethod::Snake);
}

TEST(ViewerConfig, RelativePathsAreTakenFromTheFilesFolderAndSchemesKept) {
  ViewerConfig c;
  ASSERT_TRUE(
      parseViewerConfig("source = \"cam:0\"\ntools = \"t.toml\"\nvolume = \"phantom:mr\"\n"
                        "calibration = \"/abs/cam.yml\"\n",
                        "v.toml", "/base", c));
  EXPECT_EQ(c.source, "cam:0");
  EXPECT_EQ(c.tools, "/base/t.toml");
  EXPECT_EQ(c.volume, "phantom:mr");
  EXPECT_EQ(c.calibration, "/abs/cam.yml");
}

TEST(ViewerConfig, EveryBadKeyIsOneLineNamingTheFileAndTheKey) {
  EXPECT_EQ(parseError("colour = 1\n"), "v.toml: colour: unknown key");
  EXPECT_EQ(parseError("[overlays]\ncolour = true\n"), "v.toml: overlays.colour: unknown key");
  EXPECT_EQ(parseError("[run]\nframes = \"ten\"\n"), "v.toml: run.frames: expected an integer");
  EXPECT_EQ(parseError("[run]\nframes = -3\n"), "v.toml: run.frames: -3 is outside [0, 100000000]");
  EXPECT_EQ(parseError("[run]\nfps = 0\n"), "v.toml: run.fps: 0 is outside [0.1, 1000]");
  EXPECT_EQ(parseError("[run]\nfps = nan\n"), "v.toml: run.fps: nan is outside [0.1, 1000]");
  EXPECT_EQ(parseError("[overlays]\nmarkers = 1\n"), "v.toml: overlays.markers: expected true or false");
  EXPECT_EQ(parseError("run = 3\n"), "v.toml: run: expected a table [run]");
  EXPECT_EQ(parseError("mode = \"draw\"\n"), "v.toml: mode: expected \"cube\" or \"contour\"");
  EXPECT_EQ(parseError("[cube]\ncentre_mm = [0, 0, -5]\n"),
            "v.toml: cube.centre_mm: z must be in front of the camera (> 0)");
  EXPECT_EQ(parseError("[[run.key]]\nt = 1.0\nkey = \"Q\"\n"),
            "v.toml: run.key: 'Q' is not a viewer key (C, B, G, R, M, V, P, A)");
  EXPECT_EQ(parseError("[contour]\nrefine = \"gvf\"\n"),
            "v.toml: contour.refine: expected \"snake\" or \"none\"");
  EXPECT_EQ(parseError("[contour]\nalpha = -1\n"), "v.toml: contour.alpha: -1 is outside [0, 10]");
  EXPECT_EQ(parseError("[contour]\nsigmas = []\n"),
            "v.toml: contour.sigmas: expected [σ, ...] (px, coarse to fine)");
  EXPECT_EQ(parseError("[contour]\nsigmas = [4, 0.1]\n"),
            "v.toml: contour.sigmas: expected numbers in [0.5, 20] px");
  EXPECT_EQ(parseError("[contour]\nsnake = true\n"), "v.toml: contour.snake: unknown key");
  EXPECT_EQ(parseError("[[run.key]]\nt = 2.0\nkey = \"C\"\n[[run.key]]\nt = 1.0\nkey = \"B\"\n"),
            "v.toml: run.key: entries must be in time order");
  EXPECT_EQ(parseError("[[run.key]]\nkey = \"C\"\n"), "v.toml: run.key: each entry needs t and key");
  EXPECT_EQ(parseError("source = \n"),
            "v.toml:1: Error while parsing key-value pair: expected value, saw '\\n'");
}

TEST(ViewerConfig, AMissingFileOrAFolderIsNamed) {
  ViewerConfig c;
  EXPECT_EQ(loadViewerConfig("/nonexistent/toolsight.toml", c).message(),
            "/nonexistent/toolsight.toml: no such file");
  EXPECT_EQ(loadViewerConfig(TOOLSIGHT_SOURCE_DIR, c).message(),
            std::string(TOOLSIGHT_SOURCE_DIR) + ": is a directory, not a TOML file");
}

// Numbers are printed as TOML floats: negative zero as "-0.0" ("-0" would be the integer 0, read back as +0):
// found by fuzz_viewer_config (tests/fuzz/corpus/viewer_config/negative_zero_time.toml).
TEST(ViewerConfig, NegativeZeroPrintsAsAFloatAndReadsBackTheSame) {
  ViewerConfig a;
  ASSERT_TRUE(
      parseViewerConfig("[contour]\nballoon = -0.0\n[[run.key]]\nt = -0.0\nkey = \"G\"\n", "v.toml", "/", a));
  const std::string printed = toToml(a);
  EXPECT_NE(printed.find("\nballoon = -0.0\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("\nt = -0.0\n"), std::string::npos) << printed;
  ViewerConfig b;
  ASSERT_TRUE(parseViewerConfig(printed, "printed", "/", b));
  EXPECT_EQ(toToml(b), printed);
  ASSERT_EQ(b.keys.size(), 1u);
  EXPECT_TRUE(std::signbit(b.keys[0].tS));
}

// A whole number past 64 bits is printed as a float too (found by fuzz_viewer_config,
// tests/fuzz/corpus/viewer_config/centre_past_64_bits.toml).
TEST(ViewerConfig, AWholeNumberPast64BitsPrintsAsAFloat) {
  ViewerConfig a;
  ASSERT_TRUE(parseViewerConfig("[cube]\ncentre_mm = [0, 0, 3333333333333333333333.0]\n", "v.toml", "/", a));
  const std::string printed = toToml(a);
  EXPECT_NE(printed.find("centre_mm = [0.0, 0.0, 3333333333333333508096.0]"), std::string::npos) << printed;
  ViewerConfig b;
  ASSERT_TRUE(parseViewerConfig(printed, "printed", "/", b));
  EXPECT_EQ(toToml(b), printed);
}

// Strings are printed as one escaped basic string: toml++'s multi-line form would lose a leading
// newline (found by fuzz_viewer_config, tests/fuzz/corpus/viewer_config/volume_with_control_escapes.toml).
TEST(ViewerConfig, AStringStartingWithANewlinePrintsEscapedAndReadsBackTheSame) {
  ViewerConfig a;
  ASSERT_TRUE(parseViewerConfig("volume = \"\\nct\\fx\"\n", "v.toml", "/", a));
  EXPECT_EQ(a.volume, "/\nct\fx");  // relative to the file's folder, "/"
  const std::string printed = toToml(a);
  EXPECT_NE(printed.find("\nvolume = \"/\\nct\\fx\"\n"), std::string::npos) << printed;
  ViewerConfig b;
  ASSERT_TRUE(parseViewerConfig(printed, "printed", "/", b));
  EXPECT_EQ(b.volume, a.volume);
  EXPECT_EQ(toToml(b), printed);
}

// A float past 64 bits where an integer is expected is refused, never converted (found by
// fuzz_viewer_config under UBSan, tests/fuzz/corpus/viewer_config/frames_float_past_64_bits.toml).
TEST(ViewerConfig, AFloatWhereAnIntegerIsExpectedIsRefused) {
  ViewerConfig c;
  EXPECT_EQ(parseViewerConfig("[run]\nframes = 1.2e53\n", "v.toml", "/", c).message(),
            "v.toml: run.frames: expected an integer");
}

// --print-config writes what the file reads back to the same configuration.
TEST(ViewerConfig, ThePrintedConfigurationReadsBackTheSame) {
  ViewerConfig a;
  ASSERT_TRUE(
      parseViewerConfig("source = \"sim:/s.toml\"\ntools = \"/t.toml\"\nmode = \"contour\"\n"
                        "[cube]\nside_mm = 42.5\n[menu]\nmode = \"gesture\"\n[overlays]\nvolume = false\n"
                        "[contour]\nrefine = \"none\"\nalpha = 0.2\nsigmas = [3, 1]\nmax_iterations = 50\n"
                        "[run]\nframes = 12\nfps = 25\nheadless = true\n[[run.key]]\nt = 1.5\nkey = \"A\"\n",
                        "v.toml", "/", a));
  ViewerConfig b;
  auto st = parseViewerConfig(toToml(a), "printed", "/", b);
  ASSERT_TRUE(st.ok()) << st.message() << "\n" << toToml(a);
  EXPECT_EQ(toToml(b), toToml(a));
  EXPECT_EQ(b.mode, "contour");
  EXPECT_DOUBLE_EQ(b.cube.sideMm, 42.5);
  EXPECT_EQ(b.menu.mode, interaction::MenuMode::Gesture);
  EXPECT_FALSE(b.overlays.volume);
  EXPECT_EQ(b.frames, 12);
  EXPECT_TRUE(b.headless);
  ASSERT_EQ(b.keys.size(), 1u);
  EXPECT_EQ(b.keys[0].key, "A");
  EXPECT_EQ(b.contour.method, interaction::ContourRefineMethod::None);
  EXPECT_DOUBLE_EQ(b.contour.snake.alpha, 0.2);
  EXPECT_EQ(b.contour.snake.sigmas, (std::vector<double>{3, 1}));
  EXPECT_EQ(b.contour.snake.maxIterationsPerPass, 50);
}

TEST(ViewerConfig, ValidateNamesWhatIsMissing) {
  ViewerConfig c;
  EXPECT_EQ(validate(c).message(),
            "SOURCE: no source given (on the command line or as source in the config)");
  c.source = "clip.mp4";
  EXPECT_EQ(validate(c).message(),
            "--tools: no tools file given (on the command line or as tools in the config)");
  c.tools = "t.toml";
  c.headless = true;
  EXPECT_EQ(validate(c).message(), "--out: a headless run needs an output folder (or --no-video)");
  c.out = "o";
  EXPECT_TRUE(validate(c).ok());
}

TEST(StageStats, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Percentiles p = percentiles(v);
  EXPECT_DOUBLE_EQ(p.median, 50);
  EXPECT_DOUBLE_EQ(p.p99, 99);
  EXPECT_DOUBLE_EQ(p.max, 100);
  EXPECT_EQ(p.count, 100u);
  EXPECT_DOUBLE_EQ(percentiles({7}).p99, 7);
  EXPECT_EQ(percentiles({}).count, 0u);
}

TEST(StageStats, ReservoirIsExactBelowItsCapacity) {
  SampleReservoir r(200);
  for (int i = 100; i >= 1; --i) r.add(i);
  const Percentiles p = r.percentiles();
  EXPECT_DOUBLE_EQ(p.median, 50);
  EXPECT_DOUBLE_EQ(p.p99, 99);
  EXPECT_EQ(p.count, 100u);
}

// An hours-long session: memory stays at the capacity, count and max cover
// every sample, and the percentiles of the uniform subset stay close to the
// true ones (samples 1..100000 in a scrambled order: median 50000, p99 99000).
TEST(StageStats, ReservoirStaysBoundedAndRepresentative) {
  SampleReservoir r(4096);
  r.reserve(1'000'000);
  EXPECT_EQ(r.kept().capacity(), 4096u);
  const int n = 100000;
  for (int i = 0; i < n; ++i) r.add(1 + (static_cast<long long>(i) * 7919) % n);
  EXPECT_EQ(r.kept().size(), 4096u);
  EXPECT_EQ(r.kept().capacity(), 4096u);
  const Percentiles p = r.percentiles();
  EXPECT_EQ(p.count, static_cast<std::size_t>(n));
  EXPECT_DOUBLE_EQ(p.max, n);
  EXPECT_NEAR(p.median, 50000, 2500);  // ~3 standard errors of a 4096-sample median
  EXPECT_NEAR(p.p99, 99000, 600);
}

}  // namespace
}  // namespace ts::viewer
