// `toolsight report` bad arguments: exit 2, exactly one "error: ..." line, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(TOOLSIGHT_BINARY_DIR) / "test_report_cli" /
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ts::testing::CliResult run(const std::vector<std::string>& args) {
    return ts::testing::runCli(TOOLSIGHT_EXE, args, dir_);
  }
  fs::path dir_;
};

TEST_F(ReportCli, UnknownReportIsOneLine) {
  const auto r = run({"report", "accuracy"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: report: unknown report 'accuracy' (known: tracking, contour, gestures, cube, menus, "
            "session)\n");
}

TEST_F(ReportCli, UnknownOptionIsOneLine) {
  const auto r = run({"report", "tracking", "--fast"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: report: unexpected argument '--fast'\n");
}

TEST_F(ReportCli, SubpixelPassesOutOfRangeIsOneLineAndWritesNothing) {
  const auto r =
      run({"report", "tracking", "--quick", "--subpixel-passes", "3", "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: report: --subpixel-passes: value 3 is not 1, 2, 4 or 8\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// The option reaches the render (the header names it): the one-pass figures
// that docs/TRACKING.md compares with can be reproduced.
TEST_F(ReportCli, SubpixelPassesReachTheRender) {
  const auto r = run({"report", "tracking", "--quick", "--subpixel-passes", "1"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("render: 3x3 supersample x 1 rotated-grid passes per frame\n"), std::string::npos)
      << r.out;
}

TEST_F(ReportCli, MissingNameIsOneLine) {
  const auto r = run({"report"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.err,
      "error: report: name the report to run (known: tracking, contour, gestures, cube, menus, session)\n");
}

TEST_F(ReportCli, OutputThatIsAFileIsOneLineAndUntouched) {
  const fs::path file = dir_ / "taken";
  std::ofstream(file) << "keep";
  const auto r = run({"report", "tracking", "--quick", "--out", file.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + file.string() + ": exists and is not a directory\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(ts::testing::readWholeFile(file), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()),
            3);  // taken, stdout, stderr
}

// `report cube` end to end (the protocol's accuracy is test_cube_ruler's): --quick runs two depths,
// one render pass per frame (about 10 s of CPU), prints the table beside the thesis's and writes the CSV.
TEST_F(ReportCli, CubeQuickPrintsTheTableAndWritesTheCsv) {
  const fs::path out = dir_ / "out";
  setenv("LP_NUM_THREADS", "1", 1);  // lavapipe's worker threads cost more CPU than they save at this size
  const auto r = run({"report", "cube", "--quick", "--subpixel-passes", "1", "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("target: |length - 30| <= 0.20 mm at every depth, x and y\n"), std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("depth  far_face  tip_err_z | length_x  length_y   err_x   err_y | thesis_x thesis_y | "
                 "target\n   50 "),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\n  100 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("report: " + (out / "cube_ruler.csv").string() + "\n"), std::string::npos) << r.out;
  const std::string csv = ts::testing::readWholeFile(out / "cube_ruler.csv");
  EXPECT_EQ(csv.rfind("depth_mm,grabbed_centre,release_reason,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;  // the header and the two depths
  EXPECT_NE(csv.find("\n50,1,button_released,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n100,1,button_released,"), std::string::npos) << csv;
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);  // no temporary left
}

}  // namespace
