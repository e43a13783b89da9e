#pragma once
// A serial port for the radio switch's receiving module (thesis §3.4.1, the
// "robot module" on RS-232 / a USB adapter): termios raw 8N1 at a chosen
// baud, non-blocking, reads whatever has arrived. A device that disappears
// (USB unplugged, read error or hang-up) closes the port; ReopenBackoff says
// when to try again.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/result.hpp"

namespace ts::input {

// Exponential back-off between reopen attempts: the first retry after
// initialMs, each failure doubles the wait up to maxMs, success resets it.
struct BackoffParams {
  double initialMs = 100;
  double maxMs = 2000;
};

class ReopenBackoff {
 public:
  explicit ReopenBackoff(BackoffParams params = {}) : params_(params), waitMs_(params.initialMs) {}
  // The port closed at nowMs: the next attempt is due after the current wait.
  void closedAt(double nowMs);
  [[nodiscard]] bool due(double nowMs) const { return nowMs >= nextAttemptMs_; }
  // An attempt at nowMs failed: wait twice as long (capped) before the next.
  void failedAt(double nowMs);
  void succeeded() { waitMs_ = params_.initialMs; }
  [[nodiscard]] double waitMs() const { return waitMs_; }

 private:
  BackoffParams params_;
  double waitMs_;
  double nextAttemptMs_ = 0;
};

class SerialPort {
 public:
  static constexpr int kDefaultBaud = 9600;  // the PAN802154 modules' RS-232 default (appendix A)
  // The rates open() accepts, ascending.
  [[nodiscard]] static std::span<const int> acceptedBauds();
  [[nodiscard]] static bool isAcceptedBaud(int baud);
  // "1200, 2400, ..., 230400" for messages.
  [[nodiscard]] static std::string acceptedBaudList();

  SerialPort(std::string path, int baud) : path_(std::move(path)), baud_(baud) {}
  ~SerialPort() { close(); }
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens (or reopens) the device: O_NOCTTY | O_NONBLOCK, raw 8N1, receiver
  // on, modem lines ignored, input queue flushed. "PATH: reason" on failure
  // (including "not a terminal" for a file that is no tty).
  Status open();
  void close();
  [[nodiscard]] bool isOpen() const { return fd_ >= 0; }

  // Reads up to buf.size() bytes that have arrived; 0 when none. A read
  // error or hang-up closes the port and returns "PATH: reason".
  Result<std::size_t> readAvailable(std::span<std::uint8_t> buf);
  // Waits up to timeoutMs for input or hang-up (poll(2)); returns at once
  // when the port is closed.
  void waitReadable(int timeoutMs) const;

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] int baud() const { return baud_; }

 private:
  std::string path_;
  int baud_;
  int fd_ = -1;
};

}  // namespace ts::input
