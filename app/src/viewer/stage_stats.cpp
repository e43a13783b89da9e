#include "app/viewer/stage_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ts::viewer {

Percentiles percentiles(std::vector<double> samples) {
  Percentiles p;
  p.count = samples.size();
  if (samples.empty()) return p;
  std::sort(samples.begin(), samples.end());
  auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    return samples[std::min(samples.size() - 1, k == 0 ? 0 : k - 1)];
  };
  p.median = rank(0.5);
  p.p99 = rank(0.99);
  p.max = samples.back();
  return p;
}

void SampleReservoir::add(double sample) {
  max_ = seen_ == 0 ? sample : std::max(max_, sample);
  ++seen_;
  if (kept_.size() < capacity_) {
    kept_.push_back(sample);
    return;
  }
  // Keep the new sample with probability capacity / seen, in a uniform slot.
  const std::size_t slot = std::uniform_int_distribution<std::size_t>(0, seen_ - 1)(pick_);
  if (slot < capacity_) kept_[slot] = sample;
}

void SampleReservoir::reserve(std::size_t samples) { kept_.reserve(std::min(samples, capacity_)); }

Percentiles SampleReservoir::percentiles() const {
  Percentiles p = viewer::percentiles(kept_);
  p.count = seen_;
  p.max = max_;
  return p;
}

void StageStats::reserve(std::size_t frames) {
  latencyMs.reserve(frames);
  trackMs.reserve(frames);
  composeMs.reserve(frames);
  renderMs.reserve(frames);
}

std::string StageStats::summary() const {
  const Percentiles l = latencyMs.percentiles(), t = trackMs.percentiles(), c = composeMs.percentiles(),
                    r = renderMs.percentiles();
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "added latency median %.1f ms, p99 %.1f ms; track %.1f/%.1f, compose %.1f/%.1f, render %.1f/%.1f ms "
      "(median/p99); dropped %lld at the tracker, %lld at the display",
      l.median, l.p99, t.median, t.p99, c.median, c.p99, r.median, r.p99,
      static_cast<long long>(droppedAtTracker), static_cast<long long>(droppedAtDisplay));
  return buf;
}

}  // namespace ts::viewer
