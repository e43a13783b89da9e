#pragma once
// The switch from keys in the surgeon window: the keyboard (button 1 = Space,
// button 2 = Backspace) or a USB foot pedal that shows up as a keyboard
// (configure the keys it sends). The viewer forwards every key press and
// release by name; key repeat while held changes nothing. The link is
// always ok.
#include <string>

#include "app/input/switch_source.hpp"

namespace ts::input {

struct KeyBindings {
  std::string button1 = "Space";  // key names compare case-insensitively
  std::string button2 = "Backspace";
};

class KeySwitch final : public SwitchSource {
 public:
  explicit KeySwitch(KeyBindings keys = {}) : keys_(std::move(keys)) {}

  // A key went down (pressed) or up at tMs; other keys are ignored.
  void keyEvent(const std::string& key, bool pressed, double tMs);

  SwitchChanges poll(double nowMs) override;
  [[nodiscard]] interaction::SwitchState state() const override { return state_; }
  [[nodiscard]] const KeyBindings& keys() const { return keys_; }

 private:
  KeyBindings keys_;
  interaction::SwitchState latest_;  // after every key event so far
  interaction::SwitchState state_;   // after the changes poll() returned
  SwitchChanges pending_;
};

}  // namespace ts::input
