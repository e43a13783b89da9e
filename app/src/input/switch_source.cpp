#include "app/input/switch_source.hpp"

#include <chrono>

namespace ts::input {

ClockMs steadyClockMs() {
  const auto start = std::chrono::steady_clock::now();
  return [start] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
}

}  // namespace ts::input
