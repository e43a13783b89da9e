#include "app/input/key_switch.hpp"

#include <algorithm>
#include <cctype>

namespace ts::input {

namespace {

bool sameKey(const std::string& a, const std::string& b) {
  return std::ranges::equal(
      a, b, [](unsigned char x, unsigned char y) { return std::tolower(x) == std::tolower(y); });
}

}  // namespace

void KeySwitch::keyEvent(const std::string& key, bool pressed, double tMs) {
  interaction::SwitchState next = latest_;
  if (sameKey(key, keys_.button1)) next.button1 = pressed;
  if (sameKey(key, keys_.button2)) next.button2 = pressed;
  if (next.button1 == latest_.button1 && next.button2 == latest_.button2) return;  // repeat or other key
  latest_ = next;
  pending_.push_back({tMs, SwitchChange::Kind::Buttons, next.button1, next.button2});
}

SwitchChanges KeySwitch::poll(double /*nowMs*/) {
  state_ = latest_;
  SwitchChanges out;
  out.swap(pending_);
  return out;
}

}  // namespace ts::input
