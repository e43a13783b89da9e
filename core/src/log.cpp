#include "core/log.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace ts::log {
namespace {
std::atomic<Level> g_level{Level::Warn};
std::mutex g_mutex;
Sink g_sink;

// The log's own copy of stderr, so that a LibraryOutputToLog scope (fd 2 pointed at a
// file) never captures ToolSight's lines; stderr itself when no copy can be made.
std::FILE* ownStderr() {
  static std::FILE* const out = [] {
    const int fd = ::dup(STDERR_FILENO);
    std::FILE* f = fd >= 0 ? ::fdopen(fd, "w") : nullptr;
    if (f == nullptr) {
      if (fd >= 0) ::close(fd);
      return stderr;
    }
    std::setvbuf(f, nullptr, _IONBF, 0);  // unbuffered like stderr: lines interleave in order
    return f;
  }();
  return out;
}

const char* name(Level l) {
  switch (l) {
    case Level::Debug:
      return "debug";
    case Level::Info:
      return "info";
    case Level::Warn:
      return "warning";
    case Level::Error:
      return "error";
  }
  return "?";
}
}  // namespace

void keepOwnStderr() { (void)ownStderr(); }

void setLevel(Level l) { g_level = l; }
Level level() { return g_level; }

void setSink(Sink sink) {
  std::lock_guard lock(g_mutex);
  g_sink = std::move(sink);
}

void write(Level l, std::string_view message) {
  std::lock_guard lock(g_mutex);
  if (g_sink) {
    g_sink(l, message);
    return;
  }
  if (l < g_level.load()) return;
  std::fprintf(ownStderr(), "toolsight %s: %.*s\n", name(l), static_cast<int>(message.size()),
               message.data());
}

}  // namespace ts::log
