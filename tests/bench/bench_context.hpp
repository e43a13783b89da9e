#pragma once
// One Vulkan context per benchmark binary (no validation: it would skew the timings).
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

}  // namespace ts::bench
