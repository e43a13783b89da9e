#include "app/viewer/event_log.hpp"

namespace ts::viewer {

namespace fs = std::filesystem;

Result<EventLog> EventLog::open(const fs::path& path) {
  EventLog log;
  if (path.empty()) return log;
  log.path_ = path;
  log.part_ = fs::path(path.string() + ".part");
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  log.file_.open(log.part_, std::ios::binary | std::ios::trunc);
  if (!log.file_) return makeError(path.string() + ": cannot be written");
  return log;
}

EventLog::~EventLog() {
  if (!finished_ && file_.is_open()) {
    file_.close();  // an unfinished session keeps its .part file, never the real name
  }
}

void EventLog::write(const interaction::Event& event) {
  ++counts_[event.type];
  if (file_.is_open()) file_ << event.toJsonLine() << '\n';
}

Status EventLog::finish() {
  finished_ = true;
  if (!file_.is_open()) return {};
  file_.close();
  if (!file_) return makeError(path_.string() + ": write failed");
  std::error_code ec;
  fs::rename(part_, path_, ec);
  if (ec) return makeError(path_.string() + ": " + ec.message());
  return {};
}

}  // namespace ts::viewer
