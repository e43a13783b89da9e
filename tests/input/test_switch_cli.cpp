// `toolsight switch` run as a user would: its errors, and its JSON lines for a
// pseudo-terminal standing in for the radio module.
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

class SwitchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ts_switch_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ts::testing::CliResult run(const std::vector<std::string>& args) {
    return ts::testing::runCli(TOOLSIGHT_EXE, args, dir_);
  }
  fs::path dir_;
};

TEST_F(SwitchCli, BadArgumentsAreOneErrorLine) {
  for (const char* bad : {"0", "nan", "inf", "2x"}) {
    const auto r = run({"switch", "serial:/dev/null", "--seconds", bad});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err, std::string("error: --seconds: '") + bad + "' is not a finite number of seconds > 0\n");
    EXPECT_EQ(r.out, "");
  }
  auto r = run({"switch", "serial:/dev/ttyTS_missing", "--seconds", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: /dev/ttyTS_missing: No such file or directory\n");
  r = run({"switch", "serial:/dev/ttyUSB0,9601"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.err,
      "error: serial:/dev/ttyUSB0,9601: baud '9601' is not one of 1200, 2400, 4800, 9600, 19200, 38400, "
      "57600, 115200, 230400\n");
  r = run({"switch", "keyboard"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: keyboard: the switch command reads a serial device (keys and pedals act in the viewer "
            "window)\n");
}

// The module sends '1' until the command has printed the press, then goes
// silent: press, release and "link lost" follow, in that order.
TEST_F(SwitchCli, PrintsPressReleaseAndLinkLost) {
  int master = -1, slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  const fs::path outFile = dir_ / "stdout.txt";
  std::atomic<bool> pressSeen{false};
  std::thread radio([&] {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!pressSeen && std::chrono::steady_clock::now() < end) {
      if (::write(master, "1", 1) != 1) return;
      std::this_thread::sleep_for(std::chrono::microseconds(16667));
      pressSeen = ts::testing::readWholeFile(outFile).find("\"button1\": true") != std::string::npos;
    }
  });
  const auto r = run({"switch", std::string("serial:") + name, "--seconds", "6"});
  pressSeen = true;
  radio.join();
  ::close(master);
  ::close(slave);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  std::smatch m[3];
  ASSERT_TRUE(
      std::regex_match(lines[0], m[0], std::regex(R"(\{"t_ms": (\d+), "button1": true, "button2": false\})")))
      << lines[0];
  ASSERT_TRUE(std::regex_match(lines[1], m[1],
                               std::regex(R"(\{"t_ms": (\d+), "button1": false, "button2": false\})")))
      << lines[1];
  ASSERT_TRUE(std::regex_match(lines[2], m[2], std::regex(R"(\{"t_ms": (\d+), "warning": "link lost"\})")))
      << lines[2];
  for (const std::string& l : lines) EXPECT_TRUE(nlohmann::json::accept(l)) << l;
  EXPECT_GE(std::stoi(m[1][1]), std::stoi(m[0][1]));
  EXPECT_EQ(m[2][1], m[1][1]);  // released at the moment the link is declared lost
  EXPECT_NE(r.err.find("SWITCH LINK LOST"), std::string::npos) << r.err;
}

}  // namespace
