#include <gtest/gtest.h>

#include "app/interaction/ring_menu.hpp"
#include "menu_fixture.hpp"

namespace ts::interaction {
namespace {

using test::at;
using test::frameS;
using test::kBandMidPx;
using test::kFov;
using test::tipFrame;
using test::types;

constexpr double kCtDeg = 0;      // 3 o'clock
constexpr double kMriDeg = -90;   // 12 o'clock
constexpr double kExitDeg = 180;  // 9 o'clock
// Default submenu: Previous centred at 210, Next at 330, Back at 90 degrees.
constexpr double kPreviousDeg = 210;
constexpr double kNextDeg = 330;
constexpr double kBackDeg = 90;
const Eigen::Vector2d kCentre = kFov.centre;

struct RingFixture {
  explicit RingFixture(MenuMode mode = MenuMode::Dwell) : config(MenuConfig::defaults()) {
    config.mode = mode;
    nav.entries["CT"] = {{"CT chest"}, {"CT abdomen"}, {"CT pelvis"}};
    menu.emplace(config, kFov, nav);
  }
  EventList step(double tS, std::optional<Eigen::Vector2d> tip, bool button1 = false) {
    return menu->update(tipFrame(tS, tip, button1));
  }
  // Frames k0..k1 inclusive with the tip at `tip`; the events of each frame keyed by k.
  std::map<int, EventList> hold(int k0, int k1, std::optional<Eigen::Vector2d> tip) {
    return test::eventsByFrame(k0, k1, [&](int k) { return step(frameS(k), tip); });
  }
  MenuConfig config;
  test::FakeNavigator nav;
  std::optional<RingMenu> menu;
};

TEST(RingMenuDwell, ActivatesOnTheFirstFrameOneSecondAfterEntering) {
  RingFixture f;
  EXPECT_TRUE(f.hold(0, 2, kCentre).empty());
  // Enter CT on frame 3 (0.1 s); 30 frames later is 1.1 s: the sums of 1/30 are not exact.
  const auto events = f.hold(3, 40, at(kCtDeg, kBandMidPx));
  ASSERT_EQ(events.size(), 3u);  // entered CT, activated CT, entered the submenu's Next
  ASSERT_TRUE(events.count(3));
  EXPECT_EQ(events.at(3).at(0).toJsonLine(), R"({"t":0.1,"type":"menu_entered","item":"CT"})");
  ASSERT_TRUE(events.count(33));
  EXPECT_EQ(events.at(33).at(0).toJsonLine(),
            R"({"t":1.1,"type":"menu_activated","item":"CT","path":"main/CT","mode":"dwell"})");
  EXPECT_EQ(events.at(33).at(1).toJsonLine(),
            R"({"t":1.1,"type":"scan_opened","category":"CT","series":"CT chest","index":0})");
  EXPECT_EQ(types(events.at(34)), std::vector<std::string>{"menu_entered"});
  EXPECT_EQ(f.nav.calls, std::vector<std::string>{"open CT 0"});
}

TEST(RingMenuDwell, IrregularFramesActivateOnTheFirstFrameAtOrPastTheDwell) {
  RingFixture f;
  EXPECT_EQ(types(f.step(0.20, at(kCtDeg, kBandMidPx))), std::vector<std::string>{"menu_entered"});
  EXPECT_TRUE(f.step(0.70, at(kCtDeg, kBandMidPx)).empty());
  EXPECT_TRUE(f.step(1.1999, at(kCtDeg, kBandMidPx)).empty());  // 0.9999 s: not yet
  EXPECT_EQ(types(f.step(1.26, at(kCtDeg, kBandMidPx))),
            (std::vector<std::string>{"menu_activated", "scan_opened"}));
}

TEST(RingMenuDwell, ProgressArcGrowsOverTheHighlightedSector) {
  RingFixture f;
  f.step(0.0, at(kCtDeg, kBandMidPx));
  f.step(0.5, at(kCtDeg, kBandMidPx));
  const MenuDraw d = f.menu->draw();
  ASSERT_EQ(d.sectors.size(), 4u);
  EXPECT_FALSE(d.sectors[0].highlighted);
  EXPECT_TRUE(d.sectors[1].highlighted);
  EXPECT_DOUBLE_EQ(d.sectors[1].innerR, 176.0);
  EXPECT_DOUBLE_EQ(d.sectors[1].outerR, 192.0);
  ASSERT_TRUE(d.progress);
  EXPECT_DOUBLE_EQ(d.progress->startDeg, -45.0);
  EXPECT_DOUBLE_EQ(d.progress->endDeg, 0.0);  // half of the 90 deg sector after half the dwell
  EXPECT_DOUBLE_EQ(d.progress->radius, 184.0);
  EXPECT_EQ(d.labels[0].text, "MRI");
  EXPECT_EQ(d.labels[3].text, "Exit");
}

TEST(RingMenuDwell, PassingThroughASectorInLessThanTheDwellActivatesNothing) {
  RingFixture f;
  // Sweep along the band from Exit's middle through MRI to CT's middle in 1.8 s:
  // 0.9 s inside MRI (90 deg at 100 deg/s).
  EventList all;
  for (int k = 0; k <= 54; ++k) {
    EventList e = f.step(frameS(k), at(kExitDeg + 100.0 * frameS(k), kBandMidPx));
    all.insert(all.end(), e.begin(), e.end());
  }
  for (const Event& e : all) EXPECT_EQ(e.type, "menu_entered") << e.toJsonLine();
  ASSERT_EQ(all.size(), 3u);  // Exit, MRI, CT
  EXPECT_EQ(all[1].fields["item"], "MRI");
}

TEST(RingMenuDwell, NoiseAtASectorBorderNeitherRestartsTheDwellNorFlipsSectors) {
  RingFixture f;
  // The CT / X-Ray border is at 45 deg; the tip enters CT at 44 and jitters
  // +-1.4 deg about 45.5 (within the 2 deg hysteresis) and +-1.5 px across the
  // band's inner edge at 176 px (within 2 px).
  std::map<int, EventList> events;
  for (int k = 0; k <= 31; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const double deg = k == 0 ? 44.0 : 45.5 + 1.4 * sign;
    const double r = k == 0 ? kBandMidPx : 176.0 + 1.5 * sign;
    EventList e = f.step(frameS(k), at(deg, r));
    if (!e.empty()) events[k] = e;
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events.at(0).at(0).fields["item"], "CT");
  EXPECT_EQ(events.at(30).at(0).type, "menu_activated");
  EXPECT_EQ(events.at(30).at(0).fields["item"], "CT");
}

TEST(RingMenuDwell, MovingPastTheHysteresisEntersTheNeighbourAndRestartsTheDwell) {
  RingFixture f;
  f.step(0.0, at(44, kBandMidPx));
  EXPECT_TRUE(f.step(0.5, at(46.5, kBandMidPx)).empty());
  const EventList e = f.step(0.6, at(47.5, kBandMidPx));
  ASSERT_EQ(types(e), std::vector<std::string>{"menu_entered"});
  EXPECT_EQ(e[0].fields["item"], "X-Ray");
  EXPECT_TRUE(f.step(1.5, at(47.5, kBandMidPx)).empty());  // 0.9 s in X-Ray
  EXPECT_EQ(types(f.step(1.6, at(47.5, kBandMidPx)))[0], "menu_activated");
}

TEST(RingMenuDwell, ToolLostForAtMostTheTimeoutKeepsTheDwell) {
  RingFixture f;
  f.step(frameS(0), at(kCtDeg, kBandMidPx));
  for (int k = 1; k <= 3; ++k) EXPECT_TRUE(f.step(frameS(k), std::nullopt).empty());  // unseen 0.1 s
  EXPECT_TRUE(f.hold(4, 29, at(kCtDeg, kBandMidPx)).empty());
  EXPECT_EQ(types(f.step(frameS(30), at(kCtDeg, kBandMidPx)))[0], "menu_activated");
}

TEST(RingMenuDwell, ToolLostForLongerThanTheTimeoutRestartsTheDwell) {
  RingFixture f;
  f.step(frameS(0), at(kCtDeg, kBandMidPx));
  for (int k = 1; k <= 4; ++k) f.step(frameS(k), std::nullopt);  // unseen 0.133 s
  const auto events = f.hold(5, 35, at(kCtDeg, kBandMidPx));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(types(events.at(5)), std::vector<std::string>{"menu_entered"});
  EXPECT_EQ(types(events.at(35))[0], "menu_activated");
}

TEST(RingMenuDwell, UntrustedPointerAndOtherToolsNeverActivate) {
  RingFixture f;
  EventList all;
  for (int k = 0; k <= 60; ++k) {
    ToolSample untrusted = test::grasperAt(at(kCtDeg, kBandMidPx));
    untrusted.trusted = false;
    ToolSample scissors = test::scissorsAt(at(kMriDeg, kBandMidPx));
    EventList e = f.menu->update(test::frame(frameS(k), {scissors, untrusted}));
    all.insert(all.end(), e.begin(), e.end());
  }
  EXPECT_TRUE(all.empty());
}

TEST(RingMenuDwell, StayingAfterAnActivationDoesNotActivateTheSubmenuSectorUnderTheTip) {
  RingFixture f;
  f.hold(0, 30, at(kCtDeg, kBandMidPx));  // CT activated on frame 30; the submenu's Next is under the tip
  ASSERT_EQ(f.menu->submenuOf(), "CT");
  const auto events = f.hold(31, 120, at(kCtDeg, kBandMidPx));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events.at(31).at(0).toJsonLine(), R"({"t":1.033,"type":"menu_entered","item":"Next"})");
  EXPECT_FALSE(f.menu->draw().progress);
}

TEST(RingMenuDwell, SubmenuNextPreviousStepTheScansAndBackReturns) {
  RingFixture f;
  f.hold(0, 30, at(kCtDeg, kBandMidPx));
  int k = 31;
  // Each choice: leave the band for a frame, then hold the sector until activation.
  auto choose = [&](double deg) {
    f.step(frameS(k++), kCentre);
    EventList got;
    for (int i = 0; i < 40 && got.empty(); ++i) {
      for (Event& e : f.step(frameS(k++), at(deg, kBandMidPx)))
        if (e.type != "menu_entered") got.push_back(e);
    }
    return got;
  };
  EventList e = choose(kNextDeg);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].fields["path"], "main/CT/Next");
  EXPECT_EQ(e[1].type, "scan_step");
  EXPECT_EQ(e[1].fields["index"], 1);
  EXPECT_EQ(e[1].fields["series"], "CT abdomen");
  e = choose(kNextDeg);
  EXPECT_EQ(e.at(1).fields["index"], 2);
  e = choose(kNextDeg);  // the last scan: nothing to step to
  EXPECT_EQ(types(e), std::vector<std::string>{"menu_activated"});
  e = choose(kPreviousDeg);
  EXPECT_EQ(e.at(0).fields["item"], "Previous");
  EXPECT_EQ(e.at(1).fields["index"], 1);
  e = choose(kBackDeg);
  EXPECT_EQ(types(e), std::vector<std::string>{"menu_activated"});
  EXPECT_FALSE(f.menu->submenuOf());
  EXPECT_EQ(f.menu->draw().labels.at(0).text, "MRI");
  EXPECT_EQ(f.nav.calls, (std::vector<std::string>{"open CT 0", "open CT 1", "open CT 2", "open CT 1"}));
  e = choose(kExitDeg);
  EXPECT_EQ(types(e), (std::vector<std::string>{"menu_activated", "scan_closed"}));
  EXPECT_EQ(f.nav.calls.back(), "close");
  EXPECT_FALSE(f.menu->cursor().category());
}

TEST(RingMenuDwell, ACategoryWithoutScansShowsNoneAndOpensNothing) {
  RingFixture f;
  const auto events = f.hold(0, 30, at(kMriDeg, kBandMidPx));
  ASSERT_TRUE(events.count(30));
  EXPECT_EQ(events.at(30).at(1).toJsonLine(), R"({"t":1.0,"type":"scan_none","category":"MRI"})");
  EXPECT_TRUE(f.nav.calls.empty());
  EXPECT_FALSE(f.menu->submenuOf());
  const MenuDraw d = f.menu->draw();
  ASSERT_TRUE(d.status);
  EXPECT_EQ(d.status->text, "MRI: none");
  EXPECT_NEAR(d.status->px.x(), 320.0, 1e-9);
  EXPECT_NEAR(d.status->px.y(), 240.0 - 160.0, 1e-9);  // (0.88 - 0.08) * 200 px above the centre
  f.step(3.0, kCentre);                                // 2 s later: gone
  EXPECT_FALSE(f.menu->draw().status);
}

TEST(RingMenuDwell, AnUnreadableScanShowsUnavailableAndNextMovesPastIt) {
  RingFixture f;
  f.nav.entries["CT"][0].readable = false;
  const auto events = f.hold(0, 30, at(kCtDeg, kBandMidPx));
  EXPECT_EQ(
      events.at(30).at(1).toJsonLine(),
      R"({"t":1.0,"type":"scan_unavailable","category":"CT","index":0,"reason":"CT chest: cannot be read"})");
  EXPECT_EQ(f.menu->draw().status->text, "CT: unavailable");
  EXPECT_EQ(f.menu->submenuOf(), "CT");
  f.step(frameS(31), kCentre);
  const auto next = f.hold(32, 62, at(kNextDeg, kBandMidPx));
  ASSERT_TRUE(next.count(62));
  EXPECT_EQ(next.at(62).at(1).fields["index"], 1);
  EXPECT_FALSE(f.menu->draw().status);
}

TEST(RingMenuSwitch, APressInASectorActivatesAtOnceWithoutDwell) {
  RingFixture f(MenuMode::Switch);
  f.step(0.0, at(kCtDeg, kBandMidPx));
  const EventList e = f.step(0.1, at(kCtDeg, kBandMidPx), true);
  ASSERT_EQ(types(e), (std::vector<std::string>{"menu_activated", "scan_opened"}));
  EXPECT_EQ(e[0].toJsonLine(),
            R"({"t":0.1,"type":"menu_activated","item":"CT","path":"main/CT","mode":"switch"})");
  EXPECT_FALSE(f.menu->draw().progress);
}

TEST(RingMenuSwitch, DwellingWithoutAPressActivatesNothing) {
  RingFixture f(MenuMode::Switch);
  const auto events = f.hold(0, 90, at(kCtDeg, kBandMidPx));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(types(events.at(0)), std::vector<std::string>{"menu_entered"});
}

TEST(RingMenuSwitch, APressOutsideTheRingActivatesNothing) {
  RingFixture f(MenuMode::Switch);
  EXPECT_TRUE(f.step(0.0, kCentre, true).empty());
  EXPECT_TRUE(f.step(0.1, std::nullopt, false).empty());
  EXPECT_TRUE(f.step(0.5, std::nullopt, true).empty());
}

TEST(RingMenuSwitch, BounceAndAHeldButtonActivateOnce) {
  RingFixture f(MenuMode::Switch);
  f.step(frameS(0), at(kCtDeg, kBandMidPx));
  // pressed, released, pressed again within 0.2 s: contact bounce; then held.
  const std::vector<bool> button{true, false, true, true, true, true, true, true, true};
  int activations = 0;
  for (std::size_t i = 0; i < button.size(); ++i)
    for (const Event& e : f.step(frameS(1 + static_cast<int>(i)), at(kCtDeg, kBandMidPx), button[i]))
      activations += e.type == "menu_activated";
  EXPECT_EQ(activations, 1);
}

TEST(RingMenuSwitch, TwoDeliberatePressesOnNextStepTwice) {
  RingFixture f(MenuMode::Switch);
  f.step(0.0, at(kCtDeg, kBandMidPx));
  f.step(0.1, at(kCtDeg, kBandMidPx), true);  // CT: the submenu's Next is under the tip
  f.step(0.2, at(kCtDeg, kBandMidPx), false);
  EXPECT_EQ(types(f.step(0.4, at(kCtDeg, kBandMidPx), true)),
            (std::vector<std::string>{"menu_activated", "scan_step"}));
  f.step(0.5, at(kCtDeg, kBandMidPx), false);
  const EventList e = f.step(0.7, at(kCtDeg, kBandMidPx), true);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[1].fields["index"], 2);
}

TEST(RingMenuSwitch, AButtonHeldAcrossARadioDropoutIsNotANewPress) {
  RingFixture f(MenuMode::Switch);
  f.step(0.0, at(kCtDeg, kBandMidPx));
  f.step(0.1, at(kCtDeg, kBandMidPx), true);  // CT
  // Link down, buttons read released; the only event is the tip entering the submenu's Next.
  EXPECT_EQ(types(f.menu->update(test::frame(0.5, {test::grasperAt(at(kCtDeg, kBandMidPx))}, false, false))),
            std::vector<std::string>{"menu_entered"});
  EXPECT_TRUE(f.step(0.9, at(kCtDeg, kBandMidPx), true).empty());
}

}  // namespace
}  // namespace ts::interaction
