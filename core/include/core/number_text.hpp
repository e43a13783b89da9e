#pragma once
// Numbers written as text that reads back as the very same double: the
// shortest form that round-trips (std::to_chars), e.g. "33.333333333333336",
// "80", "0.1". Recordings and printed configurations use it so that a replay
// sees the values the session saw.
#include <charconv>
#include <cstdio>
#include <string>

namespace ts {

inline std::string roundTripText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// v with exactly `decimals` digits after the point, printf "%.*f" (CSV columns).
inline std::string fixedText(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace ts
