#include <gtest/gtest.h>

#include "app/interaction/gesture_mode.hpp"
#include "menu_fixture.hpp"

namespace ts::interaction {
namespace {

using test::at;
using test::frameS;
using test::grasperAt;
using test::kFov;
using test::scissorsAt;
using test::types;

const double kDiag = std::sqrt(0.5);
// Both shafts pass through the FOV centre (320, 240), 28.3 px from each tip.
const ToolSample kCrossGrasper = grasperAt({340, 220}, {-kDiag, kDiag});
const ToolSample kCrossScissors = scissorsAt({300, 220}, {kDiag, kDiag});

TEST(CrossPoint, WhereTheShaftsMeet) {
  const auto p = crossPoint(kCrossGrasper, kCrossScissors, kFov, MenuConfig::defaults().gesture);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 320.0, 1e-9);
  EXPECT_NEAR(p->y(), 240.0, 1e-9);
}

TEST(CrossPoint, NotACross) {
  const GestureParams g = MenuConfig::defaults().gesture;
  ToolSample parallel = kCrossScissors;
  parallel.shaftDirPx = kCrossGrasper.shaftDirPx;
  EXPECT_FALSE(crossPoint(kCrossGrasper, parallel, kFov, g));
  ToolSample beyondTheTip = kCrossScissors;  // the lines meet behind the scissors' tip
  beyondTheTip.shaftDirPx = -kCrossScissors.shaftDirPx;
  EXPECT_FALSE(crossPoint(kCrossGrasper, beyondTheTip, kFov, g));
  ToolSample untrusted = kCrossScissors;
  untrusted.trusted = false;
  EXPECT_FALSE(crossPoint(kCrossGrasper, untrusted, kFov, g));
  ToolSample noShaft = kCrossScissors;
  noShaft.shaftDirPx = {0, 0};
  EXPECT_FALSE(crossPoint(kCrossGrasper, noShaft, kFov, g));
  // The same cross 80 px right of the centre: beyond 0.35 * 200 = 70 px.
  ToolSample g2 = kCrossGrasper, s2 = kCrossScissors;
  g2.tipPx.x() += 80;
  s2.tipPx.x() += 80;
  EXPECT_FALSE(crossPoint(g2, s2, kFov, g));
  g2.tipPx.x() -= 20;  // 60 px: near enough
  s2.tipPx.x() -= 20;
  EXPECT_TRUE(crossPoint(g2, s2, kFov, g));
}

struct GestureFixture {
  GestureFixture() : config(MenuConfig::defaults()) {
    config.mode = MenuMode::Gesture;
    nav.entries["CT"] = {{"CT chest"}};
    mode.emplace(config, kFov, nav);
  }
  // Frames k0..k1 with the cross formed (or only the grasper at `tip`).
  std::map<int, EventList> cross(int k0, int k1) { return run(k0, k1, {kCrossGrasper, kCrossScissors}); }
  std::map<int, EventList> tip(int k0, int k1, const Eigen::Vector2d& px) {
    return run(k0, k1, {grasperAt(px), scissorsAt({100, 400}, {-1, 0})});
  }
  std::map<int, EventList> run(int k0, int k1, const std::vector<ToolSample>& tools) {
    return test::eventsByFrame(k0, k1, [&](int k) { return mode->update(test::frame(frameS(k), tools)); });
  }
  MenuConfig config;
  test::FakeNavigator nav;
  std::optional<GestureMode> mode;
};

TEST(GestureMode, HoldingTheCrossOneSecondSwitchesToTheAugmentedView) {
  GestureFixture f;
  EXPECT_TRUE(f.tip(0, 14, {320, 240}).empty());
  EXPECT_TRUE(f.mode->draw().sectors.empty());  // no ring in gesture mode
  const auto events = f.cross(15, 50);          // from 0.5 s
  ASSERT_EQ(events.size(), 1u);
  ASSERT_TRUE(events.count(45));  // 1.5 s
  EXPECT_EQ(events.at(45).at(0).toJsonLine(), R"({"t":1.5,"type":"gesture","name":"cross","held_s":1.0})");
  EXPECT_TRUE(f.mode->augmented());
  const MenuDraw d = f.mode->draw();
  ASSERT_EQ(d.sectors.size(), 4u);
  EXPECT_DOUBLE_EQ(d.sectors[0].innerR, 90.0);  // outside the central disc, 0.45 * 200
  EXPECT_DOUBLE_EQ(d.sectors[0].outerR, 200.0);
  EXPECT_EQ(d.labels[2].text, "X-Ray");
}

TEST(GestureMode, HoldProgressIsShownWhileTheCrossIsHeld) {
  GestureFixture f;
  f.cross(0, 15);  // 0.5 s held
  const MenuDraw d = f.mode->draw();
  ASSERT_TRUE(d.progress);
  EXPECT_DOUBLE_EQ(d.progress->startDeg, -90.0);
  EXPECT_NEAR(d.progress->endDeg, 90.0, 1e-9);
}

TEST(GestureMode, ACrossBrokenForAtMostTheTimeoutKeepsTheHold) {
  GestureFixture f;
  f.cross(0, 10);
  f.tip(11, 13, {340, 220});  // three frames without the cross
  const auto events = f.cross(14, 40);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events.count(30));
}

TEST(GestureMode, ACrossBrokenForLongerRestartsTheHold) {
  GestureFixture f;
  f.cross(0, 10);
  f.tip(11, 14, {340, 220});  // four frames
  const auto events = f.cross(15, 50);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events.count(45));
  EXPECT_EQ(events.at(45).at(0).fields["held_s"], 1.0);
}

TEST(GestureMode, TheGrasperTipInARegionForAThirdOfASecondSelectsIt) {
  GestureFixture f;
  f.cross(0, 30);
  ASSERT_TRUE(f.mode->augmented());
  EXPECT_TRUE(f.tip(31, 60, {330, 250}).empty());  // in the central disc: nothing
  const auto events = f.tip(61, 120, at(0, 150));  // CT, right
  ASSERT_EQ(events.size(), 1u);
  ASSERT_TRUE(events.count(70));  // 61 + 9 frames = 0.3 s
  EXPECT_EQ(events.at(70).at(0).toJsonLine(), R"({"t":2.333,"type":"region_selected","item":"CT"})");
  EXPECT_EQ(events.at(70).at(1).type, "scan_opened");
  const auto exit = f.tip(121, 140, at(180, 150));  // Exit, left
  ASSERT_TRUE(exit.count(130));
  EXPECT_EQ(types(exit.at(130)), (std::vector<std::string>{"region_selected", "scan_closed"}));
  EXPECT_EQ(exit.at(130).at(0).fields["item"], "Exit");
  EXPECT_FALSE(f.mode->augmented());
  EXPECT_TRUE(f.mode->draw().sectors.empty());
  EXPECT_EQ(f.nav.calls, (std::vector<std::string>{"open CT 0", "close"}));
}

TEST(GestureMode, PassingThroughARegionFasterThanTheDwellSelectsNothing) {
  GestureFixture f;
  f.cross(0, 30);
  f.tip(31, 38, at(0, 150));  // 8 frames: 0.233 s in CT
  EXPECT_TRUE(f.tip(39, 60, {320, 240}).empty());
}

}  // namespace
}  // namespace ts::interaction
