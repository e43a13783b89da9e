#include "app/input/switch_spec.hpp"

#include <charconv>

#include "app/input/serial_switch.hpp"

namespace ts::input {

namespace {

constexpr std::string_view kSerialPrefix = "serial:";
constexpr std::string_view kKeyboard = "keyboard";
constexpr std::string_view kNone = "none";
constexpr std::string_view kForms = "expected serial:DEVICE[,BAUD], keyboard[:KEY1,KEY2] or none";

// "none": no switch is fitted; the buttons never press.
class NoSwitch final : public SwitchSource {
 public:
  SwitchChanges poll(double /*nowMs*/) override { return {}; }
  [[nodiscard]] interaction::SwitchState state() const override { return {}; }
};

Result<SwitchSpec> parseSerial(std::string_view text, std::string_view rest) {
  const auto fail = [&](const std::string& why) { return makeError(std::string(text) + ": " + why); };
  SwitchSpec spec;
  spec.kind = SwitchSpec::Kind::Serial;
  const std::size_t comma = rest.rfind(',');
  spec.device = std::string(rest.substr(0, comma));
  if (spec.device.empty()) return fail("no device after serial: (" + std::string(kForms) + ")");
  if (comma == std::string_view::npos) return spec;
  const std::string_view baudText = rest.substr(comma + 1);
  int baud = 0;
  const auto [end, ec] = std::from_chars(baudText.data(), baudText.data() + baudText.size(), baud);
  if (ec != std::errc() || end != baudText.data() + baudText.size() || !SerialPort::isAcceptedBaud(baud))
    return fail("baud '" + std::string(baudText) + "' is not one of " + SerialPort::acceptedBaudList());
  spec.baud = baud;
  return spec;
}

Result<SwitchSpec> parseKeyboard(std::string_view text, std::string_view rest) {
  SwitchSpec spec;
  spec.kind = SwitchSpec::Kind::Keyboard;
  if (rest.empty()) return spec;
  const std::size_t comma = rest.find(',');
  if (rest.front() != ':' || comma == std::string_view::npos || comma == 1 || comma + 1 == rest.size() ||
      rest.find(',', comma + 1) != std::string_view::npos)
    return makeError(std::string(text) + ": " + std::string(kForms));
  spec.keys.button1 = std::string(rest.substr(1, comma - 1));
  spec.keys.button2 = std::string(rest.substr(comma + 1));
  return spec;
}

}  // namespace

Result<SwitchSpec> parseSwitchSource(std::string_view text) {
  if (text == kNone) return SwitchSpec{};
  if (text.starts_with(kSerialPrefix)) return parseSerial(text, text.substr(kSerialPrefix.size()));
  if (text.starts_with(kKeyboard)) return parseKeyboard(text, text.substr(kKeyboard.size()));
  return makeError((text.empty() ? std::string("switch source ''") : std::string(text)) + ": " +
                   std::string(kForms));
}

Result<std::unique_ptr<SwitchSource>> openSwitchSource(const SwitchSpec& spec, ClockMs clock,
                                                       RadioParams radio) {
  switch (spec.kind) {
    case SwitchSpec::Kind::Serial: {
      SerialSwitchOptions o;
      o.device = spec.device;
      o.baud = spec.baud;
      o.radio = radio;
      o.clock = std::move(clock);
      auto sw = SerialSwitch::open(std::move(o));
      if (!sw) return sw.error();
      return std::unique_ptr<SwitchSource>(std::move(*sw));
    }
    case SwitchSpec::Kind::Keyboard:
      return std::unique_ptr<SwitchSource>(std::make_unique<KeySwitch>(spec.keys));
    case SwitchSpec::Kind::None:
      break;
  }
  return std::unique_ptr<SwitchSource>(std::make_unique<NoSwitch>());
}

}  // namespace ts::input
