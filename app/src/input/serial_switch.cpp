#include "app/input/serial_switch.hpp"

#include <array>
#include <chrono>
#include <cmath>

namespace ts::input {

namespace {

constexpr std::size_t kReadChunk = 256;  // 4 s of the radio's 60 bytes/s

}  // namespace

SerialSwitch::SerialSwitch(SerialSwitchOptions options)
    : options_(std::move(options)),
      port_(options_.device, options_.baud),
      backoff_(options_.backoff),
      decoder_(options_.radio, options_.clock()) {}

Result<std::unique_ptr<SerialSwitch>> SerialSwitch::open(SerialSwitchOptions options) {
  if (!options.clock) options.clock = steadyClockMs();
  std::unique_ptr<SerialSwitch> sw(new SerialSwitch(std::move(options)));
  if (Status s = sw->port_.open(); !s) return s.error();
  sw->reader_ = std::thread([p = sw.get()] { p->readLoop(); });
  return sw;
}

SerialSwitch::~SerialSwitch() {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
}

void SerialSwitch::readLoop() {
  while (!stop_) {
    if (port_.isOpen()) {
      port_.waitReadable(options_.waitSliceMs);
      readOnce();
    } else {
      tryReopen();
    }
  }
}

void SerialSwitch::readOnce() {
  std::array<std::uint8_t, kReadChunk> buf{};
  Result<std::size_t> n = port_.readAvailable(buf);
  const double now = options_.clock();
  const std::lock_guard lock(mutex_);
  if (!n) {
    backoff_.closedAt(now);
    pendingLog_.emplace_back(log::Level::Warn, n.message() + "; reopening with back-off");
    decoder_.tick(now, pending_);
    return;
  }
  decoder_.feed(std::span(buf.data(), *n), now, pending_);  // no bytes: a tick
}

void SerialSwitch::tryReopen() {
  const double now = options_.clock();
  if (backoff_.due(now)) {
    if (port_.open()) {
      backoff_.succeeded();
      const std::lock_guard lock(mutex_);
      ++reopenCount_;
      pendingLog_.emplace_back(log::Level::Info, options_.device + ": reopened");
      return;
    }
    backoff_.failedAt(now);
  }
  {
    const std::lock_guard lock(mutex_);
    decoder_.tick(now, pending_);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(options_.waitSliceMs));
}

SwitchChanges SerialSwitch::poll(double /*nowMs*/) {
  SwitchChanges changes;
  std::vector<std::pair<log::Level, std::string>> messages;
  {
    const std::lock_guard lock(mutex_);
    changes.swap(pending_);
    messages.swap(pendingLog_);
    reported_ = decoder_.state();
  }
  for (const auto& [level, m] : messages) log::write(level, "switch: " + m);
  for (const SwitchChange& c : changes) {
    if (c.kind == SwitchChange::Kind::LinkLost)
      log::warn("switch: " + options_.device + ": " + std::string(kLinkLostWarning) + " (no valid byte for " +
                std::to_string(std::lround(options_.radio.linkTimeoutMs)) + " ms; buttons released)");
    else if (c.kind == SwitchChange::Kind::LinkRestored)
      log::info("switch: " + options_.device + ": link restored");
  }
  return changes;
}

interaction::SwitchState SerialSwitch::state() const {
  const std::lock_guard lock(mutex_);
  return reported_;
}

std::uint64_t SerialSwitch::garbageBytes() const {
  const std::lock_guard lock(mutex_);
  return decoder_.garbageBytes();
}

std::uint64_t SerialSwitch::validBytes() const {
  const std::lock_guard lock(mutex_);
  return decoder_.validBytes();
}

int SerialSwitch::reopenCount() const {
  const std::lock_guard lock(mutex_);
  return reopenCount_;
}

}  // namespace ts::input
