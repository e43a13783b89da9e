#pragma once
// The core of `toolsight switch SOURCE [--seconds N]` (docs/INPUT.md): polls a
// source and prints one JSON line per change, so a user can check their
// hardware. Also the switch's entries for the session's event log.
#include <iosfwd>
#include <limits>
#include <string>
#include <string_view>

#include "app/input/switch_source.hpp"
#include "app/interaction/event.hpp"
#include "core/result.hpp"

namespace ts::input {

struct MonitorParams {
  double seconds = std::numeric_limits<double>::infinity();  // run time; infinity: until interrupted
  int pollIntervalMs = 5;                                    // well under the radio's 16.7 ms byte period
};

// One line, t_ms rounded from the change's clock (0 = start of the command):
//   {"t_ms": 1234, "button1": true, "button2": false}
//   {"t_ms": 1500, "warning": "link lost"}
//   {"t_ms": 2100, "info": "link restored"}
[[nodiscard]] std::string switchChangeJsonLine(const SwitchChange& change);

// The event-log entry for a change at stream time tS: "switch" {button1,
// button2}, "switch_link_lost" {warning: "SWITCH LINK LOST"}, "switch_link_restored".
[[nodiscard]] interaction::Event switchEvent(const SwitchChange& change, double tS);

// --seconds: a finite number > 0, else "--seconds: 'TEXT' is not ...".
[[nodiscard]] Result<double> parseMonitorSeconds(std::string_view text);

// Polls source until clock() reaches params.seconds (clock: ms from the start
// of the command, the same clock the source stamps with) and writes one line
// per change to out, flushed as it happens. Returns the number of lines.
int runSwitchMonitor(SwitchSource& source, const MonitorParams& params, const ClockMs& clock,
                     std::ostream& out);

}  // namespace ts::input
