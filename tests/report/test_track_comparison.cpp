// `toolsight compare` in-process: a hand-made truth/track pair with known
// errors; every expected figure below was computed by hand from the rows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/report/track_comparison.hpp"

namespace tr = ts::report;

namespace {

// The columns `toolsight sim` writes.
const char* const kTruth =
    "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm,visible_fraction\n"
    "0,0.000,grasper,1,320,240,70,0.000,0.000,35.000,1.000\n"
    "0,0.000,scissors,1,380,270,30,10.000,5.000,80.000,1.000\n"
    "1,33.333,grasper,1,333,253,66,1.000,1.000,38.000,1.000\n"
    "1,33.333,scissors,1,380,270,30,10.000,5.000,82.000,1.000\n"
    "2,66.667,grasper,1,320,240,55,0.000,0.000,45.000,0.400\n"
    "3,100.000,grasper,1,341,240,52,2.000,0.000,47.000,1.000\n"
    "4,133.333,grasper,0,320,240,50,0.000,0.000,49.000,0.000\n"
    "5,166.667,grasper,1,320,240,68,0.000,0.000,36.000,1.000\n";

// The columns `toolsight track` writes. Errors (track - truth, mm):
// grasper f0 (0.5, 0, 0.5); f1 (0, -0.2, 4) gross in z; f2 reported lost; f3 (0, 1.5, 0) gross in y;
// f4 visible although the truth says hidden; f5 no row (lost); frame 9 has no truth row.
// scissors f0 (0.3, -0.4, 0); f1 (0.3, 0.4, -4) gross in z.
const char* const kTrack =
    "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm,confidence,flags\n"
    "0,0.000,grasper,1,1,1,1,0.500,0.000,35.500,0.950,\n"
    "0,0.000,scissors,1,1,1,1,10.300,4.600,80.000,0.900,\n"
    "1,33.333,grasper,1,1,1,1,1.000,0.800,42.000,0.700,partial\n"
    "1,33.333,scissors,1,1,1,1,10.300,5.400,78.000,0.900,\n"
    "2,66.667,grasper,0,,,,,,,0.200,occluded|predicted\n"
    "3,100.000,grasper,1,1,1,1,2.000,1.500,47.000,0.800,\n"
    "4,133.333,grasper,1,1,1,1,0.000,0.000,49.000,0.600,\n"
    "9,300.000,grasper,1,1,1,1,0.000,0.000,49.000,0.600,\n";

constexpr double kTol = 1e-9;

tr::Comparison compared() {
  auto truth = tr::parsePoseCsv(kTruth, "truth.csv");
  auto track = tr::parsePoseCsv(kTrack, "track.csv");
  EXPECT_TRUE(truth.ok()) << truth.message();
  EXPECT_TRUE(track.ok()) << track.message();
  return tr::compareTracks(*truth, *track);
}

}  // namespace

TEST(TrackComparison, CountsPerToolLostGrossHiddenAndUnmatched) {
  const tr::Comparison c = compared();
  ASSERT_EQ(c.tools.size(), 2u);
  EXPECT_EQ(c.tools[0].tool, "grasper");
  EXPECT_EQ(c.tools[1].tool, "scissors");
  const tr::ErrorStats& g = c.tools[0].all;
  EXPECT_EQ(g.truthVisible, 5u);  // frames 0, 1, 2, 3, 5
  EXPECT_EQ(g.compared, 3u);      // 0, 1, 3
  EXPECT_EQ(g.lost, 2u);          // 2 (reported not visible), 5 (no row)
  EXPECT_EQ(g.gross, 2u);         // 1 (z 4 mm), 3 (y 1.5 mm)
  EXPECT_EQ(g.reportedWhileHidden, 1u);
  EXPECT_EQ(c.tools[1].all.gross, 1u);
  EXPECT_EQ(c.unmatchedTrackRows, 1u);
}

TEST(TrackComparison, MeanRmsMaxPerAxis) {
  const tr::Comparison c = compared();
  const tr::ErrorStats& g = c.tools[0].all;
  // x: 0.5, 0, 0; y: 0, -0.2, 1.5; z: 0.5, 4, 0.
  EXPECT_NEAR(g.x.mean, 0.5 / 3, kTol);
  EXPECT_NEAR(g.x.rms, 0.28867513459481287, kTol);  // sqrt(0.25 / 3)
  EXPECT_NEAR(g.x.max, 0.5, kTol);
  EXPECT_NEAR(g.y.mean, 1.3 / 3, kTol);
  EXPECT_NEAR(g.y.rms, 0.87368949480541, 1e-9);  // sqrt(2.29 / 3)
  EXPECT_NEAR(g.y.max, 1.5, kTol);
  EXPECT_NEAR(g.z.mean, 1.5, kTol);
  EXPECT_NEAR(g.z.rms, 2.32737334119, 1e-9);  // sqrt(16.25 / 3)
  EXPECT_NEAR(g.z.max, 4.0, kTol);
  const tr::ErrorStats& s = c.tools[1].all;  // x 0.3, 0.3; y -0.4, 0.4; z 0, -4
  EXPECT_NEAR(s.x.mean, 0.3, kTol);
  EXPECT_NEAR(s.y.mean, 0.0, kTol);
  EXPECT_NEAR(s.y.rms, 0.4, kTol);
  EXPECT_NEAR(s.z.mean, -2.0, kTol);
  EXPECT_NEAR(s.z.rms, 2.8284271247461903, kTol);  // sqrt(8)
  EXPECT_NEAR(s.z.max, 4.0, kTol);                 // a magnitude
}

TEST(TrackComparison, DepthBinsOfTheTruthsZ) {
  const tr::Comparison c = compared();
  const auto& bins = c.tools[0].bins;
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_DOUBLE_EQ(bins[0].fromMm, 30.0);
  EXPECT_DOUBLE_EQ(bins[0].toMm, 40.0);
  EXPECT_EQ(bins[0].stats.truthVisible, 3u);  // z 35, 38, 36
  EXPECT_EQ(bins[0].stats.lost, 1u);
  EXPECT_EQ(bins[0].stats.gross, 1u);
  EXPECT_NEAR(bins[0].stats.z.rms, 2.8504385627478448, kTol);  // sqrt((0.25 + 16) / 2)
  EXPECT_NEAR(bins[0].stats.z.mean, 2.25, kTol);
  EXPECT_DOUBLE_EQ(bins[1].fromMm, 40.0);
  EXPECT_EQ(bins[1].stats.truthVisible, 2u);  // z 45 (lost), 47
  EXPECT_EQ(bins[1].stats.compared, 1u);
  EXPECT_EQ(bins[1].stats.reportedWhileHidden, 1u);  // z 49
  EXPECT_NEAR(bins[1].stats.y.rms, 1.5, kTol);
  ASSERT_EQ(c.tools[1].bins.size(), 1u);
  EXPECT_DOUBLE_EQ(c.tools[1].bins[0].fromMm, 80.0);
}

TEST(TrackComparison, GrossThresholdsAndBinWidthAreOptions) {
  auto truth = tr::parsePoseCsv(kTruth, "truth.csv");
  auto track = tr::parsePoseCsv(kTrack, "track.csv");
  tr::ComparisonOptions o;
  o.grossZMm = 5.0;     // f1's 4 mm no longer gross
  o.depthBinMm = 50.0;  // grasper all in [0, 50)
  const tr::Comparison c = tr::compareTracks(*truth, *track, o);
  EXPECT_EQ(c.tools[0].all.gross, 1u);
  ASSERT_EQ(c.tools[0].bins.size(), 1u);
  EXPECT_DOUBLE_EQ(c.tools[0].bins[0].toMm, 50.0);
}

TEST(TrackComparison, JsonAndTextCarryTheFigures) {
  const tr::Comparison c = compared();
  const auto j = tr::comparisonJson(c);
  EXPECT_EQ(j["tools"][0]["tool"], "grasper");
  EXPECT_EQ(j["tools"][0]["all"]["lost"], 2);
  EXPECT_NEAR(j["tools"][0]["all"]["max_mm"]["z"].get<double>(), 4.0, kTol);
  EXPECT_EQ(j["tools"][0]["depth_bins"][1]["from_mm"], 40.0);
  EXPECT_EQ(j["unmatched_track_rows"], 1);
  const std::string text = tr::formatComparison(c);
  EXPECT_NE(text.find("grasper: 5 tool-frames visible in the truth, 3 reported, 2 lost, 2 gross"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  all" + std::string(13, ' ') + "5      3      2      2   0.289   0.874   2.327"),
            std::string::npos)
      << text;
}

TEST(TrackComparison, NoComparedFramesGivesNullErrorsInJson) {
  auto truth = tr::parsePoseCsv("frame,tool,visible,x_mm,y_mm,z_mm\n0,g,1,0,0,40\n", "t.csv");
  auto track = tr::parsePoseCsv("frame,tool,visible,x_mm,y_mm,z_mm\n0,g,0,,,\n", "k.csv");
  const auto j = tr::comparisonJson(tr::compareTracks(*truth, *track));
  EXPECT_EQ(j["tools"][0]["all"]["lost"], 1);
  EXPECT_TRUE(j["tools"][0]["all"]["rms_mm"].is_null());
}

TEST(PoseCsv, ErrorsNameTheFileLineAndReason) {
  const std::string h = "frame,tool,visible,x_mm,y_mm,z_mm\n";
  EXPECT_EQ(tr::parsePoseCsv("", "a.csv").message(), "a.csv: empty (expected a header line)");
  EXPECT_EQ(tr::parsePoseCsv("frame,tool,visible,x_mm,y_mm\n", "a.csv").message(),
            "a.csv:1: no column 'z_mm'");
  EXPECT_EQ(tr::parsePoseCsv(h + "0,g,1,0,0,nan\n", "a.csv").message(),
            "a.csv:2: z_mm 'nan' is not a position within 1e6 mm");
  // Found by fuzzing (corpus/pose_csv/z_beyond_range.csv): the depth bin of z = 7e74 overflowed.
  EXPECT_EQ(tr::parsePoseCsv(h + "0,g,1,0,0,7e74\n", "a.csv").message(),
            "a.csv:2: z_mm '7e74' is not a position within 1e6 mm");
  EXPECT_EQ(tr::parsePoseCsv(h + "x,g,1,0,0,1\n", "a.csv").message(),
            "a.csv:2: frame 'x' is not a frame index");
  EXPECT_EQ(tr::parsePoseCsv(h + "0,g,2,0,0,1\n", "a.csv").message(), "a.csv:2: visible '2' is not 0 or 1");
  EXPECT_EQ(tr::parsePoseCsv(h + "0,grasper\xff,1,0,0,1\n", "a.csv").message(),
            "a.csv:2: the tool name is not UTF-8");
  EXPECT_EQ(tr::parsePoseCsv(h + "0,g,1,0,,1\n", "a.csv").message(),
            "a.csv:2: x_mm, y_mm, z_mm: give all three or none");
  EXPECT_EQ(tr::parsePoseCsv(h + "0,g,1,0,0\n", "a.csv").message(), "a.csv:2: 5 fields, the header has 6");
  EXPECT_EQ(tr::parsePoseCsv(h + "0,g,1,0,0,1\n\n0,g,0,,,\n", "a.csv").message(),
            "a.csv:4: frame 0 of g again (first on line 2)");
}
