#include "app/input/switch_monitor.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <ostream>
#include <thread>

namespace ts::input {

std::string switchChangeJsonLine(const SwitchChange& change) {
  std::string line = "{\"t_ms\": " + std::to_string(std::llround(change.tMs));
  switch (change.kind) {
    case SwitchChange::Kind::Buttons:
      line += std::string(", \"button1\": ") + (change.button1 ? "true" : "false") +
              ", \"button2\": " + (change.button2 ? "true" : "false");
      break;
    case SwitchChange::Kind::LinkLost:
      line += ", \"warning\": \"link lost\"";
      break;
    case SwitchChange::Kind::LinkRestored:
      line += ", \"info\": \"link restored\"";
      break;
  }
  return line + "}";
}

interaction::Event switchEvent(const SwitchChange& change, double tS) {
  interaction::Event e;
  e.t = tS;
  switch (change.kind) {
    case SwitchChange::Kind::Buttons:
      e.type = "switch";
      e.fields["button1"] = change.button1;
      e.fields["button2"] = change.button2;
      break;
    case SwitchChange::Kind::LinkLost:
      e.type = "switch_link_lost";
      e.fields["warning"] = std::string(kLinkLostWarning);
      break;
    case SwitchChange::Kind::LinkRestored:
      e.type = "switch_link_restored";
      break;
  }
  return e;
}

Result<double> parseMonitorSeconds(std::string_view text) {
  double s = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(s) || !(s > 0))
    return makeError("--seconds: '" + std::string(text) + "' is not a finite number of seconds > 0");
  return s;
}

int runSwitchMonitor(SwitchSource& source, const MonitorParams& params, const ClockMs& clock,
                     std::ostream& out) {
  const double endMs = params.seconds * 1000.0;
  int lines = 0;
  for (;;) {
    const double now = clock();
    for (const SwitchChange& c : source.poll(now)) {
      out << switchChangeJsonLine(c) << '\n' << std::flush;
      ++lines;
    }
    if (now >= endMs) return lines;
    std::this_thread::sleep_for(std::chrono::milliseconds(params.pollIntervalMs));
  }
}

}  // namespace ts::input
