// SerialSwitch through a pseudo-terminal pair standing in for the radio
// module: the test writes the module's bytes to the master side, the switch
// reads the slave. Real clock, but no assertion on durations: each test waits
// (with a generous deadline) for the events it expects.
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "app/input/serial_switch.hpp"
#include "app/input/switch_monitor.hpp"

namespace ti = ts::input;
namespace fs = std::filesystem;
using Kind = ti::SwitchChange::Kind;

namespace {

constexpr auto kBytePeriod = std::chrono::microseconds(16667);  // 60 Hz
constexpr auto kDeadline = std::chrono::seconds(20);            // generous: a loaded CI machine

// A pty pair: master = the radio module's side, slaveName = the "device".
struct Pty {
  int master = -1, slave = -1;
  std::string slaveName;
  Pty() {
    char name[256] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) == 0) slaveName = name;
  }
  ~Pty() { closeAll(); }
  void closeAll() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
    master = slave = -1;
  }
  void write(const std::string& s) const {
    ASSERT_EQ(::write(master, s.data(), s.size()), ssize_t(s.size()));
  }
};

// Writes `byte` at 60 Hz on a thread until stopped (or the value changed).
class RadioModule {
 public:
  explicit RadioModule(int fd) : fd_(fd), thread_([this] { run(); }) {}
  ~RadioModule() { stop(); }
  void send(char byte) { byte_ = byte; }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void run() {
    while (!stop_) {
      const char b = byte_;
      if (b != 0 && ::write(fd_, &b, 1) != 1) return;
      std::this_thread::sleep_for(kBytePeriod);
    }
  }
  int fd_;
  std::atomic<char> byte_{0};  // 0: silent
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

ti::SerialSwitchOptions options(const std::string& device) {
  ti::SerialSwitchOptions o;
  o.device = device;
  o.backoff = {20, 200};
  return o;
}

// Polls until pred holds over everything seen so far, or the deadline.
bool waitFor(ti::SwitchSource& sw, ti::SwitchChanges& seen,
             const std::function<bool(const ti::SwitchChanges&)>& pred) {
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < end) {
    for (const auto& c : sw.poll(0)) seen.push_back(c);
    if (pred(seen)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

auto hasButtons(bool b1, bool b2) {
  return [b1, b2](const ti::SwitchChanges& s) {
    for (const auto& c : s)
      if (c.kind == Kind::Buttons && c.button1 == b1 && c.button2 == b2) return true;
    return false;
  };
}

auto has(Kind kind) {
  return [kind](const ti::SwitchChanges& s) {
    for (const auto& c : s)
      if (c.kind == kind) return true;
    return false;
  };
}

int count(const ti::SwitchChanges& s, Kind kind) {
  int n = 0;
  for (const auto& c : s) n += c.kind == kind;
  return n;
}

}  // namespace

TEST(SerialSwitch, OpenErrorsNameTheDevice) {
  auto missing = ti::SerialSwitch::open(options("/nonexistent/ttyX"));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.message(), "/nonexistent/ttyX: No such file or directory");
  const fs::path file = fs::temp_directory_path() / ("ts_input_not_a_tty_" + std::to_string(::getpid()));
  { std::ofstream(file) << "0"; }
  auto notTty = ti::SerialSwitch::open(options(file.string()));
  ASSERT_FALSE(notTty);
  EXPECT_EQ(notTty.message(), file.string() + ": not a terminal");
  fs::remove(file);
}

TEST(SerialSwitch, Steady60HzStreamPressAndRelease) {
  Pty pty;
  ASSERT_FALSE(pty.slaveName.empty());
  auto sw = ti::SerialSwitch::open(options(pty.slaveName));
  ASSERT_TRUE(sw) << sw.message();
  RadioModule radio(pty.master);
  radio.send('0');
  ti::SwitchChanges seen;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  radio.send('1');
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(true, false)));
  EXPECT_TRUE((*sw)->state().button1);
  radio.send('3');
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(true, true)));
  radio.send('0');
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(false, false)));
  radio.stop();
  EXPECT_EQ(count(seen, Kind::LinkLost), 0);
  EXPECT_EQ((*sw)->garbageBytes(), 0u);
  EXPECT_GT((*sw)->validBytes(), 4u);
}

TEST(SerialSwitch, BurstsAndGarbage) {
  Pty pty;
  auto sw = ti::SerialSwitch::open(options(pty.slaveName));
  ASSERT_TRUE(sw) << sw.message();
  // 6 garbage bytes among bursts; a lone '2' inside a burst is a glitch.
  pty.write("0\r\n00");
  pty.write("1111x21");
  ti::SwitchChanges seen;
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(true, false)));
  pty.write(
      "zz\xff"
      "0000");
  ASSERT_TRUE(waitFor(**sw, seen, [&](const ti::SwitchChanges& s) {
    return hasButtons(false, false)(s) && (*sw)->validBytes() == 13u;
  }));
  EXPECT_EQ((*sw)->garbageBytes(), 6u);
  EXPECT_EQ(count(seen, Kind::Buttons), 2);  // the glitch '2' changed nothing
}

TEST(SerialSwitch, SilenceWhilePressedReleasesAndResumingRestores) {
  Pty pty;
  auto sw = ti::SerialSwitch::open(options(pty.slaveName));
  ASSERT_TRUE(sw) << sw.message();
  RadioModule radio(pty.master);
  radio.send('1');
  ti::SwitchChanges seen;
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(true, false)));
  radio.send(0);  // radio dropout while the button is held
  ASSERT_TRUE(waitFor(**sw, seen, has(Kind::LinkLost)));
  EXPECT_FALSE((*sw)->state().button1);
  EXPECT_FALSE((*sw)->state().linkOk);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[seen.size() - 2].kind, Kind::Buttons);  // released before the warning
  EXPECT_FALSE(seen[seen.size() - 2].button1);
  seen.clear();
  radio.send('1');
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(true, false)));
  EXPECT_EQ(seen.front().kind, Kind::LinkRestored);
  EXPECT_TRUE((*sw)->state().linkOk && (*sw)->state().button1);
}

// The device disappears (its tty hangs up) and a new one appears at the same
// path: the switch is pointed at a symlink that the test re-points.
TEST(SerialSwitch, DeviceDisappearingAndReappearingIsSurvived) {
  const fs::path link = fs::temp_directory_path() / ("ts_input_tty_" + std::to_string(::getpid()));
  fs::remove(link);
  auto first = std::make_unique<Pty>();
  fs::create_symlink(first->slaveName, link);
  auto sw = ti::SerialSwitch::open(options(link.string()));
  ASSERT_TRUE(sw) << sw.message();
  ti::SwitchChanges seen;
  {
    RadioModule radio(first->master);
    radio.send('1');
    ASSERT_TRUE(waitFor(**sw, seen, hasButtons(true, false)));
  }
  first.reset();  // unplugged while pressed
  ASSERT_TRUE(waitFor(**sw, seen, has(Kind::LinkLost)));
  EXPECT_FALSE((*sw)->state().button1);

  Pty second;
  const fs::path tmp = link.string() + ".new";
  fs::create_symlink(second.slaveName, tmp);
  fs::rename(tmp, link);
  RadioModule radio(second.master);
  radio.send('2');
  seen.clear();
  ASSERT_TRUE(waitFor(**sw, seen, hasButtons(false, true)));
  EXPECT_EQ(seen.front().kind, Kind::LinkRestored);
  EXPECT_GE((*sw)->reopenCount(), 1);
  radio.stop();
  sw->reset();
  fs::remove(link);
}

TEST(SerialSwitch, MonitorPrintsTheChangesAsJsonLines) {
  Pty pty;
  const ti::ClockMs clock = ti::steadyClockMs();
  auto o = options(pty.slaveName);
  o.clock = clock;
  auto sw = ti::SerialSwitch::open(o);
  ASSERT_TRUE(sw) << sw.message();
  pty.write("0011");  // pressed, then silence: released + link lost after 250 ms
  std::ostringstream out;
  ti::runSwitchMonitor(
      **sw, ti::MonitorParams{600, 5},
      [&clock, &out] {
        // End the run once the warning is printed (or after the deadline).
        const double now = clock();
        const bool done = out.str().find("link lost") != std::string::npos;
        return done || now > 20000 ? 1e9 : now;
      },
      out);
  const std::string text = out.str();
  const auto press = text.find("\"button1\": true, \"button2\": false}\n");
  const auto release = text.find("\"button1\": false, \"button2\": false}\n");
  const auto lost = text.find("\"warning\": \"link lost\"}\n");
  ASSERT_NE(press, std::string::npos) << text;
  ASSERT_NE(release, std::string::npos) << text;
  ASSERT_NE(lost, std::string::npos) << text;
  EXPECT_LT(press, release);
  EXPECT_LT(release, lost);
  EXPECT_EQ(text.rfind("{\"t_ms\": ", 0), 0u) << text;
}
