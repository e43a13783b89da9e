// toolsight switch SOURCE [--seconds N]: the handle switch's changes as JSON
// lines on stdout (docs/INPUT.md), to check the radio module and its wiring.
#include <iostream>
#include <memory>
#include <string>

#include "app/cli.hpp"
#include "app/input/switch_monitor.hpp"
#include "app/input/switch_spec.hpp"

namespace ts::cli {

namespace {

struct SwitchArgs {
  std::string source;
  std::string seconds;  // empty: until interrupted
};

int runSwitch(const SwitchArgs& a) {
  input::MonitorParams params;
  if (!a.seconds.empty()) {
    const Result<double> s = input::parseMonitorSeconds(a.seconds);
    if (!s) return fail(s.message());
    params.seconds = *s;
  }
  const Result<input::SwitchSpec> spec = input::parseSwitchSource(a.source);
  if (!spec) return fail(spec.message());
  if (spec->kind != input::SwitchSpec::Kind::Serial)
    return fail(a.source +
                ": the switch command reads a serial device (keys and pedals act in the viewer window)");
  const input::ClockMs clock = input::steadyClockMs();  // t_ms from the start of the command
  auto source = input::openSwitchSource(*spec, clock);
  if (!source) return fail(source.message());
  input::runSwitchMonitor(**source, params, clock, std::cout);
  return 0;
}

}  // namespace

void registerSwitch(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<SwitchArgs>();
  auto* sub =
      app.add_subcommand("switch", "Print the handle switch's changes as JSON lines (check the hardware)");
  sub->add_option("SOURCE", args->source, "serial:DEVICE[,BAUD] (raw 8N1, default 9600 baud)")->required();
  sub->add_option("--seconds", args->seconds, "stop after N seconds (default: until interrupted)");
  sub->footer("Example: toolsight switch serial:/dev/ttyUSB0,9600 --seconds 10");
  sub->callback([args, &outcome] { outcome.status = runSwitch(*args); });
}

}  // namespace ts::cli
