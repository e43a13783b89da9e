// The viewer's scans behind the menus: in the live viewer an entry is read on
// a worker (open() answers at once, poll() shows it when read); in lock-step
// runs it is read on the spot. Phantom patient written to a scratch folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "app/viewer/scan_library.hpp"
#include "scans/phantom.hpp"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;

class ScanLibraryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("toolsight_scan_library_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    ASSERT_TRUE(scans::phantom::write(dir_).ok());
  }
  void TearDown() override { fs::remove_all(dir_); }
  void loadCatalogue() {
    auto cat = scans::scanFolder(dir_);
    ASSERT_TRUE(cat.ok()) << cat.message();
    library_.setCatalogue(std::move(cat).value());
  }
  // Polls until the current entry has been read (a reading of the phantom takes
  // well under a second; the bound only keeps a broken build from hanging).
  std::vector<std::string> pollUntilRead() {
    std::vector<std::string> failures;
    for (int i = 0; i < 3000; ++i) {
      for (auto& f : library_.poll()) failures.push_back(f);
      if (!library_.reading()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return failures;
  }

  fs::path dir_;
  scanview::ScanView view_;
  int changes_ = 0;
  ScanLibrary library_{view_, [this] { ++changes_; }};
};

TEST_F(ScanLibraryTest, InTheBackgroundOpenAnswersAtOnceAndPollShowsTheSeries) {
  loadCatalogue();
  library_.setBackground(true);
  ASSERT_EQ(library_.count("CT"), 2u);  // the phantom's 1.5 mm and 3 mm bone series
  auto opened = library_.open("CT", 0);
  ASSERT_TRUE(opened.ok()) << opened.message();
  EXPECT_FALSE(opened->empty());
  EXPECT_TRUE(library_.reading());
  EXPECT_EQ(changes_, 0);  // nothing shown until poll() takes the read series
  EXPECT_TRUE(pollUntilRead().empty());
  EXPECT_FALSE(library_.reading());
  ASSERT_TRUE(view_.isOpen());
  EXPECT_EQ(view_.count(), scans::phantom::kCtSlices);
  EXPECT_EQ(changes_, 1);
}

TEST_F(ScanLibraryTest, ANewerOpenSupersedesAReadingInFlight) {
  loadCatalogue();
  library_.setBackground(true);
  ASSERT_TRUE(library_.open("CT", 0).ok());
  ASSERT_TRUE(library_.open("MRI", 0).ok());
  EXPECT_TRUE(pollUntilRead().empty());
  ASSERT_TRUE(view_.isOpen());
  EXPECT_EQ(view_.count(), scans::phantom::kMrSlices);  // the CT reading was dropped
  library_.close();
  EXPECT_FALSE(view_.isOpen());
}

TEST_F(ScanLibraryTest, AnEntryThatCannotBeReadIsReportedByPoll) {
  loadCatalogue();
  // The series went bad after the catalogue was made: one slice truncated.
  const fs::path slice = dir_ / "CT" / "CT0010";
  ASSERT_TRUE(fs::exists(slice));
  fs::resize_file(slice, 400);
  library_.setBackground(true);
  ASSERT_TRUE(library_.open("CT", 0).ok());
  const auto failures = pollUntilRead();
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_NE(failures[0].find("CT0010"), std::string::npos) << failures[0];
  EXPECT_FALSE(view_.isOpen());
}

TEST_F(ScanLibraryTest, WithoutTheBackgroundOpenReadsOnTheSpot) {
  loadCatalogue();
  ASSERT_TRUE(library_.open("CT", 0).ok());
  EXPECT_FALSE(library_.reading());
  EXPECT_TRUE(view_.isOpen());
  EXPECT_EQ(changes_, 1);
  EXPECT_TRUE(library_.poll().empty());
}

}  // namespace
}  // namespace ts::viewer
