// `toolsight report session`: the per-trial figures from a hand-written event
// log whose times are chosen so every expected figure is known exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/report/session_report.hpp"

namespace {

namespace fs = std::filesystem;
using ts::report::parseSessionEvents;

// Menu: CT entered at 0.2, left for MRI, entered again at 1.0 and activated at 2.0 (1.0 s);
// Next entered at 2.5, pressed at 3.1 (0.6 s); Exit activated without being entered (no trial).
// Contour: seeds from 5.0, closed at 7.25 (2.25 s). Cube: grabbed 8.0, released 9.5 (1.5 s).
// Gesture: recognised 10.0, CT selected 10.4 (0.4 s).
const char* const kLog =
    R"({"t":0.0,"type":"session_started","source":"sim:s.toml"}
{"t":0.2,"type":"menu_entered","item":"CT"}
{"t":0.6,"type":"menu_entered","item":"MRI"}
{"t":1.0,"type":"menu_entered","item":"CT"}
{"t":2.0,"type":"menu_activated","item":"CT","path":"main/CT","mode":"dwell"}
{"t":2.0,"type":"scan_opened","category":"CT","series":"CT 1","index":0}
{"t":2.5,"type":"menu_entered","item":"Next"}
{"t":3.1,"type":"menu_activated","item":"Next","path":"main/CT/Next","mode":"switch"}
{"t":4.0,"type":"menu_activated","item":"Exit","path":"main/Exit","mode":"dwell"}
{"t":5.0,"type":"seed_added","seeds":1}
{"t":5.5,"type":"seed_added","seeds":2}
{"t":6.0,"type":"seed_added","seeds":3}
{"t":7.25,"type":"contour_closed","seeds":3,"join":"spline","area_px":1234,"area_mm2":56.5,"trigger":"hold"}
{"t":8.0,"type":"cube_grabbed","tool":"grasper","point":"centre","index":0,"motion":"translate"}
{"t":9.5,"type":"cube_released","tool":"grasper","point":"centre","index":0,"reason":"button"}
{"t":10.0,"type":"gesture","name":"cross","held_s":1.0}
{"t":10.4,"type":"region_selected","item":"CT"}
{"t":11.0,"type":"session_ended","frames_shown":330}
)";

TEST(SessionReport, EachTrialIsTimedFromItsOwnStart) {
  auto s = parseSessionEvents(kLog, "log.jsonl");
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->events, 18u);
  EXPECT_DOUBLE_EQ(s->streamSeconds, 11.0);
  ASSERT_EQ(s->menu.size(), 2u);
  EXPECT_EQ(s->menu[0].item, "CT");
  EXPECT_EQ(s->menu[0].path, "main/CT");
  EXPECT_DOUBLE_EQ(s->menu[0].enteredS, 1.0);
  EXPECT_DOUBLE_EQ(s->menu[0].seconds(), 1.0);
  EXPECT_EQ(s->menu[1].mode, "switch");
  EXPECT_NEAR(s->menu[1].seconds(), 0.6, 1e-12);
  ASSERT_EQ(s->contours.size(), 1u);
  EXPECT_EQ(s->contours[0].seeds, 3);
  EXPECT_DOUBLE_EQ(s->contours[0].areaPx, 1234);
  EXPECT_DOUBLE_EQ(s->contours[0].areaMm2, 56.5);
  EXPECT_EQ(s->contours[0].trigger, "hold");
  EXPECT_DOUBLE_EQ(s->contours[0].seconds(), 2.25);
  ASSERT_EQ(s->cube.size(), 1u);
  EXPECT_EQ(s->cube[0].point, "centre");
  EXPECT_EQ(s->cube[0].reason, "button");
  EXPECT_DOUBLE_EQ(s->cube[0].seconds(), 1.5);
  ASSERT_EQ(s->gestures.size(), 1u);
  EXPECT_EQ(s->gestures[0].region, "CT");
  EXPECT_NEAR(s->gestures[0].seconds(), 0.4, 1e-12);
}

TEST(SessionReport, TheTablesGiveEachTrialAndTheMeanAndMedian) {
  auto s = parseSessionEvents(kLog, "log.jsonl");
  ASSERT_TRUE(s) << s.message();
  const std::string text = ts::report::formatSessionReport(*s);
  EXPECT_NE(text.find("session: 18 events, 11.000 s of stream\n"), std::string::npos) << text;
  EXPECT_NE(text.find("trial  item  path          mode    entered (s)  activated (s)  time (s)\n"
                      "1      CT    main/CT       dwell   1.000        2.000          1.000\n"
                      "2      Next  main/CT/Next  switch  2.500        3.100          0.600\n"
                      "mean 0.800 s, median 0.800 s, n = 2\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("1      3      1234       56.5         hold     5.000           7.250       2.250\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("mean 1.500 s, median 1.500 s, n = 1\n"), std::string::npos) << text;
  auto empty = parseSessionEvents("{\"t\":0,\"type\":\"session_started\"}\n", "e.jsonl");
  ASSERT_TRUE(empty);
  const std::string none = ts::report::formatSessionReport(*empty);
  EXPECT_NE(none.find("a region selected\nnone\n"), std::string::npos) << none;
}

TEST(SessionReport, AFolderIsReadThroughItsEventsFileAndABadLineIsNamed) {
  const fs::path dir = fs::path(TOOLSIGHT_BINARY_DIR) / "test_session_report";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "events.jsonl") << kLog;
  auto s = ts::report::readSessionEvents(dir);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->menu.size(), 2u);
  auto bad = parseSessionEvents("{\"t\":0,\"type\":\"a\"}\nnot json\n", "log.jsonl");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.message(), "log.jsonl:2: not a JSON object");
  auto untyped = parseSessionEvents("{\"t\":\"0\",\"type\":\"a\"}\n", "log.jsonl");
  ASSERT_FALSE(untyped);
  EXPECT_EQ(untyped.message(), "log.jsonl:1: expected the fields t (number) and type (string)");
  // Found by fuzzing (corpus/session_events/seeds_out_of_range.jsonl): converted to int unchecked (UB).
  auto seeds = parseSessionEvents("{\"t\":1,\"type\":\"contour_closed\",\"seeds\":6e114}\n", "log.jsonl");
  ASSERT_FALSE(seeds);
  EXPECT_EQ(seeds.message(), "log.jsonl:1: seeds: expected a count of seeds");
  auto missing = ts::report::readSessionEvents(dir / "none.jsonl");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.message(), (dir / "none.jsonl").string() + ": no such file");
}

// A refined contour is logged when the snake's curve arrives (live: frames after the close); its
// trial ends at closed_t, when the user closed it.
TEST(SessionReport, ARefinedContourIsTimedToItsClose) {
  const std::string log = R"({"t":0.0,"type":"session_started","source":"sim:s.toml"}
{"t":1.0,"type":"seed_added","seeds":1}
{"t":3.1,"type":"contour_closed","seeds":4,"join":"spline","area_px":900,"area_mm2":40.0,"trigger":"hold","curve":"snake","initial_area_px":950,"initial_area_mm2":42.1,"iterations":80,"closed_t":3.0}
)";
  auto s = parseSessionEvents(log, "log.jsonl");
  ASSERT_TRUE(s) << s.message();
  ASSERT_EQ(s->contours.size(), 1u);
  EXPECT_DOUBLE_EQ(s->contours[0].areaPx, 900);  // the refined curve's
  EXPECT_DOUBLE_EQ(s->contours[0].closedS, 3.0);
  EXPECT_DOUBLE_EQ(s->contours[0].seconds(), 2.0);
}

}  // namespace
