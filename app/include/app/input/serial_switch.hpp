#pragma once
// The radio switch on a serial port: a reader thread stamps each read with
// the clock as the bytes arrive and feeds the RadioDecoder, so the 250 ms
// link timeout measures the radio, not how often the viewer polls (a frame
// that stalls while a scan loads is no dropout). The device disappearing is
// survived: the port closes, the link times out, the thread reopens the path
// with exponential back-off and the link is restored when bytes resume.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/input/radio_decoder.hpp"
#include "app/input/serial_port.hpp"
#include "app/input/switch_source.hpp"
#include "core/log.hpp"
#include "core/result.hpp"

namespace ts::input {

struct SerialSwitchOptions {
  std::string device;  // e.g. /dev/ttyUSB0
  int baud = SerialPort::kDefaultBaud;
  RadioParams radio;
  BackoffParams backoff;
  int waitSliceMs = 20;  // longest blocking wait of the reader (bounds shutdown and tick latency)
  ClockMs clock;         // called from the reader thread too; empty: steadyClockMs()
};

class SerialSwitch final : public SwitchSource {
 public:
  // Opens the device (this first open must succeed: "DEVICE: reason") and
  // starts the reader.
  static Result<std::unique_ptr<SerialSwitch>> open(SerialSwitchOptions options);
  ~SerialSwitch() override;
  SerialSwitch(const SerialSwitch&) = delete;
  SerialSwitch& operator=(const SerialSwitch&) = delete;

  // Drains the changes the reader found (stamped on options.clock; nowMs is
  // not used) and logs link loss ("SWITCH LINK LOST"), restoration and port
  // errors / reopens.
  SwitchChanges poll(double nowMs) override;
  [[nodiscard]] interaction::SwitchState state() const override;

  [[nodiscard]] std::uint64_t garbageBytes() const;
  [[nodiscard]] std::uint64_t validBytes() const;
  // Reopen attempts that succeeded since open().
  [[nodiscard]] int reopenCount() const;
  [[nodiscard]] const std::string& device() const { return options_.device; }

 private:
  explicit SerialSwitch(SerialSwitchOptions options);
  void readLoop();
  void readOnce();
  void tryReopen();

  SerialSwitchOptions options_;
  SerialPort port_;        // reader thread only (after open())
  ReopenBackoff backoff_;  // reader thread only

  mutable std::mutex mutex_;  // guards the fields below
  RadioDecoder decoder_;
  SwitchChanges pending_;
  std::vector<std::pair<log::Level, std::string>> pendingLog_;  // written by poll(), on the caller's thread
  interaction::SwitchState reported_;                           // state after the changes poll() returned
  int reopenCount_ = 0;

  std::atomic<bool> stop_{false};
  std::thread reader_;
};

}  // namespace ts::input
