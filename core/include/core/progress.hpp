#pragma once
// Progress of a long command on stderr — frames done / total, elapsed and the
// estimated time left — redrawn in place at most every 0.2 s, and only when
// stderr is a terminal: logs, pipes and the tests see nothing of it.
#include <chrono>
#include <cstdint>
#include <string>

namespace ts {

class Progress {
 public:
  // total <= 0: unknown (no estimate). `enabled` defaults to "stderr is a terminal".
  Progress(std::string label, std::int64_t total);
  Progress(std::string label, std::int64_t total, bool enabled);
  ~Progress();  // ends the line it drew
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(std::int64_t done);
  // The line update() draws (tests read it): "view 120/735 frames, 0:41 elapsed, 3:30 left".
  [[nodiscard]] std::string line(std::int64_t done, double elapsedS) const;

 private:
  std::string label_;
  std::int64_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastDraw_{};
};

}  // namespace ts
