#pragma once
// Which switch source the user asked for, as written on the command line or
// in the viewer's settings:
//   serial:DEVICE[,BAUD]   the radio module (default 9600 baud)
//   keyboard[:KEY1,KEY2]   keys in the surgeon window or a pedal (default Space,Backspace)
//   none                   no switch (buttons always released)
#include <memory>
#include <string>
#include <string_view>

#include "app/input/key_switch.hpp"
#include "app/input/radio_decoder.hpp"
#include "app/input/serial_port.hpp"
#include "app/input/switch_source.hpp"
#include "core/result.hpp"

namespace ts::input {

struct SwitchSpec {
  enum class Kind { None, Keyboard, Serial };
  Kind kind = Kind::None;
  std::string device;                   // Serial
  int baud = SerialPort::kDefaultBaud;  // Serial
  KeyBindings keys;                     // Keyboard
};

// "TEXT: reason" when the text is none of the forms above or a baud is not
// one SerialPort accepts (the message lists them).
[[nodiscard]] Result<SwitchSpec> parseSwitchSource(std::string_view text);

// Opens the source: a SerialSwitch (first open must succeed), a KeySwitch
// (the viewer forwards keys to it: dynamic_cast<KeySwitch*>), or one that is
// always released. clock: for SerialSwitch (empty: steadyClockMs()).
[[nodiscard]] Result<std::unique_ptr<SwitchSource>> openSwitchSource(const SwitchSpec& spec,
                                                                     ClockMs clock = {},
                                                                     RadioParams radio = {});

}  // namespace ts::input
