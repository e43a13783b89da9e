// LibraryOutputToLog: what a library writes to fd 2 inside the scope reaches the
// log at debug level, line by line; the log's own lines and stderr after the scope
// are untouched.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/library_output.hpp"
#include "core/log.hpp"

namespace ts {
namespace {

struct Captured {
  log::Level level;
  std::string text;
};

class LibraryOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!LibraryOutputToLog::kCaptures) GTEST_SKIP() << "ASan build: scopes capture nothing";
    log::setSink([this](log::Level l, std::string_view m) { lines.push_back({l, std::string(m)}); });
  }
  void TearDown() override { log::setSink(nullptr); }
  std::vector<Captured> lines;
};

// A library writing to the raw file descriptor, as libjpeg's default handler does.
void libraryWrites(const std::string& text) {
  ASSERT_EQ(::write(STDERR_FILENO, text.data(), text.size()), static_cast<ssize_t>(text.size()));
}

TEST_F(LibraryOutputTest, RawStderrLinesBecomeDebugLinesWithTheContext) {
  {
    LibraryOutputToLog scope("scan.dcm");
    libraryWrites("Unsupported JPEG data precision 12\n");
    std::fprintf(stderr, "Invalid SOS parameters\nno newline at the end");
  }
  ASSERT_EQ(lines.size(), 3u);
  for (const Captured& c : lines) EXPECT_EQ(c.level, log::Level::Debug);
  EXPECT_EQ(lines[0].text, "scan.dcm: Unsupported JPEG data precision 12");
  EXPECT_EQ(lines[1].text, "scan.dcm: Invalid SOS parameters");
  EXPECT_EQ(lines[2].text, "scan.dcm: no newline at the end");
}

TEST_F(LibraryOutputTest, NestedScopesDrainOnceWhenTheOutermostEnds) {
  {
    LibraryOutputToLog outer("outer");
    {
      LibraryOutputToLog inner("inner");
      libraryWrites("first\n");
    }
    EXPECT_TRUE(lines.empty());  // still captured: the outer scope is open
    libraryWrites("second\n");
  }
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].text, "outer: first");
  EXPECT_EQ(lines[1].text, "outer: second");
}

TEST_F(LibraryOutputTest, StderrIsRestoredAfterTheScope) {
  // fd 2 must again be the file it was: compare the open file's identity before and after.
  struct stat before {
  }, after{};
  ASSERT_EQ(::fstat(STDERR_FILENO, &before), 0);
  { LibraryOutputToLog scope("x"); }
  ASSERT_EQ(::fstat(STDERR_FILENO, &after), 0);
  EXPECT_EQ(before.st_dev, after.st_dev);
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_TRUE(lines.empty());  // nothing written, nothing logged
}

// A library that asserts inside the scope: its last words reach the real stderr.
TEST(LibraryOutputDeathTest, AnAbortInsideTheScopeStillShowsWhatTheLibraryPrinted) {
  if (!LibraryOutputToLog::kCaptures) GTEST_SKIP() << "ASan build: scopes capture nothing";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        LibraryOutputToLog scope("scan.dcm");
        libraryWrites("gdcmAttribute.h:443: Assertion failed\n");
        std::abort();
      },
      "gdcmAttribute.h:443: Assertion failed");
}

}  // namespace
}  // namespace ts
