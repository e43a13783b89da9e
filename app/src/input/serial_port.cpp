#include "app/input/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

namespace ts::input {

namespace {

struct BaudRate {
  int baud;
  speed_t speed;
};

constexpr std::array kBaudRates{
    BaudRate{1200, B1200},   BaudRate{2400, B2400},     BaudRate{4800, B4800},
    BaudRate{9600, B9600},   BaudRate{19200, B19200},   BaudRate{38400, B38400},
    BaudRate{57600, B57600}, BaudRate{115200, B115200}, BaudRate{230400, B230400},
};

constexpr std::array kBauds = [] {
  std::array<int, kBaudRates.size()> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = kBaudRates[i].baud;
  return b;
}();

std::string reason(int err) { return std::strerror(err); }

}  // namespace

void ReopenBackoff::closedAt(double nowMs) { nextAttemptMs_ = nowMs + waitMs_; }

void ReopenBackoff::failedAt(double nowMs) {
  waitMs_ = std::min(2 * waitMs_, params_.maxMs);
  nextAttemptMs_ = nowMs + waitMs_;
}

std::span<const int> SerialPort::acceptedBauds() { return kBauds; }

bool SerialPort::isAcceptedBaud(int baud) { return std::ranges::find(kBauds, baud) != kBauds.end(); }

std::string SerialPort::acceptedBaudList() {
  std::string s;
  for (const int b : kBauds) s += (s.empty() ? "" : ", ") + std::to_string(b);
  return s;
}

Status SerialPort::open() {
  close();
  const auto rate = std::ranges::find(kBaudRates, baud_, &BaudRate::baud);
  if (rate == kBaudRates.end())
    return makeError(path_ + ": baud " + std::to_string(baud_) + " is not one of " + acceptedBaudList());
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return makeError(path_ + ": " + reason(errno));
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    const int err = errno;
    ::close(fd);
    return makeError(path_ + ": " + (err == ENOTTY ? std::string("not a terminal") : reason(err)));
  }
  ::cfmakeraw(&tio);  // no echo, no line editing, no CR/NL mapping, 8 data bits
  tio.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
  tio.c_cflag |= CS8 | CREAD | CLOCAL;  // 8N1; CLOCAL: the module has no modem lines
  // VMIN 1 with O_NONBLOCK: no input is EAGAIN and 0 is end of file (a hung-up tty);
  // VMIN 0 would return 0 for both.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, rate->speed);
  ::cfsetospeed(&tio, rate->speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    const int err = errno;
    ::close(fd);
    return makeError(path_ + ": " + reason(err));
  }
  ::tcflush(fd, TCIFLUSH);  // bytes queued before we listened describe an old state
  fd_ = fd;
  return {};
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(std::exchange(fd_, -1));
}

Result<std::size_t> SerialPort::readAvailable(std::span<std::uint8_t> buf) {
  if (fd_ < 0) return makeError(path_ + ": not open");
  for (;;) {
    const ssize_t n = ::read(fd_, buf.data(), buf.size());
    if (n > 0) return static_cast<std::size_t>(n);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return std::size_t{0};
    // With O_NONBLOCK a 0 is end of file: the tty was hung up.
    const std::string why = n == 0 ? std::string("device hung up") : reason(errno);
    close();
    return makeError(path_ + ": " + why);
  }
}

void SerialPort::waitReadable(int timeoutMs) const {
  if (fd_ < 0) return;
  pollfd p{fd_, POLLIN, 0};
  ::poll(&p, 1, timeoutMs);
}

}  // namespace ts::input
