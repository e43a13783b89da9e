#include "app/input/scripted_switch.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace ts::input {

namespace {

bool sameButtons(const interaction::SwitchState& a, const SwitchSample& b) {
  return a.button1 == b.button1 && a.button2 == b.button2;
}

}  // namespace

Result<ScriptedSwitch> ScriptedSwitch::create(std::vector<SwitchSample> samples) {
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (!(samples[i].tMs > samples[i - 1].tMs))
      return makeError("switch script: sample " + std::to_string(i) + ": t_ms " +
                       std::to_string(samples[i].tMs) + " is not after the previous sample's " +
                       std::to_string(samples[i - 1].tMs));
  return ScriptedSwitch(std::move(samples));
}

ScriptedSwitch::ScriptedSwitch(std::vector<SwitchSample> samples)
    : samples_(std::move(samples)), lastPollMs_(-std::numeric_limits<double>::infinity()) {
  state_ = stateAt(lastPollMs_);
}

interaction::SwitchState ScriptedSwitch::stateAt(double tMs) const {
  if (samples_.empty()) return {};
  const auto after = std::ranges::upper_bound(samples_, tMs, {}, &SwitchSample::tMs);
  const SwitchSample& s = after == samples_.begin() ? samples_.front() : *(after - 1);
  return {s.button1, s.button2, true};
}

SwitchChanges ScriptedSwitch::poll(double nowMs) {
  SwitchChanges out;
  if (nowMs < lastPollMs_) {
    const interaction::SwitchState at = stateAt(nowMs);
    if (at.button1 != state_.button1 || at.button2 != state_.button2)
      out.push_back({nowMs, SwitchChange::Kind::Buttons, at.button1, at.button2});
    state_ = at;
  } else {
    const auto first = std::ranges::upper_bound(samples_, lastPollMs_, {}, &SwitchSample::tMs);
    for (auto s = first; s != samples_.end() && s->tMs <= nowMs; ++s) {
      if (sameButtons(state_, *s)) continue;
      state_ = {s->button1, s->button2, true};
      out.push_back({s->tMs, SwitchChange::Kind::Buttons, s->button1, s->button2});
    }
  }
  lastPollMs_ = nowMs;
  return out;
}

}  // namespace ts::input
