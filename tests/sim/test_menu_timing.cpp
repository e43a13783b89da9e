// `toolsight report menus` as a library (issue 13 §4): the simulated
// operator's pieces as numbers, then one subject's trial over the four targets
// for the dwell and the switch ring, rendered, tracked and fed to the menus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// Each activation happens, on the target; a dwell activates 1.0 s after the tip
// entered the sector (later only by tracking gaps up to the lost timeout); the
// switch, on the same reaches (same seed), is faster than the dwell.
TEST_F(MenuTimingTest, OneTrialPerTargetActivatesEachTarget) {
  MenuTimingOptions o = MenuTimingOptions::quick();
  o.fps = 10;  // ~200 frames: the dwell still ends on a frame (1.0 s = 10 frames)
  o.ordinaryS = 0;
  auto r = runMenuTiming(ctx(), o);
  ASSERT_TRUE(r) << r.message();
  std::cout << formatMenuTimingReport(*r);
  ASSERT_EQ(r->trials.size(), 8u);
  double dwellSum = 0, switchSum = 0;
  for (const TimingTrial& t : r->trials) {
    const std::string what = std::string(interaction::menuModeName(t.system)) + " " + t.target;
    EXPECT_TRUE(t.correct()) << what << ": activated '" << t.activated << "'";
    EXPECT_GT(t.activationS, t.reactionS) << what;
    ASSERT_TRUE(t.hasFromEntered) << what;
    if (t.system == MenuMode::Dwell) {
      EXPECT_GE(t.fromEnteredS, 1.0 - 1e-6) << what;
      EXPECT_LE(t.fromEnteredS, 1.0 + 0.1 + 1e-6) << what;
      dwellSum += t.activationS;
    } else {
      EXPECT_GE(t.presses, 1) << what;
      EXPECT_LT(t.fromEnteredS, 1.0) << what;
      switchSum += t.activationS;
    }
  }
  EXPECT_LT(switchSum, dwellSum);
}

}  // namespace
}  // namespace ts::report
