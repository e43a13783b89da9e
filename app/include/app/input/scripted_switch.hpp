#pragma once
// Scripted presses, e.g. from the simulator's keyframes (sim::Keyframe::
// switches): the state at a time is that of the last sample at or before it,
// the first sample's before it (as sim::poseAt steps switches). The link is
// always ok.
#include <vector>

#include "app/input/switch_source.hpp"
#include "core/result.hpp"

namespace ts::input {

struct SwitchSample {
  double tMs = 0;
  bool button1 = false;
  bool button2 = false;
};

class ScriptedSwitch final : public SwitchSource {
 public:
  // samples: tMs strictly increasing (an error says which sample is not).
  static Result<ScriptedSwitch> create(std::vector<SwitchSample> samples);

  // The state at tMs.
  [[nodiscard]] interaction::SwitchState stateAt(double tMs) const;

  // The changes at samples in (previous poll, nowMs]; a poll back in time (a
  // looped simulation) reports one change to the state at nowMs if it differs.
  SwitchChanges poll(double nowMs) override;
  [[nodiscard]] interaction::SwitchState state() const override { return state_; }

 private:
  explicit ScriptedSwitch(std::vector<SwitchSample> samples);

  std::vector<SwitchSample> samples_;
  double lastPollMs_;
  interaction::SwitchState state_;
};

}  // namespace ts::input
