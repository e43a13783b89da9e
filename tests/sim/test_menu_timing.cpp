// `toolsight report menus` as a library (issue 13 §4): the simulated
// operator's pieces as numbers, then one subject's trial over the four targets
// for the dwell and the switch ring, rendered, tracked and fed to the menus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "app/report/menu_timing.hpp"
#include "vulkan_fixture.hpp"

namespace ts::report {
namespace {

using interaction::MenuMode;

TEST(SimulatedOperator, MinimumJerkStartsAndEndsAtRestAndIsSymmetric) {
  EXPECT_DOUBLE_EQ(minimumJerk(0), 0);
  EXPECT_DOUBLE_EQ(minimumJerk(1), 1);
  EXPECT_DOUBLE_EQ(minimumJerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(minimumJerk(-1), 0);
  EXPECT_DOUBLE_EQ(minimumJerk(2), 1);
  // s(0.25) = 10/64 - 15/256 + 6/1024 by hand; velocity s' = 30τ²(1-τ)²: peak 1.875 at τ = 0.5.
  EXPECT_NEAR(minimumJerk(0.25), 0.103515625, 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR((minimumJerk(0.5 + h) - minimumJerk(0.5 - h)) / (2 * h), 1.875, 1e-6);
  EXPECT_NEAR((minimumJerk(h) - minimumJerk(0)) / h, 0, 1e-6);
  const Reach r{{0, 0, 70}, {10, -20, 70}, 2.0};
  EXPECT_NEAR((r.at(1.0) - Eigen::Vector3d(5, -10, 70)).norm(), 0, 1e-12);
  EXPECT_NEAR((r.at(5.0) - r.to).norm(), 0, 1e-12);
}

TEST(SimulatedOperator, FittsDurationIsShannonFormulation) {
  OperatorParams p;
  p.fittsAS = 0.2;
  p.fittsBSPerBit = 0.5;
  EXPECT_DOUBLE_EQ(fittsDurationS(30, 10, p), 0.2 + 0.5 * 2);  // log2(4) = 2 bits
  EXPECT_DOUBLE_EQ(fittsDurationS(0, 10, p), 0.2);
}

TEST(SimulatedOperator, TremorHasTheConfiguredRmsAndNoMean) {
  OperatorParams p;
  std::mt19937 rng(3);
  const Tremor tremor(p, rng);
  Eigen::Vector3d sum(0, 0, 0), sq(0, 0, 0);
  const int n = 200000;  // 200 s at 1 kHz
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v = tremor.at(i * 1e-3);
    sum += v;
    sq += v.cwiseProduct(v);
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum[a] / n, 0, 0.02);
    EXPECT_NEAR(std::sqrt(sq[a] / n), p.tremorRmsMm, 0.1 * p.tremorRmsMm);
  }
}

TEST(SimulatedOperator, LatencyMedianIsTheConfiguredOne) {
  std::mt19937 rng(11);
  std::vector<double> v;
  for (int i = 0; i < 4001; ++i) v.push_back(drawLatency(0.4, 0.25, rng));
  std::nth_element(v.begin(), v.begin() + 2000, v.end());
  EXPECT_NEAR(v[2000], 0.4, 0.02);
}

class MenuTimingTest : public ts::testing::VulkanTest {};

// Every switch trial activates its target; the dwell ring activates at least
// three of the four (tracking at 0.88-0.96 R drops frames, and a gap longer
// than the lost timeout restarts the dwell: CT times out with this seed). A
// dwell activates 1.0 s after the tip entered the sector (later only by gaps
// up to the lost timeout); the switch, on the same reaches (same seed), is
// faster than the dwell.
TEST_F(MenuTimingTest, OneTrialPerTargetActivatesEachTarget) {
  MenuTimingOptions o = MenuTimingOptions::quick();
  o.fps = 10;          // the dwell still ends on a frame (1.0 s = 10 frames)
  o.supersample = 2;   // half the rendering of the report's frames
  o.ringTimeoutS = 5;  // a trial that fails costs 50 frames
  o.ordinaryS = 0;
  auto r = runMenuTiming(ctx(), o);
  ASSERT_TRUE(r) << r.message();
  std::cout << formatMenuTimingReport(*r);
  ASSERT_EQ(r->trials.size(), 8u);
  std::map<std::string, double> dwellS;
  int dwellActivated = 0;
  for (const TimingTrial& t : r->trials)
    if (t.system == MenuMode::Dwell && t.correct()) {
      ++dwellActivated;
      dwellS[t.target] = t.activationS;
      ASSERT_TRUE(t.hasFromEntered) << t.target;
      EXPECT_GE(t.fromEnteredS, 1.0 - 1e-6) << t.target;
      EXPECT_LE(t.fromEnteredS, 1.0 + 0.1 + 1e-6) << t.target;
      EXPECT_GT(t.activationS, t.reactionS + 1.0) << t.target;
    }
  EXPECT_GE(dwellActivated, 3);
  double dwellSum = 0, switchSum = 0;
  for (const TimingTrial& t : r->trials) {
    if (t.system != MenuMode::Switch) continue;
    EXPECT_TRUE(t.correct()) << "switch " << t.target << ": activated '" << t.activated << "'";
    EXPECT_GE(t.presses, 1) << t.target;
    ASSERT_TRUE(t.hasFromEntered) << t.target;
    EXPECT_LT(t.fromEnteredS, 1.0) << t.target;
    EXPECT_GT(t.activationS, t.reactionS) << t.target;
    if (dwellS.count(t.target)) {
      dwellSum += dwellS[t.target];
      switchSum += t.activationS;
    }
  }
  EXPECT_LT(switchSum, dwellSum);
}

// All three systems, one trial per target, with the ordinary-motion run
// (`toolsight report menus --quick` plus the gesture mode; minutes of rendering).
TEST_F(MenuTimingTest, DISABLED_AllThreeSystemsOneTrial) {
  MenuTimingOptions o = MenuTimingOptions::quick();
  o.systems = {MenuMode::Gesture, MenuMode::Dwell, MenuMode::Switch};
  o.fps = 15;
  o.ordinaryS = 20;
  auto r = runMenuTiming(ctx(), o);
  ASSERT_TRUE(r) << r.message();
  std::cout << formatMenuTimingReport(*r);
  for (const TimingTrial& t : r->trials)
    if (t.system == MenuMode::Gesture) {
      EXPECT_TRUE(t.correct()) << "gesture " << t.target;
    }
}

}  // namespace
}  // namespace ts::report
