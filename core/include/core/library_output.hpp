#pragma once
// Output that libraries write straight to the process's stderr, past every
// logging API (libjpeg's and OpenJPEG's messages inside GDCM's codecs): while a
// LibraryOutputToLog scope lives, file descriptor 2 points at a temporary file;
// when the last scope ends, stderr is restored and each captured line goes to
// the project's log at debug level, prefixed with the scope's context. A failure
// is still reported once, by the caller, as one line.
//
// The log itself writes to its own copy of the original stderr, so ToolSight's
// lines are never captured. Raw stderr writes of other threads during a scope
// are (they reach the debug log too). Scopes nest and may overlap across threads.
// Should the process abort inside a scope (SIGABRT, SIGSEGV: a library's
// assertion), the captured text is first copied to the real stderr. Under ASan a
// scope captures nothing (kCaptures).
#include <string>

namespace ts {

class LibraryOutputToLog {
 public:
  // False under ASan: a sanitizer's report is written to fd 2 from wherever the fault
  // is, often inside the library, and must reach the real stderr.
#if defined(__SANITIZE_ADDRESS__)
  static constexpr bool kCaptures = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  static constexpr bool kCaptures = false;
#else
  static constexpr bool kCaptures = true;
#endif
#else
  static constexpr bool kCaptures = true;
#endif

  explicit LibraryOutputToLog(std::string context);
  ~LibraryOutputToLog();
  LibraryOutputToLog(const LibraryOutputToLog&) = delete;
  LibraryOutputToLog& operator=(const LibraryOutputToLog&) = delete;

 private:
  std::string context_;
};

}  // namespace ts
