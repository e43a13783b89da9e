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

void StageStats::reserve(std::size_t frames) {
  latencyMs.reserve(frames);
  trackMs.reserve(frames);
  composeMs.reserve(frames);
  renderMs.reserve(frames);
}

std::string StageStats::summary() const {
  const Percentiles l = percentiles(latencyMs), t = percentiles(trackMs), c = percentiles(composeMs),
                    r = percentiles(renderMs);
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
