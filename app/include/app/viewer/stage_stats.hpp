#pragma once
// Per-frame timings of the viewer's stages and what they dropped: the added
// latency (capture stamp -> composite done) and each stage's own time, with
// median and p99 over the session.
#include <cstdint>
#include <string>
#include <vector>

namespace ts::viewer {

struct Percentiles {
  double median = 0, p99 = 0, max = 0;
  std::size_t count = 0;
};

// Nearest-rank percentiles of the samples (0 samples: all zero).
Percentiles percentiles(std::vector<double> samples);

struct StageStats {
  std::vector<double> latencyMs;  // capture stamp -> composite done
  std::vector<double> trackMs;    // the tracker's time per frame
  std::vector<double> composeMs;  // state machines + overlay building
  std::vector<double> renderMs;   // submit -> fence signalled (headless: readback included)
  std::int64_t framesCaptured = 0;
  std::int64_t framesShown = 0;
  std::int64_t droppedAtTracker = 0;  // replaced at the tracker's input before it got to them
  std::int64_t droppedAtDisplay = 0;  // tracked, then replaced before the display took them

  void reserve(std::size_t frames);
  // "latency median 9.1 ms, p99 14.2 ms; ..." for the summary line.
  [[nodiscard]] std::string summary() const;
};

}  // namespace ts::viewer
