// The other switch sources (keys / pedal, scripted presses), the source
// parser, the back-off schedule and the monitor's JSON lines; fake time.
#include <gtest/gtest.h>

#include <sstream>

#include "app/input/key_switch.hpp"
#include "app/input/scripted_switch.hpp"
#include "app/input/serial_port.hpp"
#include "app/input/switch_monitor.hpp"
#include "app/input/switch_spec.hpp"

namespace ti = ts::input;
using Kind = ti::SwitchChange::Kind;

TEST(KeySwitch, SpaceAndBackspaceAreTheButtons) {
  ti::KeySwitch k;
  k.keyEvent("Space", true, 10);
  k.keyEvent("space", true, 40);  // key repeat: no change
  k.keyEvent("A", true, 50);      // not a switch key
  k.keyEvent("BackSpace", true, 60);
  EXPECT_FALSE(k.state().button1);  // not polled yet
  auto changes = k.poll(70);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_DOUBLE_EQ(changes[0].tMs, 10);
  EXPECT_TRUE(changes[0].button1);
  EXPECT_FALSE(changes[0].button2);
  EXPECT_DOUBLE_EQ(changes[1].tMs, 60);
  EXPECT_TRUE(changes[1].button1 && changes[1].button2);
  EXPECT_TRUE(k.state().button1 && k.state().button2 && k.state().linkOk);
  k.keyEvent("Space", false, 80);
  changes = k.poll(90);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].button1);
  EXPECT_TRUE(changes[0].button2);
  EXPECT_TRUE(k.poll(100).empty());
}

TEST(KeySwitch, PedalKeysAreConfigurable) {
  ti::KeySwitch pedal(ti::KeyBindings{"F13", "F14"});
  pedal.keyEvent("Space", true, 0);
  pedal.keyEvent("F14", true, 5);
  const auto changes = pedal.poll(10);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].button1);
  EXPECT_TRUE(changes[0].button2);
}

TEST(ScriptedSwitch, StepsAtSamplesAndHoldsOutside) {
  auto s = ti::ScriptedSwitch::create(
      {{100, false, false}, {200, true, false}, {300, true, true}, {400, false, false}});
  ASSERT_TRUE(s) << s.message();
  EXPECT_FALSE(s->stateAt(0).button1);
  EXPECT_FALSE(s->stateAt(199.9).button1);
  EXPECT_TRUE(s->stateAt(200).button1);
  EXPECT_TRUE(s->stateAt(350).button2);
  EXPECT_FALSE(s->stateAt(1e6).button1);

  EXPECT_TRUE(s->poll(150).empty());
  auto changes = s->poll(320);  // two samples passed within one poll: both reported
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_DOUBLE_EQ(changes[0].tMs, 200);
  EXPECT_TRUE(changes[0].button1 && !changes[0].button2);
  EXPECT_DOUBLE_EQ(changes[1].tMs, 300);
  EXPECT_TRUE(changes[1].button1 && changes[1].button2);
  EXPECT_TRUE(s->state().button2);
  changes = s->poll(50);  // the simulation looped
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].button1 || changes[0].button2);
  EXPECT_FALSE(s->state().button1);

  // Held before the first sample, like sim::poseAt.
  auto held = ti::ScriptedSwitch::create({{500, true, false}});
  ASSERT_TRUE(held);
  EXPECT_TRUE(held->state().button1);
  EXPECT_TRUE(held->poll(1000).empty());
}

TEST(ScriptedSwitch, SamplesOutOfOrderAreAnError) {
  const auto s = ti::ScriptedSwitch::create({{100, false, false}, {100, true, false}});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(),
            "switch script: sample 1: t_ms 100.000000 is not after the previous sample's 100.000000");
}

TEST(SwitchSpec, ParsesTheThreeForms) {
  auto s = ti::parseSwitchSource("serial:/dev/ttyUSB0");
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->kind, ti::SwitchSpec::Kind::Serial);
  EXPECT_EQ(s->device, "/dev/ttyUSB0");
  EXPECT_EQ(s->baud, 9600);
  s = ti::parseSwitchSource("serial:/dev/ttyUSB1,115200");
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->device, "/dev/ttyUSB1");
  EXPECT_EQ(s->baud, 115200);
  s = ti::parseSwitchSource("keyboard");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, ti::SwitchSpec::Kind::Keyboard);
  EXPECT_EQ(s->keys.button1, "Space");
  EXPECT_EQ(s->keys.button2, "Backspace");
  s = ti::parseSwitchSource("keyboard:F13,F14");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->keys.button1, "F13");
  EXPECT_EQ(s->keys.button2, "F14");
  s = ti::parseSwitchSource("none");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, ti::SwitchSpec::Kind::None);
}

TEST(SwitchSpec, ErrorsNameTheTextAndTheReason) {
  const std::string bauds = "1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400";
  EXPECT_EQ(ti::parseSwitchSource("serial:/dev/ttyUSB0,9601").message(),
            "serial:/dev/ttyUSB0,9601: baud '9601' is not one of " + bauds);
  EXPECT_EQ(ti::parseSwitchSource("serial:/dev/ttyUSB0,fast").message(),
            "serial:/dev/ttyUSB0,fast: baud 'fast' is not one of " + bauds);
  EXPECT_EQ(ti::parseSwitchSource("serial:/dev/ttyUSB0,").message(),
            "serial:/dev/ttyUSB0,: baud '' is not one of " + bauds);
  const std::string forms = "expected serial:DEVICE[,BAUD], keyboard[:KEY1,KEY2] or none";
  EXPECT_EQ(ti::parseSwitchSource("serial:").message(), "serial:: no device after serial: (" + forms + ")");
  EXPECT_EQ(ti::parseSwitchSource("/dev/ttyUSB0").message(), "/dev/ttyUSB0: " + forms);
  EXPECT_EQ(ti::parseSwitchSource("keyboard:F13").message(), "keyboard:F13: " + forms);
  EXPECT_EQ(ti::parseSwitchSource("keyboards").message(), "keyboards: " + forms);
  EXPECT_EQ(ti::parseSwitchSource("").message(), "switch source '': " + forms);
}

TEST(SwitchSpec, NoneIsAlwaysReleased) {
  auto s = ti::openSwitchSource(ti::SwitchSpec{});
  ASSERT_TRUE(s);
  EXPECT_TRUE((*s)->poll(1000).empty());
  EXPECT_FALSE((*s)->state().button1 || (*s)->state().button2);
  EXPECT_TRUE((*s)->state().linkOk);
  auto k = ti::openSwitchSource(*ti::parseSwitchSource("keyboard:F1,F2"));
  ASSERT_TRUE(k);
  auto* keys = dynamic_cast<ti::KeySwitch*>(k->get());
  ASSERT_NE(keys, nullptr);
  EXPECT_EQ(keys->keys().button1, "F1");
}

TEST(ReopenBackoff, DoublesUpToTheCapAndResets) {
  ti::ReopenBackoff b(ti::BackoffParams{100, 700});
  b.closedAt(1000);
  EXPECT_FALSE(b.due(1099));
  EXPECT_TRUE(b.due(1100));
  b.failedAt(1100);
  EXPECT_DOUBLE_EQ(b.waitMs(), 200);
  EXPECT_FALSE(b.due(1299));
  EXPECT_TRUE(b.due(1300));
  b.failedAt(1300);
  b.failedAt(1700);
  EXPECT_DOUBLE_EQ(b.waitMs(), 700);  // 800 capped
  b.succeeded();
  EXPECT_DOUBLE_EQ(b.waitMs(), 100);
}

TEST(SwitchMonitor, JsonLines) {
  EXPECT_EQ(ti::switchChangeJsonLine({1234.4, Kind::Buttons, true, false}),
            R"({"t_ms": 1234, "button1": true, "button2": false})");
  EXPECT_EQ(ti::switchChangeJsonLine({1500.5, Kind::LinkLost, false, false}),
            R"({"t_ms": 1501, "warning": "link lost"})");
  EXPECT_EQ(ti::switchChangeJsonLine({2100, Kind::LinkRestored, false, false}),
            R"({"t_ms": 2100, "info": "link restored"})");
  EXPECT_EQ(ti::switchEvent({1500, Kind::LinkLost, false, false}, 2.5).toJsonLine(),
            R"({"t":2.5,"type":"switch_link_lost","warning":"SWITCH LINK LOST"})");
  EXPECT_EQ(ti::switchEvent({1500, Kind::Buttons, false, true}, 2.5).toJsonLine(),
            R"({"t":2.5,"type":"switch","button1":false,"button2":true})");
}

TEST(SwitchMonitor, SecondsMustBeFiniteAndPositive) {
  EXPECT_DOUBLE_EQ(*ti::parseMonitorSeconds("2.5"), 2.5);
  for (const char* bad : {"0", "-1", "nan", "inf", "", "2s", "1e400"})
    EXPECT_EQ(ti::parseMonitorSeconds(bad).message(),
              std::string("--seconds: '") + bad + "' is not a finite number of seconds > 0")
        << bad;
}

TEST(SwitchMonitor, PrintsEachChangeUntilTheEnd) {
  auto s = ti::ScriptedSwitch::create(
      {{0, false, false}, {300, true, false}, {600, false, false}, {5000, true, true}});
  ASSERT_TRUE(s);
  double fakeNow = 0;
  const ti::ClockMs clock = [&fakeNow] { return fakeNow += 50; };  // each poll 50 ms later
  std::ostringstream out;
  const int lines = ti::runSwitchMonitor(*s, ti::MonitorParams{1.0, 0}, clock, out);
  EXPECT_EQ(lines, 2);
  EXPECT_EQ(out.str(),
            "{\"t_ms\": 300, \"button1\": true, \"button2\": false}\n"
            "{\"t_ms\": 600, \"button1\": false, \"button2\": false}\n");
}
