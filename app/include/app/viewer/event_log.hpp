#pragma once
// The session's event log (docs/EVENTS.md): one JSON object per line. Written
// to FILE.part while the session runs and renamed to FILE when it ends, so a
// crashed session never leaves a log that looks complete under the real name.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "app/interaction/event.hpp"
#include "core/result.hpp"

namespace ts::viewer {

class EventLog {
 public:
  // An empty path: events are counted but not written.
  static Result<EventLog> open(const std::filesystem::path& path);
  EventLog() = default;
  EventLog(EventLog&&) = default;
  EventLog& operator=(EventLog&&) = default;
  ~EventLog();

  void write(const interaction::Event& event);
  // Closes and renames FILE.part to FILE.
  Status finish();
  [[nodiscard]] const std::map<std::string, int>& countsByType() const { return counts_; }

 private:
  std::filesystem::path path_, part_;
  std::ofstream file_;
  std::map<std::string, int> counts_;
  bool finished_ = false;
};

}  // namespace ts::viewer
