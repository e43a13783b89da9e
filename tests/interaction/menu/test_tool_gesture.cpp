// The tool-gesture classifier's geometry (app/interaction/tool_gesture.hpp) on
// hand-built observations, and GestureMode taking its "cross" when the
// shafts' scales are known. Expected values are worked out by hand in the comments.
#include <gtest/gtest.h>

#include "app/interaction/gesture_mode.hpp"
#include "app/interaction/tool_gesture.hpp"
#include "menu_fixture.hpp"

namespace ts::interaction {
namespace {

constexpr double kPxPerMm = 2;  // the shafts' image scale: lengths below are in mm x 2

ToolObservation tool(Eigen::Vector2d tip, Eigen::Vector2d dir, std::optional<double> jaw = std::nullopt) {
  return ToolObservation{true, tip, dir.normalized(), kPxPerMm, jaw};
}

// Grasper along -x and scissors along -y, both lines through the origin, the
// grasper's tip `g` mm and the scissors' `s` mm from it (+: the origin behind the tip).
std::pair<ToolObservation, ToolObservation> meetingAtOrigin(double g, double s) {
  return {tool({g * kPxPerMm, 0}, {-1, 0}), tool({0, s * kPxPerMm}, {0, -1})};
}

TEST(ToolGesture, ShaftPairIsWhereTheLinesCrossInMmAlongEachTool) {
  const auto [g, s] = meetingAtOrigin(5, 4);
  const ShaftPair p = shaftPair(g, s);
  ASSERT_TRUE(p.crossing);
  EXPECT_NEAR(p.angleDeg, 90, 1e-9);
  EXPECT_NEAR(p.alongGrasper, 5, 1e-9);
  EXPECT_NEAR(p.alongScissors, 4, 1e-9);
  EXPECT_NEAR(p.pointPx.norm(), 0, 1e-9);
  // 30° between the shafts: the scissors' direction (cos 30°, sin 30°) rotated from -x.
  const ShaftPair q = shaftPair(tool({10, 0}, {-1, 0}), tool({0, 0}, {-std::cos(0.5236), -std::sin(0.5236)}));
  EXPECT_NEAR(q.angleDeg, 30, 1e-3);
  EXPECT_FALSE(shaftPair(tool({0, 0}, {1, 0}), tool({0, 5}, {1, 0})).crossing);  // parallel
}

TEST(ToolGesture, TheCrossingsPlaceAlongTheShaftsNamesThePairGesture) {
  const ToolGestureParams
      p;  // cross >= 8 mm behind both; both in -17..8: mean >= -10.3 double triangle, else triangle
  const auto classify = [&p](double g, double s) {
    const auto [a, b] = meetingAtOrigin(g, s);
    return classifyToolGesture(a, b, p);
  };
  EXPECT_EQ(classify(20, 12), ToolGesture::Cross);
  EXPECT_EQ(classify(9, 30), ToolGesture::Cross);
  EXPECT_EQ(classify(-8, -6), ToolGesture::DoubleTriangle);
  EXPECT_EQ(classify(5, -9), ToolGesture::DoubleTriangle);
  EXPECT_EQ(classify(-13, -14), ToolGesture::Triangle);
  EXPECT_EQ(classify(-25, -25), ToolGesture::None);  // the lines meet far ahead of both tips
  EXPECT_EQ(classify(20, -13), ToolGesture::None);   // the two tools disagree
  // Both ahead: the mean decides. (-13 - 6) / 2 = -9.5 >= -10.3; (-8 - 13) / 2 = -10.5 < -10.3.
  EXPECT_EQ(classify(-13, -6), ToolGesture::DoubleTriangle);
  EXPECT_EQ(classify(-8, -13), ToolGesture::Triangle);
  EXPECT_EQ(classify(-18, -8), ToolGesture::None);  // one crossing beyond the jaw ends
  // Too close to parallel: 20° < 25°.
  const ToolObservation g = tool({50, 0}, {-1, 0});
  const ToolObservation s =
      tool({-40 * std::cos(0.349), 40 * std::sin(0.349)}, {std::cos(0.349), -std::sin(0.349)});
  ASSERT_NEAR(shaftPair(g, s).angleDeg, 20, 0.1);
  EXPECT_EQ(classifyToolGesture(g, s, p), ToolGesture::None);
}

TEST(ToolGesture, ALoneToolIsItsJawState) {
  ToolGestureParams p;
  p.openJawSpread = 1.1;
  const ToolObservation absent;
  EXPECT_EQ(classifyToolGesture(tool({0, 0}, {1, 0}, 1.5), absent, p), ToolGesture::OpenGraspers);
  EXPECT_EQ(classifyToolGesture(tool({0, 0}, {1, 0}, 0.7), absent, p), ToolGesture::ClosedGraspers);
  EXPECT_EQ(classifyToolGesture(absent, tool({0, 0}, {1, 0}, 1.2), p), ToolGesture::OpenScissors);
  EXPECT_EQ(classifyToolGesture(absent, tool({0, 0}, {1, 0}, 1.1), p), ToolGesture::ClosedScissors);
  // No jaw measurement (jaws outside the image): closed, the common state.
  EXPECT_EQ(classifyToolGesture(absent, tool({0, 0}, {1, 0}), p), ToolGesture::ClosedScissors);
  EXPECT_EQ(classifyToolGesture(absent, absent, p), ToolGesture::None);
  ToolObservation noScale = tool({0, 0}, {1, 0}, 1.5);
  noScale.pxPerMm = 0;  // unusable: as if absent
  EXPECT_EQ(classifyToolGesture(noScale, absent, p), ToolGesture::None);
}

TEST(ToolGesture, TheJawThresholdIsFittedWhereTheTrainingSetSplits) {
  EXPECT_DOUBLE_EQ(fitThreshold({0.6, 0.7, 0.8}, {1.2, 1.4}, 9), 1.0);
  // Overlapping: sorted 0.6c 0.9c 1.0o 1.2o 1.3c 1.5o; between 0.9 and 1.0 one error (1.3).
  EXPECT_DOUBLE_EQ(fitThreshold({0.6, 0.9, 1.3}, {1.0, 1.2, 1.5}, 9), 0.95);
  EXPECT_DOUBLE_EQ(fitThreshold({}, {1.0}, 9), 9);
  EXPECT_DOUBLE_EQ(fitThreshold({1.0}, {}, 9), 9);
}

TEST(ToolGesture, EveryGestureHasTableFourOnesName) {
  ASSERT_EQ(allToolGestures().size(), kToolGestureCount);
  EXPECT_EQ(toolGestureName(ToolGesture::OpenGraspers), "open graspers");
  EXPECT_EQ(toolGestureName(ToolGesture::DoubleTriangle), "double triangle");
  EXPECT_EQ(allToolGestures().front(), ToolGesture::None);
}

// crossPoint accepts any crossing behind both strips, also one over the jaws' roots
// (a double triangle); with the shafts' scales known the classifier must call it a cross.
TEST(GestureMode, WithShaftScalesKnownOnlyTheClassifiersCrossStartsTheHold) {
  const double diag = std::sqrt(0.5);
  MenuConfig config = MenuConfig::defaults();
  config.mode = MenuMode::Gesture;
  test::FakeNavigator nav;
  // Cross: both shafts through the centre (320, 240), 28.3 px = 14.1 mm behind each tip.
  ToolSample g = test::grasperAt({340, 220}, {-diag, diag});
  ToolSample s = test::scissorsAt({300, 220}, {diag, diag});
  g.shaftPxPerMm = s.shaftPxPerMm = kPxPerMm;
  GestureMode crossing(config, test::kFov, nav);
  int gestures = 0;
  for (int k = 0; k <= 31; ++k)
    gestures += static_cast<int>(crossing.update(test::frame(test::frameS(k), {g, s})).size());
  EXPECT_EQ(gestures, 1);
  // The same shafts at 5 px/mm: 5.7 mm behind the strips, a double triangle: no hold.
  g.shaftPxPerMm = s.shaftPxPerMm = 5;
  GestureMode jaws(config, test::kFov, nav);
  gestures = 0;
  for (int k = 0; k <= 45; ++k)
    gestures += static_cast<int>(jaws.update(test::frame(test::frameS(k), {g, s})).size());
  EXPECT_EQ(gestures, 0);
  // Without scales: the shaft geometry alone, the cross as before.
  g.shaftPxPerMm = s.shaftPxPerMm = 0;
  GestureMode legacy(config, test::kFov, nav);
  gestures = 0;
  for (int k = 0; k <= 31; ++k)
    gestures += static_cast<int>(legacy.update(test::frame(test::frameS(k), {g, s})).size());
  EXPECT_EQ(gestures, 1);
}

}  // namespace
}  // namespace ts::interaction
