#pragma once
// The project's log: levelled lines to stderr, plus an optional sink so tests
// can capture (and fail on) messages such as Vulkan validation reports.
// Never log patient identifiers (names, IDs): log SOP Instance UIDs instead.
#include <functional>
#include <string_view>

namespace ts::log {

enum class Level { Debug = 0, Info = 1, Warn = 2, Error = 3 };

void setLevel(Level level);
Level level();

using Sink = std::function<void(Level, std::string_view)>;
// Replaces the sink (nullptr restores stderr). Thread-safe.
void setSink(Sink sink);

void write(Level level, std::string_view message);
// Takes the log's own copy of stderr now, if not yet taken (LibraryOutputToLog
// calls it before it points fd 2 elsewhere).
void keepOwnStderr();
inline void debug(std::string_view m) { write(Level::Debug, m); }
inline void info(std::string_view m) { write(Level::Info, m); }
inline void warn(std::string_view m) { write(Level::Warn, m); }
inline void error(std::string_view m) { write(Level::Error, m); }

}  // namespace ts::log
