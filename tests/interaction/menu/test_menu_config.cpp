#include <gtest/gtest.h>

#include "app/interaction/menu_config.hpp"

namespace ts::interaction {
namespace {

Result<MenuConfig> parse(std::string_view text) {
  const toml::table root = toml::parse(text, std::string_view("viewer.toml"));
  const toml::table* menu = root["menu"].as_table();
  return parseMenuConfig(menu ? *menu : toml::table{}, "viewer.toml");
}

TEST(MenuConfig, DefaultsOfIssue13) {
  const MenuConfig c = MenuConfig::defaults();
  EXPECT_EQ(c.mode, MenuMode::Dwell);
  EXPECT_EQ(c.pointerRole, "grasper");
  EXPECT_DOUBLE_EQ(c.ring.bandInnerFrac, 0.88);
  EXPECT_DOUBLE_EQ(c.ring.bandOuterFrac, 0.96);
  EXPECT_DOUBLE_EQ(c.ring.dwellS, 1.0);
  EXPECT_DOUBLE_EQ(c.hysteresisDeg, 2.0);
  EXPECT_DOUBLE_EQ(c.hysteresisPx, 2.0);
  EXPECT_DOUBLE_EQ(c.lostTimeoutS, 0.1);
  EXPECT_DOUBLE_EQ(c.gesture.crossHoldS, 1.0);
  EXPECT_DOUBLE_EQ(c.gesture.regionDwellS, 0.3);
  ASSERT_EQ(c.ring.main.items.size(), 4u);
  EXPECT_DOUBLE_EQ(c.ring.main.firstCentreDeg, -90.0);
  EXPECT_EQ(c.ring.main.items[0].label, "MRI");
  EXPECT_EQ(c.ring.main.items[1].label, "CT");
  EXPECT_EQ(c.ring.main.items[2].label, "X-Ray");
  EXPECT_EQ(c.ring.main.items[3].action, ItemAction::Exit);
  ASSERT_EQ(c.ring.submenu.items.size(), 3u);
  EXPECT_EQ(c.ring.submenu.items[0].action, ItemAction::Previous);
  EXPECT_EQ(c.ring.submenu.items[1].action, ItemAction::Next);
  EXPECT_EQ(c.ring.submenu.items[2].action, ItemAction::Back);
}

TEST(MenuConfig, ModeNames) {
  EXPECT_EQ(menuModeFromName("switch"), MenuMode::Switch);
  EXPECT_EQ(menuModeFromName("gesture"), MenuMode::Gesture);
  EXPECT_FALSE(menuModeFromName("mouse"));
  EXPECT_EQ(menuModeName(MenuMode::Dwell), "dwell");
}

TEST(MenuConfig, ReadsOverTheDefaults) {
  const auto c = parse(R"(
[menu]
mode = "switch"
pointer_tool = "left"
[menu.ring]
band_inner = 0.8
dwell_s = 1.5
[[menu.ring.item]]
label = "Open CT"
category = "CT"
colour = [0.0, 1.0, 0.0]
[[menu.ring.item]]
label = "Exit"
action = "exit"
[menu.gesture]
region_dwell_s = 0.5
)");
  ASSERT_TRUE(c) << c.message();
  EXPECT_EQ(c->mode, MenuMode::Switch);
  EXPECT_EQ(c->pointerTool, "left");
  EXPECT_DOUBLE_EQ(c->ring.bandInnerFrac, 0.8);
  EXPECT_DOUBLE_EQ(c->ring.bandOuterFrac, 0.96);
  EXPECT_DOUBLE_EQ(c->ring.dwellS, 1.5);
  ASSERT_EQ(c->ring.main.items.size(), 2u);
  EXPECT_EQ(c->ring.main.items[0].category, "CT");
  EXPECT_FLOAT_EQ(c->ring.main.items[0].colour.g, 1.0f);
  EXPECT_FLOAT_EQ(c->ring.main.items[0].colour.r, 0.0f);
  EXPECT_EQ(c->ring.main.items[1].action, ItemAction::Exit);
  EXPECT_EQ(c->ring.submenu.items.size(), 3u);
  EXPECT_DOUBLE_EQ(c->gesture.regionDwellS, 0.5);
}

TEST(MenuConfig, OneLineErrorsNameTheFileAndKey) {
  EXPECT_EQ(parse("[menu]\nmode = \"mouse\"\n").message(),
            "viewer.toml: menu.mode: unknown mode 'mouse' (dwell, switch, gesture)");
  EXPECT_EQ(parse("[menu]\ndwel = 1\n").message(), "viewer.toml: menu.dwel: unknown key");
  EXPECT_EQ(parse("[menu.ring]\ndwell_s = \"long\"\n").message(),
            "viewer.toml: menu.ring.dwell_s: expected a number");
  EXPECT_EQ(parse("[menu.ring]\nband_inner = 0.97\n").message(),
            "viewer.toml: menu.ring.band_outer: must exceed band_inner");
  EXPECT_EQ(
      parse("[[menu.ring.item]]\nlabel = \"CT\"\naction = \"zoom\"\n").message(),
      "viewer.toml: menu.ring.item[0].action: unknown action 'zoom' (open, exit, previous, next, back)");
  EXPECT_EQ(parse("[[menu.gesture.region]]\naction = \"exit\"\n").message(),
            "viewer.toml: menu.gesture.region[0].label: missing");
  EXPECT_EQ(parse("[[menu.ring.item]]\nlabel = \"CT\"\ncolour = [2, 0, 0]\n").message(),
            "viewer.toml: menu.ring.item[0].colour: components must be numbers in [0, 1]");
}

}  // namespace
}  // namespace ts::interaction
