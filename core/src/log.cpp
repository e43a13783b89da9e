#include "core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace ts::log {
namespace {
std::atomic<Level> g_level{Level::Warn};
std::mutex g_mutex;
Sink g_sink;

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
  std::fprintf(stderr, "toolsight %s: %.*s\n", name(l), static_cast<int>(message.size()), message.data());
}

}  // namespace ts::log
