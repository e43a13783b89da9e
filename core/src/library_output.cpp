#include "core/library_output.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <utility>

#include "core/log.hpp"

namespace ts {
namespace {

struct Capture {
  std::mutex mutex;
  int depth = 0;
  int savedStderr = -1;       // the original fd 2 while a capture runs
  std::FILE* file = nullptr;  // where fd 2 points meanwhile
};

Capture& capture() {
  static Capture c;
  return c;
}

// If the process dies inside a scope (a library's assertion), what it printed last
// is its only explanation: the handler copies the captured text to the real stderr,
// then lets the signal do what it did before (async-signal-safe calls only).
std::atomic<int> g_capturedFd{-1}, g_realStderrFd{-1};
struct sigaction g_previous[2];
constexpr int kFatalSignals[2] = {SIGABRT, SIGSEGV};

void copyCaptureAndDie(int signal) {
  const int from = g_capturedFd.load(), to = g_realStderrFd.load();
  if (from >= 0 && to >= 0 && ::lseek(from, 0, SEEK_SET) == 0) {
    char buffer[4096];
    for (ssize_t n = ::read(from, buffer, sizeof buffer); n > 0; n = ::read(from, buffer, sizeof buffer))
      if (::write(to, buffer, static_cast<std::size_t>(n)) != n) break;
  }
  for (int i = 0; i < 2; ++i)
    if (kFatalSignals[i] == signal) ::sigaction(signal, &g_previous[i], nullptr);
  ::raise(signal);
}

void watchFatalSignals(int capturedFd, int realStderrFd) {
  g_capturedFd = capturedFd;
  g_realStderrFd = realStderrFd;
  struct sigaction a {};
  a.sa_handler = copyCaptureAndDie;
  sigemptyset(&a.sa_mask);
  a.sa_flags = static_cast<int>(SA_RESETHAND);
  for (int i = 0; i < 2; ++i) ::sigaction(kFatalSignals[i], &a, &g_previous[i]);
}

void unwatchFatalSignals() {
  for (int i = 0; i < 2; ++i) ::sigaction(kFatalSignals[i], &g_previous[i], nullptr);
  g_capturedFd = -1;
  g_realStderrFd = -1;
}

// Lines of `file` (from its start) to the debug log, then closes it.
void drain(std::FILE* file, const std::string& context) {
  std::rewind(file);
  std::string line;
  for (int ch = std::fgetc(file);; ch = std::fgetc(file)) {
    if (ch == EOF || ch == '\n') {
      if (!line.empty()) log::debug(context + ": " + line);
      line.clear();
      if (ch == EOF) break;
    } else if (line.size() < 1000) {
      line.push_back(static_cast<char>(ch));
    }
  }
  std::fclose(file);
}

}  // namespace

LibraryOutputToLog::LibraryOutputToLog(std::string context) : context_(std::move(context)) {
  if (!LibraryOutputToLog::kCaptures) return;
  Capture& c = capture();
  std::lock_guard lock(c.mutex);
  if (c.depth++ > 0) return;
  log::keepOwnStderr();
  std::fflush(stderr);
  c.file = std::tmpfile();
  c.savedStderr = c.file != nullptr ? ::dup(STDERR_FILENO) : -1;
  if (c.savedStderr < 0 || ::dup2(::fileno(c.file), STDERR_FILENO) < 0) {
    // Nothing captured: the library's lines stay on stderr (no worse than without the scope).
    if (c.savedStderr >= 0) ::close(c.savedStderr);
    if (c.file != nullptr) std::fclose(c.file);
    c.savedStderr = -1;
    c.file = nullptr;
    return;
  }
  watchFatalSignals(::fileno(c.file), c.savedStderr);
}

LibraryOutputToLog::~LibraryOutputToLog() {
  if (!LibraryOutputToLog::kCaptures) return;
  Capture& c = capture();
  std::FILE* captured = nullptr;
  {
    std::lock_guard lock(c.mutex);
    if (--c.depth > 0 || c.file == nullptr) return;
    unwatchFatalSignals();
    std::fflush(stderr);
    ::dup2(c.savedStderr, STDERR_FILENO);
    ::close(c.savedStderr);
    c.savedStderr = -1;
    captured = std::exchange(c.file, nullptr);
  }
  drain(captured, context_);
}

}  // namespace ts
