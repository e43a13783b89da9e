// `toolsight report` bad arguments: exit 2, exactly one "error: ..." line, nothing written.
#include <gtest/gtest.h>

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

}  // namespace
