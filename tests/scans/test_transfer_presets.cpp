// Transfer-function presets: their windows, and entries at values where the
// ramps' ends and midpoints are known (smoothstep is 0, 1/2 and 1 there).
#include <gtest/gtest.h>

#include "scans/transfer_presets.hpp"

namespace {

using ts::scans::TransferPreset;
using ts::scans::TransferTable;

constexpr float kTol = 1e-6f;

void expectEntry(const TransferTable& t, std::size_t i, std::array<float, 4> rgba, const char* what) {
  ASSERT_LT(i, t.entries.size()) << what;
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(t.entries[i][c], rgba[c], kTol) << what << ", channel " << c;
}

TEST(TransferPresets, CtBoneRampsOverItsOwnWindow) {
  const TransferTable t = ts::scans::transferPreset(TransferPreset::CtBone);
  ASSERT_EQ(t.entries.size(), 256u);
  ASSERT_TRUE(t.window.has_value());
  EXPECT_EQ(t.window->low, 180.0);
  EXPECT_EQ(t.window->high, 1200.0);
  // Entries every 4 HU from 180 HU.
  expectEntry(t, 0, {0.85f, 0.75f, 0.6f, 0.0f}, "180 HU");
  expectEntry(t, 65, {0.85f, 0.75f, 0.6f, 0.175f}, "440 HU, half opaque");
  EXPECT_NEAR(t.entries[130][3], 0.35f, kTol) << "700 HU, opaque";
  expectEntry(t, 255, {1.0f, 0.98f, 0.92f, 0.35f}, "1200 HU");
  // A display window does not move a CT table.
  const auto w = ts::scans::transferWindow(t, ts::scans::Window{900, 1400});
  EXPECT_EQ(w.low, 180.0);
  EXPECT_EQ(w.high, 1200.0);
}

TEST(TransferPresets, CtSoftTissueShowsTissueAndVesselsNotBetween) {
  const TransferTable t = ts::scans::transferPreset(TransferPreset::CtSoftTissue);
  ASSERT_EQ(t.entries.size(), 256u);
  ASSERT_TRUE(t.window.has_value());
  EXPECT_EQ(t.window->low, 20.0);
  EXPECT_EQ(t.window->high, 600.0);
  // Entry i lies at 20 + i * 580 / 255 HU.
  EXPECT_EQ(t.entries[0][3], 0.0f);
  expectEntry(t, 20, {0.8f, 0.35f, 0.3f, 0.04f}, "65.5 HU, tissue");
  expectEntry(t, 100, {1.0f, 0.15f, 0.1f, 0.4f}, "247 HU, vessel");
  // 133.7 HU, between tissue and vessels: transparent, in the nearer (tissue) colour.
  expectEntry(t, 50, {0.8f, 0.35f, 0.3f, 0.0f}, "133.7 HU, gap");
  EXPECT_EQ(t.entries[255][3], 0.0f);
}

TEST(TransferPresets, MrSpansTheDisplayWindow) {
  const TransferTable t = ts::scans::transferPreset(TransferPreset::Mr);
  ASSERT_EQ(t.entries.size(), 256u);
  EXPECT_FALSE(t.window.has_value());
  const auto w = ts::scans::transferWindow(t, ts::scans::Window{900, 1400});
  EXPECT_EQ(w.low, 200.0);
  EXPECT_EQ(w.high, 1600.0);
  // Transparent up to a quarter of the window, opacity 0.12 from 60 % (entry 153) on.
  EXPECT_EQ(t.entries[63][3], 0.0f);
  EXPECT_GT(t.entries[64][3], 0.0f);
  expectEntry(t, 153, {0.9f, 0.85f, 0.8f, 0.12f}, "60 %");
  expectEntry(t, 255, {0.9f, 0.85f, 0.8f, 0.12f}, "window top");
}

}  // namespace
