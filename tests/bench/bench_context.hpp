#pragma once
// One Vulkan context per benchmark binary (no validation: it would skew the timings).
#include <time.h>

#include <cstdlib>
#include <memory>

#include "engine/context.hpp"

namespace ts::bench {

inline gfx::Context& context() {
  static std::unique_ptr<gfx::Context> ctx = [] {
    auto c = gfx::Context::create({});
    if (!c) std::abort();
    return std::move(c).value();
  }();
  return *ctx;
}

// CPU time of every thread of the process (lavapipe's rasterizer threads included), s:
// per frame it is steadier than wall time when other work shares the machine.
inline double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace ts::bench
