// RadioDecoder on fake time: the thesis's byte protocol (appendix B), the
// 2-byte debounce, garbage, and link loss (no valid byte for 250 ms).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "app/input/radio_decoder.hpp"

namespace ti = ts::input;
using Kind = ti::SwitchChange::Kind;

namespace {

constexpr double kPeriodMs = 1000.0 / 60.0;  // the module sends 60 bytes a second

std::span<const std::uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Feeds each byte of s one period apart from startMs; returns the changes.
ti::SwitchChanges stream(ti::RadioDecoder& d, const std::string& s, double startMs) {
  ti::SwitchChanges out;
  for (std::size_t i = 0; i < s.size(); ++i) d.feed(bytes(s.substr(i, 1)), startMs + i * kPeriodMs, out);
  return out;
}

}  // namespace

TEST(RadioDecoder, DigitsMapToButtons) {
  EXPECT_EQ(ti::RadioDecoder::decodeByte('0'), 0);
  EXPECT_EQ(ti::RadioDecoder::decodeByte('1'), 1);
  EXPECT_EQ(ti::RadioDecoder::decodeByte('2'), 2);
  EXPECT_EQ(ti::RadioDecoder::decodeByte('3'), 3);
  for (const int b : {int{'4'}, int{'/'}, int{'a'}, int{'\n'}, int{'\r'}, 0, 0xFF, 0x80})
    EXPECT_FALSE(ti::RadioDecoder::decodeByte(static_cast<std::uint8_t>(b))) << b;

  const struct {
    char byte;
    bool b1, b2;
  } cases[] = {{'1', true, false}, {'2', false, true}, {'3', true, true}};
  for (const auto& c : cases) {
    ti::RadioDecoder d;
    const auto changes = stream(d, std::string("00") + c.byte + c.byte, 0);
    ASSERT_EQ(changes.size(), 1u) << c.byte;
    EXPECT_EQ(changes[0].kind, Kind::Buttons);
    EXPECT_EQ(changes[0].button1, c.b1) << c.byte;
    EXPECT_EQ(changes[0].button2, c.b2) << c.byte;
    EXPECT_EQ(d.state().button1, c.b1);
    EXPECT_EQ(d.state().button2, c.b2);
    EXPECT_TRUE(d.state().linkOk);
  }
}

TEST(RadioDecoder, SteadyReleasedStreamChangesNothing) {
  ti::RadioDecoder d;
  EXPECT_TRUE(stream(d, std::string(120, '0'), 0).empty());
  EXPECT_FALSE(d.state().button1);
  EXPECT_TRUE(d.state().linkOk);
  EXPECT_EQ(d.validBytes(), 120u);
}

TEST(RadioDecoder, SingleByteGlitchChangesNothingTwoBytesDo) {
  ti::RadioDecoder d;
  EXPECT_TRUE(stream(d, "00000100000300000", 0).empty());
  EXPECT_FALSE(d.state().button1);
  // Two in a row: the change is stamped with the second byte (byte 6 of this run).
  const auto changes = stream(d, "00000110", 300);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_DOUBLE_EQ(changes[0].tMs, 300 + 6 * kPeriodMs);
  EXPECT_TRUE(changes[0].button1);
  // Held: a single '0' while pressed does not release.
  EXPECT_TRUE(stream(d, "11110111", 450).empty());
  EXPECT_TRUE(d.state().button1);
  const auto release = stream(d, "1100", 600);
  ASSERT_EQ(release.size(), 1u);
  EXPECT_FALSE(release[0].button1);
  EXPECT_DOUBLE_EQ(release[0].tMs, 600 + 3 * kPeriodMs);
}

TEST(RadioDecoder, BurstInOneReadActsLikeTheSameBytesApart) {
  ti::RadioDecoder d;
  ti::SwitchChanges out;
  d.feed(bytes("0011"), 40, out);  // four bytes that queued up in the driver
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].tMs, 40);
  EXPECT_TRUE(out[0].button1);
  out.clear();
  d.feed(bytes("13111"), 50, out);  // a one-byte glitch inside a burst
  EXPECT_TRUE(out.empty());
}

TEST(RadioDecoder, GarbageIsIgnoredAndCounted) {
  ti::RadioDecoder d;
  ti::SwitchChanges out;
  d.feed(bytes("1\r\n1"), 0, out);  // garbage between two '1's does not break their run
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].button1);
  out.clear();
  d.feed(bytes("x4\xff?2"), 20, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(d.garbageBytes(), 2u + 4u);
  EXPECT_EQ(d.validBytes(), 3u);
}

TEST(RadioDecoder, GarbageDoesNotKeepTheLinkAlive) {
  ti::RadioDecoder d;
  ti::SwitchChanges out;
  d.feed(bytes("11"), 0, out);
  out.clear();
  for (double t = 10; t < 400; t += kPeriodMs) d.feed(bytes("\xaa"), t, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, Kind::Buttons);
  EXPECT_EQ(out[1].kind, Kind::LinkLost);
  EXPECT_DOUBLE_EQ(out[1].tMs, 250);
  EXPECT_FALSE(d.state().button1);
}

TEST(RadioDecoder, SilenceWhilePressedReleasesThenLinkLost) {
  ti::RadioDecoder d;
  ti::SwitchChanges out;
  d.feed(bytes("3"), 100, out);
  d.feed(bytes("3"), 200, out);  // last valid byte: lost at 450
  ASSERT_EQ(out.size(), 1u);
  out.clear();
  d.tick(449.9, out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(d.state().button1 && d.state().button2 && d.state().linkOk);
  d.tick(450, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, Kind::Buttons);
  EXPECT_FALSE(out[0].button1);
  EXPECT_FALSE(out[0].button2);
  EXPECT_DOUBLE_EQ(out[0].tMs, 450);
  EXPECT_EQ(out[1].kind, Kind::LinkLost);
  EXPECT_DOUBLE_EQ(out[1].tMs, 450);
  EXPECT_FALSE(d.state().button1);
  EXPECT_FALSE(d.state().button2);
  EXPECT_FALSE(d.state().linkOk);
  out.clear();
  d.tick(2000, out);  // reported once
  EXPECT_TRUE(out.empty());
}

TEST(RadioDecoder, SilenceWhileReleasedIsLinkLostOnly) {
  ti::RadioDecoder d(ti::RadioParams{}, 1000);  // no byte at all since the start
  ti::SwitchChanges out;
  d.tick(1249, out);
  EXPECT_TRUE(out.empty());
  d.tick(1300, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, Kind::LinkLost);
  EXPECT_DOUBLE_EQ(out[0].tMs, 1250);
}

TEST(RadioDecoder, BytesResumingRestoreTheLinkFromReleased) {
  ti::RadioDecoder d;
  ti::SwitchChanges out;
  d.feed(bytes("11"), 0, out);
  d.tick(300, out);
  out.clear();
  d.feed(bytes("1"), 600, out);  // one byte could be noise: not yet
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(d.state().linkOk);
  d.feed(bytes("1"), 617, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, Kind::LinkRestored);
  EXPECT_FALSE(out[0].button1);
  EXPECT_EQ(out[1].kind, Kind::Buttons);
  EXPECT_TRUE(out[1].button1);
  EXPECT_DOUBLE_EQ(out[1].tMs, 617);
  EXPECT_TRUE(d.state().linkOk);

  ti::RadioDecoder r;  // resuming released: restored only
  out.clear();
  r.tick(251, out);
  out.clear();
  r.feed(bytes("00"), 700, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, Kind::LinkRestored);
}

TEST(RadioDecoder, GapBeforeAReadIsReportedWithoutATick) {
  ti::RadioDecoder d;
  ti::SwitchChanges out;
  d.feed(bytes("11"), 100, out);
  out.clear();
  d.feed(bytes("11"), 500, out);  // 400 ms of nothing, then bytes: lost at 350, restored at 500
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].kind, Kind::Buttons);
  EXPECT_FALSE(out[0].button1);
  EXPECT_EQ(out[1].kind, Kind::LinkLost);
  EXPECT_DOUBLE_EQ(out[1].tMs, 350);
  EXPECT_EQ(out[2].kind, Kind::LinkRestored);
  EXPECT_EQ(out[3].kind, Kind::Buttons);
  EXPECT_TRUE(out[3].button1);
}

// A stuck button after a dropout must be impossible: a held press with random
// radio dropouts, checked every ms against the definition "pressed only if a
// valid byte arrived within the last 250 ms".
TEST(RadioDecoder, NoButtonStuckThroughRandomDropouts) {
  ti::RadioDecoder d;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  ti::SwitchChanges out;
  double lastValidMs = -1e9;
  int losses = 0;
  bool inDropout = false;
  double nextByteMs = 0;
  for (int ms = 0; ms < 60000; ++ms) {
    const double t = ms;
    if (t >= nextByteMs) {
      nextByteMs += kPeriodMs;
      if (u(rng) < (inDropout ? 0.02 : 0.01)) inDropout = !inDropout;  // dropouts of ~50 bytes
      if (!inDropout) {
        d.feed(bytes("1"), t, out);
        lastValidMs = t;
      }
    }
    d.tick(t, out);
    if (t - lastValidMs >= 250) {
      ASSERT_FALSE(d.state().button1) << "stuck at t=" << t;
      ASSERT_FALSE(d.state().linkOk);
    }
  }
  for (const auto& c : out) losses += c.kind == Kind::LinkLost;
  EXPECT_GT(losses, 5);  // the script did exercise the path
}
