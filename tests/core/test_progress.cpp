#include <gtest/gtest.h>

#include "core/progress.hpp"

namespace ts {

TEST(Progress, TheLineGivesDoneTotalElapsedAndTheTimeLeft) {
  const Progress p("view", 735, false);
  EXPECT_EQ(p.line(0, 0), "view 0/735 frames, 0:00 elapsed");
  EXPECT_EQ(p.line(120, 41), "view 120/735 frames, 0:41 elapsed, 3:30 left");  // 41 s x 615/120 = 210 s
  EXPECT_EQ(Progress("track", -1, false).line(50, 125), "track 50 frames, 2:05 elapsed");
}

}  // namespace ts
