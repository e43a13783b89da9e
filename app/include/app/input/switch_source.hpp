#pragma once
// The switch on the tool handle (thesis §3.4) as the viewer sees it, whatever
// carries it: the radio module on a serial port, the keyboard or a foot pedal
// in the surgeon window, or the simulator's scripted presses. A source
// reports each change with its time; state() is what FrameInput::buttons gets.
#include <functional>
#include <string_view>
#include <vector>

#include "app/interaction/frame_input.hpp"

namespace ts::input {

// A monotonic clock in ms. Sources that stamp times themselves (the serial
// reader) take one, so their changes are on the caller's time axis.
using ClockMs = std::function<double()>;

// Milliseconds of std::chrono::steady_clock since the first call to the
// returned clock (so t_ms counts from the start of a command).
[[nodiscard]] ClockMs steadyClockMs();

// The overlay's and the log's text while the radio link is lost.
inline constexpr std::string_view kLinkLostWarning = "SWITCH LINK LOST";

struct SwitchChange {
  enum class Kind {
    Buttons,       // a debounced button change
    LinkLost,      // no valid byte for RadioParams::linkTimeoutMs; buttons now read released
    LinkRestored,  // valid bytes again
  };
  double tMs = 0;
  Kind kind = Kind::Buttons;
  bool button1 = false;  // the buttons after the change (released for LinkLost)
  bool button2 = false;
};

using SwitchChanges = std::vector<SwitchChange>;

class SwitchSource {
 public:
  virtual ~SwitchSource() = default;
  // The changes since the previous poll, in time order. nowMs: the caller's
  // clock (a source with its own clock, SerialSwitch, ignores it).
  virtual SwitchChanges poll(double nowMs) = 0;
  // The state after the changes returned so far.
  [[nodiscard]] virtual interaction::SwitchState state() const = 0;
};

}  // namespace ts::input
