#pragma once
// Per-frame timings of the viewer's stages and what they dropped: the added
// latency (capture stamp -> composite done) and each stage's own time, with
// median and p99 over the session.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace ts::viewer {

struct Percentiles {
  double median = 0, p99 = 0, max = 0;
  std::size_t count = 0;
};

// Nearest-rank percentiles of the samples (0 samples: all zero).
Percentiles percentiles(std::vector<double> samples);

// One stage's per-frame samples in bounded memory: every sample while fewer
// than `capacity` have been seen (percentiles exact), then a uniform random
// subset of that size (reservoir sampling, Vitter's algorithm R, fixed seed:
// deterministic), so an hours-long live session neither grows nor allocates.
// count and max are over every sample seen.
class SampleReservoir {
 public:
  static constexpr std::size_t kDefaultCapacity = 1 << 16;  // 18 min at 60 fps kept whole; 512 KiB

  explicit SampleReservoir(std::size_t capacity = kDefaultCapacity) : capacity_(capacity) {}
  void add(double sample);
  void reserve(std::size_t samples);  // capped at the capacity
  [[nodiscard]] Percentiles percentiles() const;
  [[nodiscard]] std::size_t seen() const { return seen_; }
  [[nodiscard]] const std::vector<double>& kept() const { return kept_; }

 private:
  std::size_t capacity_;
  std::vector<double> kept_;
  std::size_t seen_ = 0;
  double max_ = 0;
  std::mt19937_64 pick_{0x5eed};
};

struct StageStats {
  SampleReservoir latencyMs;  // capture stamp -> composite done
  SampleReservoir trackMs;    // the tracker's time per frame
  SampleReservoir composeMs;  // state machines + overlay building
  SampleReservoir renderMs;   // submit -> fence signalled (headless: readback included)
  std::int64_t framesCaptured = 0;
  std::int64_t framesShown = 0;
  std::int64_t droppedAtTracker = 0;  // replaced at the tracker's input before it got to them
  std::int64_t droppedAtDisplay = 0;  // tracked, then replaced before the display took them

  void reserve(std::size_t frames);  // frames <= 0 (unbounded session): the reservoirs' capacity
  // "latency median 9.1 ms, p99 14.2 ms; ..." for the summary line.
  [[nodiscard]] std::string summary() const;
};

}  // namespace ts::viewer
